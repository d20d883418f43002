// The guard's search against the enumeration on models that vary along the flow (box.json,
// rocking_block.json: nonlinear gaps and rows, gravity), where the search tests the closure of its
// partial systems so that every candidate whose trends the enumeration reads is reached
// (proofs/guard_search.md §1). The answers must agree on every field, in mp50.
#include <gtest/gtest.h>

#include "guard_compare.hpp"
#include "model_files.hpp"
#include "testing.hpp"

#include "rbhd/io/expression_model.hpp"

namespace rbhd::testing {
namespace {

using S = mp50;

struct Case {
  const char* model;
  std::vector<std::string> mode;
  State<S> x;
};

TEST(GuardSearchModels, SameAsEnumerationAlongTheFlow) {
  const std::vector<Case> cases{
      {"box.json", {}, state<S>({"0", "1/5", "0"}, {"0", "0", "0"})},                // flat at rest: 4 rows
      {"box.json", {"BL", "BLt", "BR", "BRt"}, state<S>({"0", "1/5", "0"}, {"0", "0", "0"})},   // resting in contact
      {"box.json", {"BL", "BR"}, state<S>({"0", "1/5", "0"}, {"1", "0", "0"})},           // sliding flat
      {"box.json", {}, state<S>({"0", "1/5", "0"}, {"1/4", "-1", "0"})},             // landing flat
      {"box.json", {}, state<S>({"0", "1/5", "0"}, {"0", "0", "1"})},                // rocking onto a corner
      {"rocking_block.json", {"L", "Lt", "R", "Rt"}, state<S>({"0", "1", "0"}, {"0", "0", "0"})},
      {"rocking_block.json", {}, state<S>({"0", "1", "0"}, {"1/2", "-1", "1/3"})},
  };
  for (const auto& c : cases) {
    const ModelSpec spec = load_model(model_path(c.model));
    const ExpressionModel<S> m(spec);
    const Mode I = spec.K.mode(c.mode);
    const Snapshot<S> x = snapshot(m, c.x);
    const GuardResult<S> e = guard_by_enumeration(x, I);
    EXPECT_EQ(guard_difference(guard_by_search(x, I), e), "") << c.model << " mode {" << spec.K.label(I) << "}";
    EXPECT_EQ(guard_difference(guard(x, I), e), "") << c.model << " mode {" << spec.K.label(I) << "}";
    EXPECT_GE(e.scope.size(), 2) << c.model;
  }
}

}  // namespace
}  // namespace rbhd::testing
