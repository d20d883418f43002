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
}  // namespace detail

template <class S> ModeSet<S> modes(const PolyhedralModel<S>& m) {
  const ConstraintSet& K = m.constraints();
  ModeSet<S> r;
  r.exact = ScalarTraits<S>::is_exact;
  std::vector<Mode> infeasible;
  for_each_subset(K.normals(), [&](Mode N) {
    for (Mode bad : infeasible)
      if (bad.subset_of(N)) return;
    const auto w = detail::touching_lp(m, N, false).solve();
    if (!w) {
      infeasible.push_back(N);
      return;
    }
    for_each_subset(K.over_normals(N).minus(N), [&](Mode tangential) { r.modes.push_back({N | tangential, w->x}); });
  });
  std::sort(r.modes.begin(), r.modes.end(),
            [](const ModeWitness<S>& a, const ModeWitness<S>& b) { return chapter_order(a.mode, b.mode); });
  return r;
}

}  // namespace rbhd
