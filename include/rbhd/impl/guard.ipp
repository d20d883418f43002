#pragma once

#include "rbhd/hybrid/guard.hpp"
#include "rbhd/hybrid/scope.hpp"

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
/// The outlet (8) at a state already known to be in D_I.
template <class S> bool outlet_at(const Snapshot<S>& x, Mode I);
}  // namespace detail

template <class S> GuardResult<S> guard(const Snapshot<S>& x, Mode I) {
  detail::require_in_domain(x, I);
  const ConstraintSet& K = x.constraints();
  GuardResult<S> g;
  g.decided = true;
  g.mode = I;
  g.touching = touching(x);
  g.kind = impact(x) ? Case::impulsive : Case::non_impulsive;
  g.scope = g.kind == Case::impulsive ? scope_iv(x) : scope_fa(x);
  const Vec<S> d = g.kind == Case::impulsive ? Vec<S>(Vec<S>::Zero(x.A.rows())) : x.Adot_qd;
  for_each_subset(g.scope, [&](Mode J) {
    if (!K.alpha_closed(J)) return;
    const Mode choose = sliding_rows(K, J, x.sliding) & g.scope;
    detail::for_each_slip(choose, detail::slip_outside(x, J, g.scope), [&](const Slip& slip) {
      const ContactSystem<S> sys = contact_system(x, J, slip, g.kind);
      if (!sys.force.consistent) return;  // no solution of its equations: not admissible
      LinearSystem<S> lp(sys.force.nullspace.cols());
      const Affine<S> F = sys.force_map(), Mo = sys.motion_map();
      add_admissibility_rows(lp, x, sys.rows, F, sys.force_scale);
      add_separation_rows(lp, x, g.scope, J, slip, Mo, d, sys.motion_scale);
      const auto w = lp.solve();
      if (!w) {
        // Order 0 of a varying quantity: a candidate rejected only because a strict quantity is
        // zero now might be admissible at a higher order, which rbhd does not examine yet.
        if (!x.constant_along_flow) {
          LinearSystem<S> relaxed(sys.force.nullspace.cols());
          add_admissibility_rows(relaxed, x, sys.rows, F, sys.force_scale);
          add_separation_rows(relaxed, x, g.scope, J, slip, Mo, d, sys.motion_scale, false);
          if (relaxed.solve()) g.decided = false;
        }
        return;
      }
      Candidate<S> c;
      c.mode = J;
      c.slip = sys.slip;
      c.force = F.L * w->x + F.c;
      c.motion = Mo.L * w->x + Mo.c;
      c.motion_unique = sys.motion_unique;
      c.force_unique = sys.force.unique();
      c.margin = lp.smallest_inequality(w->x);
      if (!x.constant_along_flow && c.margin && !(*c.margin > Tolerance<S>::absolute(S(S(1) + sys.force_scale + sys.motion_scale))))
        g.decided = false;  // admissible only by a quantity that is zero now: its trend decides
      // Invariant: the chosen force meets its inequalities (exactly in rational).
      RBHD_ASSERT(!c.margin || !(*c.margin < -Tolerance<S>::absolute(S(S(1) + sys.force_scale + sys.motion_scale))));
      g.admissible.push_back(std::move(c));
    });
  });
  for (const auto& c : g.admissible) {
    if (c.mode == I) g.stays = true;
    else if (std::find(g.next.begin(), g.next.end(), c.mode) == g.next.end()) g.next.push_back(c.mode);
  }
  g.outlet = detail::outlet_at(x, I);  // the state was checked above
  return g;
}

template <class S> bool outlet(const Snapshot<S>& x, Mode I) {
  detail::require_in_domain(x, I);
  return detail::outlet_at(x, I);
}

namespace detail {
template <class S> bool outlet_at(const Snapshot<S>& x, Mode I) {
  const ConstraintSet& K = x.constraints();
  const Mode T = touching(x);
  Mode resting;  // touching normals outside I at zero velocity: their trend is the acceleration's
  for (auto k : T.minus(I).indices()) {
    const int v = x.velocity_sign(k);
    if (v < 0) return true;  // impact
    if (v == 0) resting = resting.with(k);
  }
  Mode free_rows;  // sliding rows of I at zero velocity: either direction may continue
  for (auto i : sliding_rows(K, I, x.sliding).indices())
    if (x.velocity_sign(i) == 0) free_rows = free_rows.with(i);
  bool continues = false;
  detail::for_each_slip(free_rows, detail::slip_outside(x, I, free_rows), [&](const Slip& slip) {
    const ContactSystem<S> sys = contact_system(x, I, slip, Case::non_impulsive);
    if (continues || !sys.force.consistent) return;
    LinearSystem<S> lp(sys.force.nullspace.cols());
    const Affine<S> Mo = sys.motion_map();
    add_admissibility_rows(lp, x, sys.rows, sys.force_map(), sys.force_scale);
    for (auto k : resting.indices()) {
      const auto kk = static_cast<Eigen::Index>(k);
      lp.at_least((x.A.row(kk) * Mo.L).transpose(), x.A.row(kk).dot(Mo.c) + x.Adot_qd[kk],
                  S(dot_scale<S>(x.A.row(kk).transpose(), Vec<S>::Constant(x.n(), sys.motion_scale)) +
                    abs_value(S(x.Adot_qd[kk]))));
    }
    continues = lp.solve().has_value();
  });
  return !continues;
}
}  // namespace detail

}  // namespace rbhd
