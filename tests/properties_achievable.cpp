// 𝒥 and Γ̃ without trying every subset answer exactly as the enumerations they replace
// (proofs/modes_subsets.md, "The tree"; proofs/achievable_exact.md, "Without trying every
// combination"), in rational: the same modes in the same order with the same witness configurations
// and the same minimal excluded normal sets with the same certificates (random frictionless systems
// with n ≤ 4, with a redundant row, and frictional point masses in 3-D); the same achievable pairs in
// the same order with the same case, witness state and margin (random frictionless systems with
// n ≤ 3, with a redundant row at n ≤ 2, and frictional point masses in 2-D: the sizes the
// enumeration can do). Γ̃ is compared with every context searched (achievable_by_search with no
// enumerated contexts) and as `achievable` runs (contexts of at most 16 candidates enumerated).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "generators.hpp"

namespace rbhd::testing {
namespace {

using Q = rational;

/// The first difference between two 𝒥 answers, or "".
std::string modes_difference(const ModeSet<Q>& a, const ModeSet<Q>& b) {
  if (a.exact != b.exact) return "exact";
  if (a.modes.size() != b.modes.size()) return "mode count " + std::to_string(a.modes.size()) + " vs " + std::to_string(b.modes.size());
  for (std::size_t i = 0; i < a.modes.size(); ++i) {
    if (a.modes[i].mode != b.modes[i].mode) return "mode " + std::to_string(i);
    if (a.modes[i].q != b.modes[i].q) return "witness of mode " + std::to_string(i);
  }
  if (a.excluded.size() != b.excluded.size()) return "excluded count";
  for (std::size_t i = 0; i < a.excluded.size(); ++i) {
    if (a.excluded[i].normals != b.excluded[i].normals) return "excluded set " + std::to_string(i);
    if (a.excluded[i].farkas != b.excluded[i].farkas) return "certificate " + std::to_string(i);
  }
  return "";
}

/// The first difference between two Γ̃ answers, or "".
std::string achievable_difference(const AchievableSet<Q>& a, const AchievableSet<Q>& b) {
  if (a.exact != b.exact) return "exact";
  if (a.transitions.size() != b.transitions.size())
    return "pair count " + std::to_string(a.transitions.size()) + " vs " + std::to_string(b.transitions.size());
  for (std::size_t i = 0; i < a.transitions.size(); ++i) {
    const auto &s = a.transitions[i], &t = b.transitions[i];
    const std::string at = " of pair " + std::to_string(i);
    if (s.from != t.from || s.to != t.to) return "pair" + at;
    if (s.kind != t.kind) return "case" + at;
    if (s.q != t.q || s.qd != t.qd) return "witness" + at;
    if (s.margin != t.margin) return "margin" + at;
  }
  return "";
}

void same_modes(const RandomSystem& s) {
  const ModeSet<Q> e = modes_by_enumeration(s.m());
  RC_ASSERT(modes_difference(modes(s.m()), e) == "");
  RC_CLASSIFY(!e.excluded.empty(), "some normal set excluded");
}

void same_achievable(const RandomSystem& s) {
  const Input<Q> in{Q(0), s.u};
  const AchievableSet<Q> e = achievable_by_enumeration(s.m(), in);
  RC_ASSERT(achievable_difference(achievable_by_search(s.m(), in, 0), e) == "");
  RC_ASSERT(achievable_difference(achievable(s.m(), in), e) == "");
  RC_CLASSIFY(e.transitions.size() >= 10, "10+ pairs");
}

RC_GTEST_PROP(ModesSearch, FrictionlessSameAsEnumeration, ()) { same_modes(*random_system(3, false, 4)); }

RC_GTEST_PROP(ModesSearch, RedundantSameAsEnumeration, ()) { same_modes(*random_system(0, true, 4)); }

RC_GTEST_PROP(ModesSearch, SpatialFrictionSameAsEnumeration, ()) { same_modes(*random_spatial_friction_system()); }

RC_GTEST_PROP(AchievableSearch, FrictionlessSameAsEnumeration, ()) { same_achievable(*random_system(1, false, 3)); }

RC_GTEST_PROP(AchievableSearch, RedundantSameAsEnumeration, ()) { same_achievable(*random_system(0, true, 2)); }

RC_GTEST_PROP(AchievableSearch, PlanarFrictionSameAsEnumeration, ()) { same_achievable(*random_friction_system(0)); }

}  // namespace
}  // namespace rbhd::testing
