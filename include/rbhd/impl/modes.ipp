#pragma once

#include "rbhd/hybrid/modes.hpp"
#include "rbhd/solve/lp.hpp"

#include <algorithm>
#include <unordered_set>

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

template <class S> ModeSet<S> modes_by_enumeration(const PolyhedralModel<S>& m) {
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

/// The tree of proofs/modes_subsets.md: a normal set N is extended only by normals after its last,
/// and only while touching_lp(N) is feasible, so every LP solved is a feasible set or a child of one.
template <class S> ModeSet<S> modes(const PolyhedralModel<S>& m) {
  const ConstraintSet& K = m.constraints();
  ModeSet<S> r;
  r.exact = ScalarTraits<S>::is_exact;
  const auto normals = K.normals().indices();
  std::vector<std::pair<Mode, Vec<S>>> feasible;  // each realisable normal set with its witness
  std::unordered_set<std::uint64_t> realisable;
  std::vector<Mode> infeasible;                   // every infeasible set tried (minimal or not)
  // The witness of N as the enumeration finds it: interior of N's face where possible, else any.
  const auto witness = [&](Mode N) {
    auto w = detail::touching_lp(m, N, true).solve();
    if (!w) w = detail::touching_lp(m, N, false).solve();
    return w;
  };
  // Every child of N is decided before any is extended, so that an infeasible sibling N ∪ {j} is
  // known when N ∪ {i, j} comes up, and that set is skipped without an LP.
  const auto visit = [&](const auto& self, Mode N, std::size_t from) -> void {
    std::vector<std::size_t> extend;
    for (std::size_t j = from; j < normals.size(); ++j) {
      const Mode C = N.with(normals[j]);
      if (std::any_of(infeasible.begin(), infeasible.end(), [&](Mode bad) { return bad.subset_of(C); })) continue;
      auto w = witness(C);
      if (!w) {
        infeasible.push_back(C);
        continue;
      }
      realisable.insert(C.bits());
      feasible.push_back({C, std::move(w->x)});
      extend.push_back(j);
    }
    for (std::size_t j : extend) self(self, N.with(normals[j]), j + 1);
  };
  if (auto w = witness(Mode())) {
    realisable.insert(0);
    feasible.push_back({Mode(), std::move(w->x)});
    visit(visit, Mode(), 0);
  } else {
    infeasible.push_back(Mode());
  }
  // The minimal infeasible sets (every set less one normal realisable), in the enumeration's order.
  std::vector<Mode> minimal;
  for (Mode C : infeasible) {
    const auto ks = C.indices();
    if (std::all_of(ks.begin(), ks.end(), [&](std::size_t k) { return realisable.count(C.without(k).bits()) > 0; })) minimal.push_back(C);
  }
  std::sort(minimal.begin(), minimal.end(), [](Mode a, Mode b) { return a.bits() < b.bits(); });
  for (Mode C : minimal) r.excluded.push_back({C, detail::farkas_certificate(m, C)});
  for (const auto& [N, q] : feasible)
    for_each_subset(K.over_normals(N).minus(N), [&](Mode tangential) { r.modes.push_back({N | tangential, q}); });
  std::sort(r.modes.begin(), r.modes.end(),
            [](const ModeWitness<S>& a, const ModeWitness<S>& b) { return chapter_order(a.mode, b.mode); });
  return r;
}

}  // namespace rbhd
