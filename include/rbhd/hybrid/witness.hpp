// rbhd — modes (1) for nonlinear gaps by a documented numerical search (docs/conventions.md §3): for each normal
// set N, find q in the configuration box with a_N(q) = 0 and a_k(q) ≥ 0 for the other normals.
//
// Search: deterministic multistart (the box centre, then Halton points) of Levenberg–Marquardt on the
// residual r(q) = (a_N(q), min(a_k(q), 0) for k ∉ N), each step the minimum-norm solution
// Δ = −Jᵀ (J Jᵀ + ν I)⁻¹ r clamped to the box, in double. A candidate is then polished by Newton's
// minimum-norm steps on a_N in mp50 and accepted only if, in mp50, |a_N| ≤ 10⁻⁴⁰ and every other gap
// is ≥ −10⁻⁴⁰. A set without a verified witness is labelled "no witness found" — not a proof of
// exclusion; supersets of such a set are not searched.
#pragma once

#include "rbhd/hybrid/achievable.hpp"
#include "rbhd/hybrid/guard.hpp"
#include "rbhd/hybrid/modes.hpp"
#include "rbhd/hybrid/transitions.hpp"
#include "rbhd/model/model.hpp"
#include "rbhd/solve/linear.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <optional>
#include <vector>

namespace rbhd {

struct WitnessSearch {
  int starts = 24;       ///< multistart points
  int iterations = 60;   ///< LM iterations per start
};

template <class S> struct SearchedModes {
  std::vector<std::pair<Mode, Vec<S>>> modes;  ///< every mode with a verified witness, chapter order
  std::vector<Mode> no_witness_found;          ///< minimal normal sets where the search found none
};

namespace detail {
/// The k-th point of the Halton sequence, in [0, 1) (base: the dimension-th prime, 2, 3, 5, …).
inline double halton(int k, int dimension) {
  static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
  const int b = primes[dimension % 12];
  double f = 1, r = 0;
  for (int i = k; i > 0; i /= b) {
    f /= b;
    r += f * (i % b);
  }
  return r;
}

/// r(q) and its Jacobian rows for normal set N at q (model in scalar T).
template <class Mdl, class T = typename Mdl::Scalar>
void residual(const Mdl& m, Mode N, const Vec<T>& q, Vec<T>& r, Mat<T>& J) {
  const ConstraintSet& K = m.constraints();
  const Vec<T> a = m.gaps(q);
  const Mat<T> A = m.rows(q);
  std::vector<Eigen::Index> rows;
  std::vector<T> values;
  for (auto k : K.normals().indices()) {
    const auto kk = static_cast<Eigen::Index>(k);
    if (N.contains(k) || a[kk] < T(0)) {
      rows.push_back(kk);
      values.push_back(a[kk]);
    }
  }
  r.resize(static_cast<Eigen::Index>(rows.size()));
  J.resize(r.size(), q.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    r[static_cast<Eigen::Index>(i)] = values[i];
    J.row(static_cast<Eigen::Index>(i)) = A.row(rows[i]);
  }
}

/// Newton's minimum-norm steps on r (a_N = 0 and the violated gaps) in T, at most `iterations`.
template <class Mdl, class T = typename Mdl::Scalar> Vec<T> polish(const Mdl& m, Mode N, Vec<T> x, int iterations = 8) {
  for (int it = 0; it < iterations; ++it) {
    Vec<T> r;
    Mat<T> J;
    residual(m, N, x, r, J);
    if (r.size() == 0) break;
    const auto y = solve_affine<T>(Mat<T>(J * J.transpose()), r);
    if (!y.consistent) break;
    x -= J.transpose() * y.particular;
  }
  return x;
}
}  // namespace detail

/// Searches 𝒥 for a model with nonlinear gaps: `lo` in double for the search, `hi` (the same model in
/// mp50) to polish and verify. `box` is [low, high] per coordinate.
template <class Lo, class Hi>
SearchedModes<double> search_modes(const Lo& lo, const Hi& hi, const Vec<double>& low, const Vec<double>& high,
                                   WitnessSearch opt = {}) {
  const ConstraintSet& K = lo.constraints();
  const Eigen::Index n = lo.n();
  SearchedModes<double> out;
  std::vector<Mode> found_normals;
  for_each_subset(K.normals(), [&](Mode N) {
    for (Mode bad : out.no_witness_found)
      if (bad.subset_of(N)) return;
    std::optional<Vec<double>> witness;
    for (int s = 0; s < opt.starts && !witness; ++s) {
      Vec<double> q(n);
      for (Eigen::Index i = 0; i < n; ++i)
        q[i] = low[i] + (s == 0 ? 0.5 : detail::halton(s, static_cast<int>(i))) * (high[i] - low[i]);
      double nu = 1e-3;
      for (int it = 0; it < opt.iterations; ++it) {
        Vec<double> r;
        Mat<double> J;
        detail::residual(lo, N, q, r, J);
        if (r.size() == 0 || r.lpNorm<Eigen::Infinity>() < 1e-13) break;
        const Mat<double> JJ = J * J.transpose() + nu * Mat<double>::Identity(r.size(), r.size());
        q -= J.transpose() * JJ.ldlt().solve(r);
        q = q.cwiseMax(low).cwiseMin(high);
      }
      // Polish in mp50: Newton's minimum-norm steps on the equalities a_N = 0, then verify.
      const Vec<mp50> x = detail::polish(hi, N, vec_cast<mp50>(q));
      const Vec<mp50> a = hi.gaps(x);
      bool ok = true;
      for (auto k : K.normals().indices()) {
        const mp50 v = a[static_cast<Eigen::Index>(k)];
        ok = ok && (N.contains(k) ? abs(v) <= mp50("1e-40") : v >= mp50("-1e-40"));
      }
      for (Eigen::Index i = 0; i < n; ++i) ok = ok && x[i] >= mp50(low[i]) - mp50("1e-40") && x[i] <= mp50(high[i]) + mp50("1e-40");
      if (ok) witness = vec_cast<double>(x);
    }
    if (!witness) {
      out.no_witness_found.push_back(N);
      return;
    }
    for_each_subset(K.over_normals(N).minus(N), [&](Mode t) { out.modes.push_back({N | t, *witness}); });
  });
  std::sort(out.modes.begin(), out.modes.end(), [](const auto& a, const auto& b) { return chapter_order(a.first, b.first); });
  return out;
}

/// A lower bound on Γ̃ for a model whose quantities vary with the state (docs/conventions.md §3: "for other
/// models a lower bound from witness search, labelled as such"). For each (I, J) ∈ Γ the search starts
/// at the mode witness of I ∪ J (polished by Newton's minimum-norm steps on a_{I∪J} = 0 in S, so its
/// normals touch to S's precision) and tries the guard of I at the velocities in ker A_I: zero, ± each
/// basis vector, and the directions −N Nᵀ A_kᵀ into each normal k of J∖I and into all of them at once
/// (N a basis of ker A_I). Every J' the guard reports from such a state is recorded with it as a
/// witness, so a pair can also be found from another pair's states. `exact` is false.
template <Model Mdl>
AchievableSet<typename Mdl::Scalar> search_achievable(const Mdl& m, const std::vector<std::pair<Mode, Vec<double>>>& witnesses,
                                                      const std::vector<Transition>& Gamma,
                                                      const Input<typename Mdl::Scalar>& in = {}) {
  using S = typename Mdl::Scalar;
  const ConstraintSet& K = m.constraints();
  std::vector<std::optional<AchievableTransition<S>>> found(Gamma.size());
  const auto record = [&](Mode I, const GuardResult<S>& g, const State<S>& x) {
    for (Mode J : g.next)
      for (std::size_t p = 0; p < Gamma.size(); ++p)
        if (Gamma[p].from == I && Gamma[p].to == J && !found[p]) {
          std::optional<S> margin;  // the guard's margin of the admitted candidate J
          for (const auto& c : g.admissible)
            if (c.mode == J) margin = c.margin;
          found[p] = AchievableTransition<S>{I, J, g.kind, x.q, x.qd, margin};
        }
  };
  for (const Transition& t : Gamma) {
    const Mode I = t.from, U = t.from | t.to;
    auto w = std::find_if(witnesses.begin(), witnesses.end(), [&](const auto& e) { return e.first == U; });
    if (w == witnesses.end()) continue;
    const Vec<S> q = detail::polish(m, K.alpha(U), vec_cast<S>(w->second));  // a_{I∪J}(q) = 0 in S
    const Mat<S> A = m.rows(q);
    Mat<S> AI(static_cast<Eigen::Index>(I.size()), q.size());
    Eigen::Index row = 0;
    for (auto k : I.indices()) AI.row(row++) = A.row(static_cast<Eigen::Index>(k));
    const Mat<S> N = solve_affine<S>(AI, Vec<S>(Vec<S>::Zero(AI.rows()))).nullspace;
    std::vector<Vec<S>> velocities{Vec<S>::Zero(q.size())};
    for (Eigen::Index c = 0; c < N.cols(); ++c) velocities.push_back(N.col(c)), velocities.push_back(-N.col(c));
    Vec<S> all = Vec<S>::Zero(q.size());
    for (auto k : t.to.minus(I).indices())
      if (K.is_normal(k)) {
        const Vec<S> d = -(N * (N.transpose() * A.row(static_cast<Eigen::Index>(k)).transpose()));
        velocities.push_back(d);
        all += d;
      }
    velocities.push_back(all);
    for (const Vec<S>& qd : velocities) {
      const State<S> x{q, qd};
      try {
        record(I, guard(m, I, x, in), x);
      } catch (const Error&) {  // a state the search cannot use (outside D_I, singular): try the next
      }
    }
  }
  AchievableSet<S> out;
  for (const auto& f : found)
    if (f) out.transitions.push_back(*f);
  out.exact = false;
  return out;
}

}  // namespace rbhd
