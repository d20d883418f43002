#pragma once

// The guard's admissible set without trying every candidate (proofs/guard_search.md):
//  - a frictionless scope is one projection (proofs/frictionless_unique.md): the active set J* of the
//    M-projection of qd⁻ onto {A_T v ≥ 0} (impact) or of M⁻¹f onto {A_S a ≥ −Ȧ_S qd}, checked by
//    the same candidate LP the enumeration runs;
//  - otherwise a tree over the complementarity decisions (a normal in J or separating; a tangential
//    sticking or sliding with a sign), cut where the partial system of the decisions so far is
//    infeasible; each leaf is the enumeration's candidate, decided by the same code.

#include "rbhd/hybrid/guard.hpp"
#include "rbhd/impl/candidate_search.ipp"
#include "rbhd/impl/guard.ipp"
#include "rbhd/solve/qp.hpp"

#include <algorithm>
#include <vector>

namespace rbhd {

namespace detail {
/// The guard's partial system (proofs/guard_search.md §1): the motion fixed by the state (qd⁻ or
/// M⁻¹ f at zero force), rows beside the scope sliding with their velocity's sign.
template <class S> bool partial_feasible(const Snapshot<S>& x, const GuardResult<S>& g, const std::vector<Choice>& choice, bool strict) {
  const ConstraintSet& K = x.constraints();
  Slip beside;
  for (auto i : K.tangentials().indices())
    if (!g.scope.contains(i) && g.scope.contains(K.alpha(i))) beside[i] = x.velocity_sign(i);
  const bool iv = g.kind == Case::impulsive;
  const PartialMotion<S> pm{iv ? x.qd : Vec<S>(x.Minv * x.f), Mat<S>(x.n(), 0), separation_offset(x, g.kind),
                            iv ? abs_values(x.qd) : Vec<S>(inverse_terms<S>(x.Minv) * abs_values(x.f))};
  return partial_system(x, g.scope, choice, beside, pm, strict).solve().has_value();
}

/// The tree search of proofs/guard_search.md §2 (search_candidates): the usual answer first (in J,
/// sticking); each leaf is decided by decide_candidate, and the answer sorted in the enumeration's
/// order.
template <class S> void admissible_by_search(const Snapshot<S>& x, GuardResult<S>& g, int max_trend_order) {
  const bool strict = g.kind == Case::impulsive || x.constant_along_flow;  // no trend can admit a zero
  const auto feasible = [&](const std::vector<Choice>& choice) { return partial_feasible(x, g, choice, strict); };
  search_candidates(x, g.scope, strict, separation_offset(x, g.kind), feasible, [&](Mode J, const Slip& inside) {
    Slip slip = slip_outside(x, J, g.scope);
    slip.insert(inside.begin(), inside.end());
    if (auto c = decide_candidate(x, g, J, slip, max_trend_order)) g.admissible.push_back(std::move(*c));
  });
  const ConstraintSet& K = x.constraints();
  std::sort(g.admissible.begin(), g.admissible.end(), [&](const Candidate<S>& a, const Candidate<S>& b) {
    return enumeration_key(K, x.sliding, g.scope, a.mode, a.slip) < enumeration_key(K, x.sliding, g.scope, b.mode, b.slip);
  });
}

/// A frictionless scope decided by its projection (proofs/frictionless_unique.md): false where it
/// does not apply (a tangential row in or beside the scope, or trends that may admit a zero) or the
/// projection's mode is not confirmed by its candidate LP; the caller then searches.
template <class S> bool admissible_by_projection(const Snapshot<S>& x, GuardResult<S>& g, int max_trend_order) {
  const ConstraintSet& K = x.constraints();
  if (!(g.kind == Case::impulsive || x.constant_along_flow) || !(g.scope & K.tangentials()).empty()) return false;
  if (x.sliding == SlidingFriction::coulomb && !(K.over_normals(g.scope) & K.tangentials()).empty()) return false;
  const Vec<S> d = separation_offset(x, g.kind);
  const auto rows = g.scope.indices();
  const Mat<S> B = rows_of<S>(x.A, rows);
  const Vec<S> bound = -rows_of<S>(d, rows);
  const Vec<S> c = g.kind == Case::impulsive ? x.qd : Vec<S>(x.Minv * x.f);
  const auto p = project_onto_polyhedron<S>(x.M, c, B, bound);
  if (!p) return false;
  Mode J;  // J* = the rows active at the projection
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto rr = static_cast<Eigen::Index>(r);
    const S slack = B.row(rr).dot(p->v) - bound[rr];
    if (Tolerance<S>::is_zero(slack, S(dot_scale<S>(B.row(rr).transpose(), p->v) + abs_value(S(bound[rr]))))) J = J.with(rows[r]);
  }
  auto cand = decide_candidate(x, g, J, Slip{}, max_trend_order);
  if (!cand) return false;
  g.admissible.push_back(std::move(*cand));
  return true;
}
}  // namespace detail

template <class S> GuardResult<S> guard_by_search(const Snapshot<S>& x, Mode I, int max_trend_order) {
  GuardResult<S> g = detail::guard_start(x, I);
  if (!detail::admissible_by_projection(x, g, max_trend_order)) detail::admissible_by_search(x, g, max_trend_order);
  detail::guard_finish(x, g, max_trend_order);
  return g;
}

template <class S> GuardResult<S> guard(const Snapshot<S>& x, Mode I, int max_trend_order) {
  // Few candidates are cheaper to try than to search: the search solves an LP at each node of its
  // tree, and for a handful of candidates those cost more than one LP per candidate (the threshold's
  // measurement: docs/performance.md §7).
  const Mode scope = impact(x) ? scope_iv(x) : scope_fa(x);
  const bool few = detail::candidate_count(x.constraints(), scope, x.sliding, 16) <= 16;
  return few ? guard_by_enumeration(x, I, max_trend_order) : guard_by_search(x, I, max_trend_order);
}

}  // namespace rbhd
