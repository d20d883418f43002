// The first difference between two guard answers, field by field and in order, or "" when they are
// the same (tests/properties_guard.cpp, tests/test_guard_search.cpp; proofs/guard_search.md).
#pragma once

#include "rbhd/rbhd.hpp"

#include <string>

namespace rbhd::testing {

template <class S> std::string guard_difference(const GuardResult<S>& g, const GuardResult<S>& e) {
  if (g.kind != e.kind) return "kind";
  if (g.touching != e.touching) return "touching";
  if (g.scope != e.scope) return "scope";
  if (g.admissible.size() != e.admissible.size())
    return "admissible count " + std::to_string(g.admissible.size()) + " vs " + std::to_string(e.admissible.size());
  for (std::size_t i = 0; i < g.admissible.size(); ++i) {
    const Candidate<S>&a = g.admissible[i], &b = e.admissible[i];
    const std::string at = " of candidate " + std::to_string(i);
    if (a.mode != b.mode) return "mode" + at;
    if (a.slip != b.slip) return "slip" + at;
    if (a.force != b.force) return "force" + at;
    if (a.motion != b.motion) return "motion" + at;
    if (a.motion_unique != b.motion_unique || a.force_unique != b.force_unique) return "uniqueness" + at;
    if (a.margin != b.margin) return "margin" + at;
  }
  if (g.stays != e.stays) return "stays";
  if (g.next != e.next) return "next";
  if (g.outlet != e.outlet) return "outlet";
  if (g.trend_order != e.trend_order) return "trend_order";
  if (g.decided != e.decided) return "decided";
  return "";
}

}  // namespace rbhd::testing
