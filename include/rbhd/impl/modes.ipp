#pragma once

#include "rbhd/hybrid/modes.hpp"
#include "rbhd/solve/lp.hpp"

#include <algorithm>

namespace rbhd {

namespace detail {
/// The LP {q : a_k(q) = 0 (k ∈ N), a_k(q) ≥ 0 (k ∈ K_n∖N)}; with `strict`, a_k(q) > 0 off N.
template <class S> LinearSystem<S> touching_lp(const PolyhedralModel<S>& m, Mode N, bool strict) {
  LinearSystem<S> lp(m.n());
  for (auto k : m.constraints().normals().indices()) {
    const auto kk = static_cast<Eigen::Index>(k);
    const Vec<S> c = m.gap_matrix().row(kk).transpose();
    if (N.contains(k)) lp.equal(c, m.gap_offsets()[kk]);
    else if (strict) lp.greater(c, m.gap_offsets()[kk]);
    else lp.at_least(c, m.gap_offsets()[kk]);
  }
  return lp;
}
/// The Farkas alternative of touching_lp(N): y with y_k ≥ 0 off N, Σ y_k c_k = 0, Σ y_k d_k = −1.
template <class S> Vec<S> farkas_certificate(const PolyhedralModel<S>& m, Mode N) {
  const ConstraintSet& K = m.constraints();
  const auto normals = K.normals().indices();
  const auto k = static_cast<Eigen::Index>(normals.size());
  LinearSystem<S> lp(k);
  for (Eigen::Index j = 0; j < m.n(); ++j) {
    Vec<S> a(k);
    for (Eigen::Index r = 0; r < k; ++r) a[r] = m.gap_matrix()(static_cast<Eigen::Index>(normals[static_cast<std::size_t>(r)]), j);
    lp.equal(a, S(0));
  }
  Vec<S> d(k);
  for (Eigen::Index r = 0; r < k; ++r) d[r] = m.gap_offsets()[static_cast<Eigen::Index>(normals[static_cast<std::size_t>(r)])];
  lp.equal(d, S(1));
  for (Eigen::Index r = 0; r < k; ++r)
    if (!N.contains(normals[static_cast<std::size_t>(r)])) {
      Vec<S> e = Vec<S>::Zero(k);
      e[r] = S(1);
      lp.at_least(e, S(0));
    }
  const auto w = lp.solve();
  RBHD_DEMAND(w.has_value());  // Farkas' lemma: exactly one of the two systems is feasible
  Vec<S> y = Vec<S>::Zero(static_cast<Eigen::Index>(K.size()));
  for (Eigen::Index r = 0; r < k; ++r) y[static_cast<Eigen::Index>(normals[static_cast<std::size_t>(r)])] = w->x[r];
  return y;
}

}  // namespace detail

template <class S> ModeSet<S> modes(const PolyhedralModel<S>& m) {
  const ConstraintSet& K = m.constraints();
  ModeSet<S> r;
  r.exact = ScalarTraits<S>::is_exact;
  std::vector<Mode> infeasible;
  for_each_subset(K.normals(), [&](Mode N) {
    for (Mode bad : infeasible)
      if (bad.subset_of(N)) return;
    // A witness in the relative interior of N's face where one exists (the other gaps > 0), so
    // that the witness of 0 is an interior point, not a corner.
    auto w = detail::touching_lp(m, N, true).solve();
    if (!w) w = detail::touching_lp(m, N, false).solve();
    if (!w) {
      infeasible.push_back(N);
      r.excluded.push_back({N, detail::farkas_certificate(m, N)});
      return;
    }
    for_each_subset(K.over_normals(N).minus(N), [&](Mode tangential) { r.modes.push_back({N | tangential, w->x}); });
  });
  std::sort(r.modes.begin(), r.modes.end(),
            [](const ModeWitness<S>& a, const ModeWitness<S>& b) { return chapter_order(a.mode, b.mode); });
  return r;
}

}  // namespace rbhd
