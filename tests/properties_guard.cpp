// The guard's projection and pruned search answer exactly as the enumeration of every candidate
// (proofs/guard_search.md, proofs/frictionless_unique.md): on random frictionless systems (n ≤ 4)
// and random frictional point masses in 2-D and 3-D, at impacts, at rest and at any velocity, in
// rational — the same case, scope, admissible candidates in the same order with the same slips,
// witnesses (forces, motions), uniqueness flags and margins, the same next modes, outlet and trends;
// and the explanation of every candidate (explain_guard) gives the same answer.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <optional>

#include "generators.hpp"
#include "guard_compare.hpp"

namespace rbhd::testing {
namespace {

using Q = rational;

void same_guard(const RandomSystem& s) {
  const Snapshot<Q> x = snapshot(s.m(), s.x, Input<Q>{Q(0), s.u});
  const GuardResult<Q> e = guard_by_enumeration(x, s.I);
  for (const GuardResult<Q>& g : {guard_by_search(x, s.I), guard(x, s.I)}) RC_ASSERT(guard_difference(g, e) == "");
  // The explanation (rbhd/hybrid/explain.hpp) answers as the enumeration, and with a unique force its
  // conditions decide each candidate; a scope beyond its limit is refused, never answered wrongly.
  std::optional<GuardExplanation<Q>> ex;
  try {
    ex = explain_guard(x, s.I);
  } catch (const Error& err) {
    RC_ASSERT(std::string(err.code()) == "not_supported");
  }
  if (ex) {
    RC_ASSERT(guard_difference(ex->result, e) == "");
    for (const auto& c : ex->candidates)
      if (c.force_unique)
        RC_ASSERT(c.admissible == std::all_of(c.conditions.begin(), c.conditions.end(), [](const auto& d) { return d.holds; }));
  }
  RC_CLASSIFY(e.kind == Case::impulsive, "impact");
  RC_CLASSIFY(e.admissible.size() != 1, "empty or several");
  RC_CLASSIFY(e.scope.size() >= 4, "scope of 4+ rows");
}

/// The 2-D frictional system with sliding friction `none` instead, half of the time.
RandomSystem maybe_without_sliding(RandomSystem s) {
  if (*rc::gen::inRange(0, 2) == 0) return s;
  const PolyhedralModel<Q> m = s.m();  // a copy: emplace destroys the old model first
  Vec<Q> mu(static_cast<Eigen::Index>(m.constraints().size()));
  for (std::size_t i = 0; i < m.constraints().size(); ++i) mu[static_cast<Eigen::Index>(i)] = m.friction(i);
  s.model.emplace(m.constraints(), m.mass(s.x.q), m.gap_matrix(), m.gap_offsets(), mu, m.constant_force(),
                  SlidingFriction::none, m.input_matrix());
  return s;
}

RC_GTEST_PROP(GuardSearch, FrictionlessSameAsEnumeration, ()) {
  const auto v = *rc::gen::element(Velocity::any, Velocity::impact, Velocity::resting);
  const auto s = *with_velocity(random_system(3, false, 4), v);
  RC_PRE(s.has_value());
  same_guard(*s);
}

RC_GTEST_PROP(GuardSearch, FrictionlessRedundantSameAsEnumeration, ()) {
  const auto v = *rc::gen::element(Velocity::any, Velocity::impact, Velocity::resting);
  const auto s = *with_velocity(random_system(0, true, 4), v);
  RC_PRE(s.has_value());
  same_guard(*s);
}

RC_GTEST_PROP(GuardSearch, PlanarFrictionSameAsEnumeration, ()) {
  const auto v = *rc::gen::element(Velocity::any, Velocity::impact, Velocity::resting);
  const auto s = *with_velocity(random_friction_system(3), v);
  RC_PRE(s.has_value());
  same_guard(maybe_without_sliding(*s));
}

RC_GTEST_PROP(GuardSearch, SpatialFrictionSameAsEnumeration, ()) {
  const auto v = *rc::gen::element(Velocity::any, Velocity::impact, Velocity::resting);
  const auto s = *with_velocity(random_spatial_friction_system(), v);
  RC_PRE(s.has_value());
  same_guard(*s);
}

}  // namespace
}  // namespace rbhd::testing
