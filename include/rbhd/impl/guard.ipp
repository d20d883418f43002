#pragma once

#include "rbhd/hybrid/guard.hpp"
#include "rbhd/hybrid/scope.hpp"
#include "rbhd/hybrid/trend.hpp"

#include <algorithm>

namespace rbhd {

namespace detail {
/// Sliding rows of J outside `scope` slide on with the sign of their (non-zero) velocity.
template <class S> Slip slip_outside(const Snapshot<S>& x, Mode J, Mode scope) {
  Slip s;
  for (auto i : sliding_rows(x.constraints(), J, x.sliding).minus(scope).indices()) {
    const int v = x.velocity_sign(i);
    RBHD_DEMAND(v != 0);  // a row with zero velocity and a touching, resting normal is in I_FA
    s[i] = v;
  }
  return s;
}
}  // namespace detail

namespace detail {
/// A snapshot inside an execution: its zero tests have the run's floors (Snapshot::floor).
template <class S> bool in_execution(const Snapshot<S>& x) { return x.floor.q != S(0) || x.floor.qd != S(0); }

/// The outlet (8) at a state already known to be in D_I, with whether its trends were decided.
struct Outlet {
  bool outlet = false;
  bool decided = true;
  int order = 0;
};
template <class S> Outlet outlet_at(const Snapshot<S>& x, Mode I, int max_trend_order);

/// Whether order 0 leaves a test open: for models that vary along the flow, a candidate admitted
/// only with a zero margin, or rejected only because a strict quantity is zero now. `relative` is
/// the LP's relative margin (LinearSystem::relative_margin): each inequality against the size of its
/// own terms, so the test does not depend on the units (docs/conventions.md §8).
template <class S> bool zero_at_order_0(const Snapshot<S>& x, const std::optional<S>& relative) {
  return !x.constant_along_flow && relative && !(*relative > Tolerance<S>::relative());
}
}  // namespace detail

namespace detail {
template <class S> GuardResult<S> guard_start(const Snapshot<S>& x, Mode I) {
  require_in_domain(x, I);
  GuardResult<S> g;
  g.decided = true;
  g.mode = I;
  g.touching = touching(x);
  g.kind = impact(x) ? Case::impulsive : Case::non_impulsive;
  g.scope = g.kind == Case::impulsive ? scope_iv(x) : scope_fa(x);
  return g;
}

template <class S> Vec<S> separation_offset(const Snapshot<S>& x, Case kind) {
  return kind == Case::impulsive ? Vec<S>(Vec<S>::Zero(x.A.rows())) : x.Adot_qd;
}

template <class S>
std::optional<Candidate<S>> decide_candidate(const Snapshot<S>& x, GuardResult<S>& g, Mode J, const Slip& slip, int max_trend_order) {
  const Vec<S> d = separation_offset(x, g.kind);
  const ContactSystem<S> sys = contact_system(x, J, slip, g.kind);
  if (!sys.force.consistent) return std::nullopt;  // no solution of its equations: not admissible
  LinearSystem<S> lp(sys.force.nullspace.cols());
  if (in_execution(x)) lp.keep_scale();
  const Affine<S> F = sys.force_map(), Mo = sys.motion_map();
  add_admissibility_rows(lp, x, sys.rows, F, sys.force_scale);
  const Mat<S> L_terms = sys.W_terms * abs_values(sys.force.nullspace);  // the terms of Mo.L = W N
  add_separation_rows(lp, x, g.scope, J, slip, Mo, d, sys.motion_terms, true, L_terms);
  const auto w = lp.solve();
  const Vec<S> y = w ? w->x : Vec<S>(Vec<S>::Zero(F.L.cols()));
  // Order 0 decides unless a deciding quantity is zero now (impacts have no trends: eq. 5's
  // impulsive inequalities are plain). Then the trends decide, where the jet is defined.
  bool admit = w.has_value(), tie = false;
  if (g.kind == Case::non_impulsive && !x.constant_along_flow) {
    if (w) {
      tie = zero_at_order_0(x, lp.relative_margin(y));
    } else {
      LinearSystem<S> relaxed(sys.force.nullspace.cols());
      if (in_execution(x)) relaxed.keep_scale();
      add_admissibility_rows(relaxed, x, sys.rows, F, sys.force_scale);
      add_separation_rows(relaxed, x, g.scope, J, slip, Mo, d, sys.motion_terms, false, L_terms);
      tie = relaxed.solve().has_value();
    }
  }
  if (tie && max_trend_order > 0 && x.along && sys.force.unique()) {
    std::vector<std::pair<Eigen::Index, S>> separating;
    for_each_separating_row(x, g.scope, J, slip, [&](Eigen::Index k, const S& sigma) { separating.emplace_back(k, sigma); });
    const TrendDecision t = decide_by_trends(x, sys, separating, {}, max_trend_order);
    admit = t.holds;
    g.trend_order = std::max(g.trend_order, t.order);
    if (!t.decided) g.decided = false;
  } else if (tie) {
    g.decided = false;  // order 0 only, a set of forces, or no jet: the trends are not read
  }
  if (!admit) return std::nullopt;
  Candidate<S> c;
  c.mode = J;
  c.slip = sys.slip;
  c.force = F.L * y + F.c;
  c.motion = Mo.L * y + Mo.c;
  c.motion_unique = sys.motion_unique;
  c.force_unique = sys.force.unique();
  c.margin = lp.smallest_inequality(y);
  // Invariant: a candidate admitted at order 0 meets its inequalities (exactly in rational), to the
  // tolerance of the tableau that found it (its growth, LinearSystem::solve).
  RBHD_ASSERT(!w || !c.margin || !(*lp.relative_margin(y) < -Tolerance<S>::relative() * w->growth));
  return c;
}

template <class S> void guard_finish(const Snapshot<S>& x, GuardResult<S>& g, int max_trend_order) {
  for (const auto& c : g.admissible) {
    if (c.mode == g.mode) g.stays = true;
    else if (std::find(g.next.begin(), g.next.end(), c.mode) == g.next.end()) g.next.push_back(c.mode);
  }
  const Outlet o = outlet_at(x, g.mode, max_trend_order);  // the state was checked by guard_start
  g.outlet = o.outlet;
  g.trend_order = std::max(g.trend_order, o.order);
  if (!o.decided) g.decided = false;
}
}  // namespace detail

template <class S> GuardResult<S> guard_by_enumeration(const Snapshot<S>& x, Mode I, int max_trend_order) {
  GuardResult<S> g = detail::guard_start(x, I);
  const ConstraintSet& K = x.constraints();
  for_each_subset(g.scope, [&](Mode J) {
    if (!K.alpha_closed(J)) return;
    const Mode choose = sliding_rows(K, J, x.sliding) & g.scope;
    detail::for_each_slip(choose, detail::slip_outside(x, J, g.scope), [&](const Slip& slip) {
      if (auto c = detail::decide_candidate(x, g, J, slip, max_trend_order)) g.admissible.push_back(std::move(*c));
    });
  });
  detail::guard_finish(x, g, max_trend_order);
  return g;
}

template <class S> bool outlet(const Snapshot<S>& x, Mode I, int max_trend_order) {
  detail::require_in_domain(x, I);
  return detail::outlet_at(x, I, max_trend_order).outlet;
}

namespace detail {
template <class S> Outlet outlet_at(const Snapshot<S>& x, Mode I, int max_trend_order) {
  const ConstraintSet& K = x.constraints();
  const Mode T = touching(x);
  Mode resting;  // touching normals outside I at zero velocity: their trend is the acceleration's
  for (auto k : T.minus(I).indices()) {
    const int v = x.velocity_sign(k);
    if (v < 0) return {true, true, 0};  // impact
    if (v == 0) resting = resting.with(k);
  }
  Mode free_rows;  // sliding rows of I at zero velocity: either direction may continue
  for (auto i : sliding_rows(K, I, x.sliding).indices())
    if (x.velocity_sign(i) == 0) free_rows = free_rows.with(i);
  Outlet o;
  bool continues = false, open = false;  // some slip continues; some slip's trends were still zero
  detail::for_each_slip(free_rows, detail::slip_outside(x, I, free_rows), [&](const Slip& slip) {
    const ContactSystem<S> sys = contact_system(x, I, slip, Case::non_impulsive);
    if (continues || !sys.force.consistent) return;
    LinearSystem<S> lp(sys.force.nullspace.cols());
    if (in_execution(x)) lp.keep_scale();
    const Affine<S> Mo = sys.motion_map();
    add_admissibility_rows(lp, x, sys.rows, sys.force_map(), sys.force_scale);
    for (auto k : resting.indices()) {
      const auto kk = static_cast<Eigen::Index>(k);
      lp.at_least((x.A.row(kk) * Mo.L).transpose(), x.A.row(kk).dot(Mo.c) + x.Adot_qd[kk],
                  S(dot_scale<S>(x.A.row(kk).transpose(), sys.motion_terms) +
                    abs_value(S(x.Adot_qd[kk]))));
    }
    const auto w = lp.solve();
    if (!w) return;  // some force or resting normal is negative at order 0
    if (!detail::zero_at_order_0(x, lp.relative_margin(w->x))) {
      continues = true;
      return;
    }
    if (max_trend_order == 0 || !x.along || !sys.force.unique()) {  // a zero at order 0 whose trend is not read
      open = true;
      return;
    }
    std::vector<std::pair<Eigen::Index, S>> weak;
    for (auto k : resting.indices()) weak.emplace_back(static_cast<Eigen::Index>(k), S(1));
    const TrendDecision t = decide_by_trends(x, sys, {}, weak, max_trend_order);
    o.order = std::max(o.order, t.order);
    if (!t.decided) open = true;
    else if (t.holds) continues = true;
  });
  // Read "the state leaves I" where no slip continues for sure; a zero still open counts as
  // continuing (⪰ 0 holds), undecided.
  o.outlet = !continues && !open;
  o.decided = continues || !open;
  return o;
}
}  // namespace detail

}  // namespace rbhd
