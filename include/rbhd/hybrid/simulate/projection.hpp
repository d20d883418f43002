// rbhd — executions: the projection onto the constraint manifold of a mode (docs/conventions.md §6), the drift
// correction after a step and the snap of every state a guard, an event or a domain test reads.
//
// q is moved by Newton steps along M⁻¹A_Zᵀ onto {a_Z(q) = 0}, and qd M-orthogonally onto ker A_Z (the
// reset (9) into Z itself). Residuals are read with the snapshot's zero floor (the run's scales), and
// "to the scalar's precision" means: until the residual is within 16ε of its scale.
#pragma once

#include "rbhd/model/model.hpp"
#include "rbhd/solve/linear.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace rbhd::detail {

/// The run's scales (docs/conventions.md §6; proofs/simulate_method.md (f)), the floors of every zero test inside an execution: |q_j| counts at
/// least L = the largest |q_j| and |a_k| at the start; |qd_j| at least the largest initial |qd_j|,
/// the speed |q̈₀|·(until − t0) the free acceleration q̈₀ = M⁻¹f reaches over the run, and √(|q̈₀| L),
/// the speed of a fall through L.
template <class S> ZeroFloor<S> run_scales(const Snapshot<S>& s, const S& duration) {
  using std::sqrt;
  ZeroFloor<S> z;
  z.q = std::max(max_abs<S>(Mat<S>(s.q)), s.gap.size() ? max_abs<S>(Mat<S>(s.gap)) : S(0));
  const S a = max_abs<S>(Mat<S>(s.Minv * s.f));
  z.qd = std::max({max_abs<S>(Mat<S>(s.qd)), S(a * duration), S(sqrt(S(a * z.q)))});
  return z;
}

template <Model Mdl> struct Projector {
  using S = typename Mdl::Scalar;
  const Mdl& m;
  ZeroFloor<S> floor;

  static S size_of(const Vec<S>& v) { return v.size() ? max_abs<S>(Mat<S>(v)) : S(0); }

  Snapshot<S> snap(const S& t, const Vec<S>& u, const State<S>& x) const {
    Snapshot<S> s = snapshot(m, x, Input<S>{t, u});
    s.floor = floor;
    return s;
  }

  /// One correction δ = M⁻¹ A_Zᵀ y with (A_Z M⁻¹ A_Zᵀ) y = r; empty if r is not in the range.
  static std::optional<Vec<S>> correction(const Snapshot<S>& s, const std::vector<Eigen::Index>& Z, const Vec<S>& r) {
    Mat<S> A(static_cast<Eigen::Index>(Z.size()), s.n());
    for (std::size_t k = 0; k < Z.size(); ++k) A.row(static_cast<Eigen::Index>(k)) = s.A.row(Z[k]);
    const Mat<S> W = A * s.Minv * A.transpose();
    const auto y = solve_affine<S>(W, r);
    if (!y.consistent) return std::nullopt;
    return Vec<S>(s.Minv * A.transpose() * y.particular);
  }

  /// Rounding: a residual within 16ε of its scale is as zero as the scalar can make it.
  static bool rounding(const S& r, const S& scale) {
    return abs_value(r) <= S(std::numeric_limits<S>::epsilon()) * S(16) * scale;
  }

  /// q onto a_Z(q) = 0 (Z's normals). `allowed`: residuals up to it are left alone (the drift test
  /// after a step allows the integration tolerance). Newton steps go on until the residual is at
  /// rounding level or stops halving; with `last_bit` (an impact's snap), then on while they still
  /// decrease it (one that does not is undone). Returns whether q moved.
  bool position(const S& t, const Vec<S>& u, State<S>& x, Mode Z, const S& allowed = S(0), bool last_bit = false) const {
    std::vector<Eigen::Index> rows;
    for (auto k : Z.indices())
      if (m.constraints().is_normal(k)) rows.push_back(static_cast<Eigen::Index>(k));
    bool moved = false;
    S last = S(-1);
    for (int iteration = 0; iteration < 8 && !rows.empty(); ++iteration) {
      const Snapshot<S> s = snap(t, u, x);
      Vec<S> r(static_cast<Eigen::Index>(rows.size()));
      bool zero = true;
      S size = S(0);
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const S a = s.gap[rows[k]];
        r[static_cast<Eigen::Index>(k)] = a;
        if (!rounding(a, s.gap_scale(static_cast<std::size_t>(rows[k]))) && abs_value(a) > allowed) zero = false;
        size = std::max(size, abs_value(a));
      }
      if (zero || (last >= S(0) && !(size < last / S(2)))) break;
      last = size;
      const auto d = correction(s, rows, r);
      if (!d) break;
      x.q -= *d;
      moved = true;
    }
    if (last_bit) moved = to_last_bit(t, u, x, rows) || moved;
    return moved;
  }

  /// Newton steps on the rows of a_Z while they decrease its largest residual (at most 4: from
  /// rounding level, each gains a few bits). Rounding's 16ε of the scale is left by `position` alone;
  /// at an impact it would stay in the state and feed every later crossing of that gap, a slow one
  /// multiplying it (proofs/simulate_method.md (h)). Returns whether q moved.
  bool to_last_bit(const S& t, const Vec<S>& u, State<S>& x, const std::vector<Eigen::Index>& rows) const {
    const auto largest = [&](const Snapshot<S>& s, Vec<S>& r) {
      r.resize(static_cast<Eigen::Index>(rows.size()));
      S size = S(0);
      for (std::size_t k = 0; k < rows.size(); ++k) {
        r[static_cast<Eigen::Index>(k)] = s.gap[rows[k]];
        size = std::max(size, abs_value(S(s.gap[rows[k]])));
      }
      return size;
    };
    bool moved = false;
    Snapshot<S> s = snap(t, u, x);
    Vec<S> r;
    S size = largest(s, r);
    for (int iteration = 0; iteration < 4 && !rows.empty() && size > S(0); ++iteration) {
      const auto d = correction(s, rows, r);
      if (!d) break;
      State<S> y = x;
      y.q -= *d;
      Snapshot<S> sy = snap(t, u, y);
      Vec<S> ry;
      const S next = largest(sy, ry);
      if (!(next < size)) break;
      x = std::move(y), s = std::move(sy), r = std::move(ry), size = next;
      moved = true;
    }
    return moved;
  }

  /// qd onto ker A_Z (every row of Z). Returns whether qd moved.
  bool velocity(const S& t, const Vec<S>& u, State<S>& x, Mode Z, const S& allowed = S(0)) const {
    if (Z.empty()) return false;
    std::vector<Eigen::Index> rows;
    for (auto k : Z.indices()) rows.push_back(static_cast<Eigen::Index>(k));
    const Snapshot<S> s = snap(t, u, x);
    Vec<S> r(static_cast<Eigen::Index>(rows.size()));
    bool zero = true;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto kk = static_cast<Eigen::Index>(k);
      r[kk] = s.velocity(static_cast<std::size_t>(rows[k]));
      if (!rounding(r[kk], s.velocity_scale(static_cast<std::size_t>(rows[k]))) && abs_value(S(r[kk])) > allowed)
        zero = false;
    }
    if (zero) return false;
    const auto d = correction(s, rows, r);
    if (!d) return false;
    x.qd -= *d;
    return true;
  }

  /// Both, to the scalar's precision: what every guard, event and domain test of a run reads.
  void onto(const S& t, const Vec<S>& u, State<S>& x, Mode Z) const {
    position(t, u, x, Z);
    velocity(t, u, x, Z);
  }
};

}  // namespace rbhd::detail
