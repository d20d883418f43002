// rbhd — snapping a given state into the domain D_I (3) (issue 24; docs/protocol.md §4.13).
//
// A touching state typed in double is, read in a wider scalar, a little off its manifold: the corner
// of a block on the floor at an angle whose sin and cos round has a gap of −1e-17, which mp50 reads
// as penetration (state_not_in_domain). The snap moves such a state to the nearby one the input meant,
// within a stated relative distance ρ of each component:
//
//   allowance of q_j:   ρ · max(|q_j|, L_q),   L_q = max_j |q_j|   (the same for qd with L_qd);
//   reach of a row k:   ρ · Σ_j |A_kj| · max(|v_j|, L)             (v = q for a gap, qd for A_k qd):
//                       the most a move within the allowances changes a_k or A_k qd, to first order.
//
// Then (1) q onto a_k(q) = 0 for every normal k whose gap is within its reach (the mode's normals
// and the touching ones alike), by the projection of executions (rbhd/hybrid/simulate/projection.hpp:
// Newton steps δ = M⁻¹A_Pᵀ (A_P M⁻¹ A_Pᵀ)⁻¹ a_P, the step of least kinetic metric ‖δ‖_M); (2) at the
// moved q, qd onto A_k qd = 0 for every row k of the mode, and every normal snapped in (1), whose
// A_k qd is within its reach, M-orthogonally (the plastic reset (9) into those rows: the nearest
// velocity in kinetic energy, the same map the simulator applies; a Euclidean step would depend on the
// units of the coordinates). The snap is taken only if no component moved beyond its allowance;
// otherwise the state stays as given. Conditions beyond their reach are left as given too, so a state
// farther away than ρ gets the op's own domain test (state_not_in_domain, naming the constraint and
// its gap or velocity).
//
// In an exact scalar one linear step is exact exactly when the gaps are affine in q and the rows
// constant (a polyhedral model); otherwise the snap refuses with not_exact.
#pragma once

#include "rbhd/hybrid/simulate/projection.hpp"

#include <cstdint>
#include <sstream>

namespace rbhd {

/// The default ρ: 8 units in the last place of double, 8 · 2⁻⁵² relative (the rounding of a state
/// typed in double, with room for the rounding of its gaps).
template <class S> S default_snap_distance() { return S(S(1) / S(std::int64_t{1} << 49)); }

template <class S> struct Snapped {
  State<S> x;         ///< the state moved (as given if nothing was within reach, or the move was too far)
  S distance = S(0);  ///< the largest |Δx_j| / max(|x_j|, L) over q and qd: the move in units of ρ's rule
};

namespace detail {

/// ρ · Σ_j |A_kj| max(|v_j|, L): the reach of row k of s.A (see the top of this file).
template <class S> S snap_reach(const Snapshot<S>& s, std::size_t k, const Vec<S>& v, const S& rho) {
  const S L = v.size() ? max_abs<S>(Mat<S>(v)) : S(0);
  S r(0);
  for (Eigen::Index j = 0; j < v.size(); ++j) r += abs_value(S(s.A(static_cast<Eigen::Index>(k), j))) * std::max(abs_value(S(v[j])), L);
  return S(rho * r);
}

/// The largest |y_j − x_j| / max(|x_j|, L), L = max_j |x_j|; nullopt if one exceeds ρ.
template <class S> std::optional<S> snap_move(const Vec<S>& x, const Vec<S>& y, const S& rho) {
  const S L = x.size() ? max_abs<S>(Mat<S>(x)) : S(0);
  S largest(0);
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const S d = abs_value(S(y[j] - x[j])), unit = std::max(abs_value(S(x[j])), L);
    if (d == S(0)) continue;
    if (!(d <= rho * unit)) return std::nullopt;
    largest = std::max(largest, S(d / unit));
  }
  return largest;
}

}  // namespace detail

/// The state x moved into D_I of model m within the relative distance rho (see the top of this file),
/// with the input `in` (the snapshot's; gaps and rows do not depend on it). Errors: those of the
/// model's evaluation at x (snapshot), usage for rho < 0, not_exact in an exact scalar when one
/// linear step does not put the snapped conditions exactly at zero (gaps not affine).
template <Model Mdl>
Snapped<typename Mdl::Scalar> snap(const Mdl& m, Mode I, const State<typename Mdl::Scalar>& x,
                                   const Input<typename Mdl::Scalar>& in, const typename Mdl::Scalar& rho) {
  using S = typename Mdl::Scalar;
  RBHD_THROW_UNLESS(!is_not_finite(rho) && !(rho < S(0)), "usage", "snap: the distance must be a finite number ≥ 0");
  const ConstraintSet& K = m.constraints();
  const detail::Projector<Mdl> project{m, {}};  // no floor: a user's input, read strictly
  const Snapshot<S> s0 = project.snap(in.t, in.u, x);
  Mode touch;  // (1) the normals whose gap is within reach
  for (std::size_t k = 0; k < K.size(); ++k)
    if (K.is_normal(k) && abs_value(S(s0.gap[static_cast<Eigen::Index>(k)])) <= detail::snap_reach(s0, k, x.q, rho)) touch = touch.with(k);
  Snapped<S> r{x, S(0)};
  std::vector<Eigen::Index> rows;
  for (auto k : touch.indices()) rows.push_back(static_cast<Eigen::Index>(k));
  if constexpr (ScalarTraits<S>::is_exact) {
    Vec<S> a(static_cast<Eigen::Index>(rows.size()));
    bool zero = true;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      a[static_cast<Eigen::Index>(i)] = s0.gap[rows[i]];
      zero = zero && a[static_cast<Eigen::Index>(i)] == S(0);
    }
    if (!zero)
      if (const auto d = detail::Projector<Mdl>::correction(s0, rows, a)) r.x.q -= *d;  // one exact linear step
  } else {
    project.position(in.t, in.u, r.x, touch);
  }
  // (2) the rows of I and the normals touched in (1) whose A_k qd is within reach, at the moved q.
  const Snapshot<S> s1 = project.snap(in.t, in.u, r.x);
  Mode still;
  for (std::size_t k = 0; k < K.size(); ++k)
    if ((I.contains(k) || touch.contains(k)) && abs_value(s1.velocity(k)) <= detail::snap_reach(s1, k, x.qd, rho)) still = still.with(k);
  project.velocity(in.t, in.u, r.x, still);
  if constexpr (ScalarTraits<S>::is_exact) {
    const Snapshot<S> s2 = project.snap(in.t, in.u, r.x);
    std::ostringstream off;
    for (std::size_t k = 0; k < K.size(); ++k) {
      if (touch.contains(k) && s2.gap[static_cast<Eigen::Index>(k)] != S(0)) off << " a_" << K[k].name << " = " << to_string(S(s2.gap[static_cast<Eigen::Index>(k)])) << ";";
      if (still.contains(k) && s2.velocity(k) != S(0)) off << " A qd of " << K[k].name << " = " << to_string(s2.velocity(k)) << ";";
    }
    RBHD_THROW_UNLESS(off.str().empty(), "not_exact",
                      "snap: one linear step leaves" << off.str()
                                                     << " the gaps are not affine in q, so no exact state on them is found in "
                                                        "rational: snap in a floating scalar (--scalar mp50 or mp100)");
  }
  const auto dq = detail::snap_move(x.q, r.x.q, rho), dqd = detail::snap_move(x.qd, r.x.qd, rho);
  if (!dq || !dqd) return Snapped<S>{x, S(0)};  // farther than rho: the state as given, for the op's domain test
  r.distance = std::max(*dq, *dqd);
  return r;
}

}  // namespace rbhd
