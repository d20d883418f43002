// rbhd — the model concept and the snapshot every component reads (docs/conventions.md §1).
#pragma once

#include "rbhd/core/constraints.hpp"
#include "rbhd/core/error.hpp"
#include "rbhd/core/scalar.hpp"

#include <concepts>
#include <functional>
#include <map>
#include <vector>

namespace rbhd {

/// How a tangential row whose normal is in the mode but which is not itself in it behaves
/// (docs/conventions.md §4): Coulomb sliding (default), or the chapter's literal flow (4) with no sliding force.
enum class SlidingFriction { coulomb, none };

/// Direction s_i ∈ {−1, +1} of each sliding tangential row, by constraint index (docs/conventions.md §4).
using Slip = std::map<std::size_t, int>;

template <class S> struct State {
  Vec<S> q, qd;
};

/// The exogenous arguments of F_I(t, q, qd, u) and G_{I,J}(t, u). An empty u means u = 0.
template <class S> struct Input {
  S t = S(0);
  Vec<S> u;
};

/// A model of H's continuous data. `Scalar` is its scalar; with q, qd of size n() and u of size
/// inputs():
///  - `mass(q)` M(q), symmetric positive definite;        - `coriolis(q, qd)` C(q, qd) qd;
///  - `potential_force(q)` N(q) = ∂V/∂q;                   - `applied_force(t, q, qd, u)` Y;
///  - `gaps(q)` a_{α(k)}(q) for every k ∈ K (a tangential row reports its normal's gap);
///  - `rows(q)` A(q), |K| × n: ∂a_k/∂q for normals, the velocity rows for tangentials;
///  - `rows_dot_qd(q, qd)` Ȧ(q, qd) qd;                    - `friction(i)` μ_i (0 for normals);
///  - `sliding_friction()`;
///  - `constant_along_flow`: true when M, A, f and Ȧ qd do not change along any flow (polyhedral
///    models with constant input), so trending orders are decided exactly at order 0 (docs/conventions.md §5).
/// Optionally, `along(t₀, u, q, qd)` → ModelJet: the model along a curve given by its Taylor
/// coefficients, from which the guard reads trends beyond order 0 (LagrangianModel provides it).
template <class Mdl>
concept Model = Scalar<typename Mdl::Scalar> &&
    requires(const Mdl& m, const Vec<typename Mdl::Scalar>& v, const typename Mdl::Scalar& t,
             std::size_t i) {
      { m.n() } -> std::convertible_to<Eigen::Index>;
      { m.inputs() } -> std::convertible_to<Eigen::Index>;
      { m.constraints() } -> std::convertible_to<const ConstraintSet&>;
      { m.mass(v) } -> std::convertible_to<Mat<typename Mdl::Scalar>>;
      { m.coriolis(v, v) } -> std::convertible_to<Vec<typename Mdl::Scalar>>;
      { m.potential_force(v) } -> std::convertible_to<Vec<typename Mdl::Scalar>>;
      { m.applied_force(t, v, v, v) } -> std::convertible_to<Vec<typename Mdl::Scalar>>;
      { m.gaps(v) } -> std::convertible_to<Vec<typename Mdl::Scalar>>;
      { m.rows(v) } -> std::convertible_to<Mat<typename Mdl::Scalar>>;
      { m.rows_dot_qd(v, v) } -> std::convertible_to<Vec<typename Mdl::Scalar>>;
      { m.friction(i) } -> std::convertible_to<typename Mdl::Scalar>;
      { m.sliding_friction() } -> std::convertible_to<SlidingFriction>;
      { Mdl::constant_along_flow } -> std::convertible_to<bool>;
    };

/// The model along a curve through a state (docs/conventions.md §5, trending orders): entry p of each list is the
/// coefficient of t^p of M(q(t)), of f = Y − C qd − N at (t₀ + t, q(t), qd(t), u), and of A(q(t)).
template <class S> struct ModelJet {
  std::vector<Mat<S>> M;
  std::vector<Vec<S>> f;
  std::vector<Mat<S>> A;
};

/// Floors of the zero tests of gaps and velocities (docs/conventions.md §6): in gap_scale and velocity_scale,
/// each |q_j| counts at least `q` and each |qd_j| at least `qd`. Zero (the default) for a user's
/// input, which is tested strictly; an execution sets them from its own scales, so that a velocity
/// that is zero at rest, which has no scale of its own, is tested against the run's velocities.
template <class S> struct ZeroFloor {
  S q = S(0), qd = S(0);
};

/// Everything the components need at one (t, q, qd, u): the model evaluated once, validated.
/// It refers to the model's constraint set (like a view): it must not outlive the model.
template <class S> struct Snapshot {
  const ConstraintSet* K = nullptr;
  SlidingFriction sliding = SlidingFriction::coulomb;
  bool constant_along_flow = false;
  S t = S(0);
  Vec<S> q, qd;
  Mat<S> M, Minv;
  Vec<S> f;          ///< Y − C qd − N
  Mat<S> A;          ///< |K| × n
  Vec<S> Adot_qd;    ///< Ȧ qd, |K|
  Vec<S> gap;        ///< a_{α(k)}(q), |K|
  Vec<S> mu;         ///< μ_k, |K|
  Vec<S> u;  ///< the input at this snapshot, the one `along` is evaluated with
  /// For models that vary along the flow and can evaluate themselves on jets (LagrangianModel):
  /// `along(t, u, q, qd)` as in LagrangianModel::along, with this snapshot's input `u`. Empty
  /// otherwise; the guard then reads trends at order 0 only. It refers to the model.
  std::function<ModelJet<S>(const S&, const Vec<S>&, const std::vector<Vec<S>>&, const std::vector<Vec<S>>&)> along;

  ZeroFloor<S> floor;  ///< zero for a user's input; the run's scales inside an execution

  const ConstraintSet& constraints() const { return *K; }
  Eigen::Index n() const { return q.size(); }
  /// Tolerance scale of a_k(q): the size of the terms of an affine gap, Σ_j |A_kj| max(|q_j|, floor.q) + |a_k|.
  S gap_scale(std::size_t k) const { return row_scale(k, q, floor.q) + abs_value(S(gap[k])); }
  bool touching(std::size_t k) const { return Tolerance<S>::is_zero(gap[k], gap_scale(k)); }
  /// A_k qd, its tolerance scale Σ_j |A_kj| max(|qd_j|, floor.qd), and its sign under the policy.
  S velocity(std::size_t k) const { return A.row(static_cast<Eigen::Index>(k)).dot(qd); }
  S velocity_scale(std::size_t k) const { return row_scale(k, qd, floor.qd); }
  int velocity_sign(std::size_t k) const { return Tolerance<S>::sign(velocity(k), velocity_scale(k)); }

 private:
  S row_scale(std::size_t k, const Vec<S>& v, const S& least) const {
    const auto row = A.row(static_cast<Eigen::Index>(k));
    if (least == S(0)) return dot_scale<S>(row.transpose(), v);
    S s(0);
    for (Eigen::Index j = 0; j < v.size(); ++j) {
      const S a = abs_value(S(v[j]));
      s += abs_value(S(row[j])) * (a < least ? least : a);
    }
    return s;
  }
};

namespace detail {
template <class S> void check_vector(const Vec<S>& v, Eigen::Index size, const char* what) {
  RBHD_THROW_UNLESS(v.size() == size, "dimension_mismatch",
                    what << " has " << v.size() << " entries, the model needs " << size);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    RBHD_THROW_UNLESS(!is_not_finite(v[i]), "not_a_number", what << "[" << i << "] is not a finite number");
}
/// M⁻¹ after checking that M is SPD; the error names the configuration.
template <class S> Mat<S> checked_mass_inverse(const Mat<S>& M, const Vec<S>& q);
}  // namespace detail

/// Evaluates a model at (t, q, qd, u), checking sizes, finiteness and that M(q) is SPD.
template <Model Mdl>
Snapshot<typename Mdl::Scalar> snapshot(const Mdl& m, const State<typename Mdl::Scalar>& x,
                                         const Input<typename Mdl::Scalar>& in = {}) {
  using S = typename Mdl::Scalar;
  const Eigen::Index n = m.n();
  detail::check_vector<S>(x.q, n, "q");
  detail::check_vector<S>(x.qd, n, "qd");
  const Vec<S> u = in.u.size() == 0 ? Vec<S>(Vec<S>::Zero(m.inputs())) : in.u;
  detail::check_vector<S>(u, m.inputs(), "u");
  Snapshot<S> s;
  s.K = &m.constraints();
  s.sliding = m.sliding_friction();
  s.constant_along_flow = Mdl::constant_along_flow;
  s.t = in.t;
  s.q = x.q;
  s.qd = x.qd;
  s.M = m.mass(x.q);
  if constexpr (requires { m.mass_inverse(x.q); }) {
    s.Minv = m.mass_inverse(x.q);  // a model that knows M⁻¹ (constant M: computed once, checked SPD then)
  } else {
    s.Minv = detail::checked_mass_inverse<S>(s.M, x.q);
  }
  s.f = m.applied_force(in.t, x.q, x.qd, u) - m.coriolis(x.q, x.qd) - m.potential_force(x.q);
  s.A = m.rows(x.q);
  s.Adot_qd = m.rows_dot_qd(x.q, x.qd);
  s.gap = m.gaps(x.q);
  const std::size_t k = s.K->size();
  if constexpr (!Mdl::constant_along_flow && requires { m.along(in.t, u, std::vector<Vec<S>>{}, std::vector<Vec<S>>{}); }) {
    s.u = u;
    s.along = [&m](const S& t, const Vec<S>& w, const std::vector<Vec<S>>& q, const std::vector<Vec<S>>& qd) {
      return m.along(t, w, q, qd);
    };
  }
  s.mu = Vec<S>::Zero(static_cast<Eigen::Index>(k));
  for (std::size_t i = 0; i < k; ++i) s.mu[static_cast<Eigen::Index>(i)] = m.friction(i);
  RBHD_DEMAND(s.A.rows() == static_cast<Eigen::Index>(k) && s.A.cols() == n);
  RBHD_DEMAND(s.gap.size() == static_cast<Eigen::Index>(k) && s.Adot_qd.size() == static_cast<Eigen::Index>(k));
  return s;
}

}  // namespace rbhd
