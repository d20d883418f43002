// The exact feasibility LP (proofs/exact_lp.md).
#include "testing.hpp"

namespace rbhd::testing {
namespace {

template <class S> class LP : public ::testing::Test {};
TYPED_TEST_SUITE(LP, Scalars);

TYPED_TEST(LP, StrictInequalitiesAreStrict) {
  using S = TypeParam;
  // x > 0, x < 0 is empty; x ≥ 0, x ≤ 0 is {0}; x > 0, x ≤ 1/3 is non-empty.
  LinearSystem<S> empty(1);
  empty.greater(vec<S>({"1"}), S(0));
  empty.greater(vec<S>({"-1"}), S(0));
  EXPECT_FALSE(empty.solve().has_value());
  LinearSystem<S> point(1);
  point.at_least(vec<S>({"1"}), S(0));
  point.at_least(vec<S>({"-1"}), S(0));
  const auto p = point.solve();
  ASSERT_TRUE(p.has_value());
  EXPECT_TRUE(same<S>(p->x[0], S(0)));
  LinearSystem<S> half_open(1);
  half_open.greater(vec<S>({"1"}), S(0));
  half_open.at_least(vec<S>({"-1"}), v<S>("1/3"));
  const auto h = half_open.solve();
  ASSERT_TRUE(h.has_value());
  EXPECT_GT(h->x[0], S(0));
  EXPECT_LE(h->x[0], v<S>("1/3"));
}

TYPED_TEST(LP, EqualitiesFreeVariablesAndRedundantRows) {
  using S = TypeParam;
  // x + y = 2, 2x + 2y = 4 (redundant), x − y > 1, y ≥ −1: feasible, e.g. (3/2, 1/2).
  LinearSystem<S> lp(2);
  lp.equal(vec<S>({"1", "1"}), S(-2));
  lp.equal(vec<S>({"2", "2"}), S(-4));
  lp.greater(vec<S>({"1", "-1"}), S(-1));
  lp.at_least(vec<S>({"0", "1"}), S(1));
  const auto w = lp.solve();
  ASSERT_TRUE(w.has_value());
  EXPECT_TRUE(same<S>(S(w->x[0] + w->x[1]), S(2)));
  EXPECT_GT(w->x[0] - w->x[1], S(1));
  EXPECT_GE(w->x[1], S(-1));
  EXPECT_TRUE(same<S>(w->slack, S(1)));  // the slack is capped at 1 and reachable here
  // Inconsistent equalities are infeasible.
  LinearSystem<S> bad(2);
  bad.equal(vec<S>({"1", "1"}), S(-2));
  bad.equal(vec<S>({"1", "1"}), S(-3));
  EXPECT_FALSE(bad.solve().has_value());
}

TYPED_TEST(LP, DegenerateVerticesTerminate) {
  using S = TypeParam;
  // A degenerate cone: many constraints through the origin; Bland's rule must not cycle.
  LinearSystem<S> lp(3);
  for (const auto& r : {vec<S>({"1", "0", "0"}), vec<S>({"0", "1", "0"}), vec<S>({"1", "1", "-1"}),
                        vec<S>({"1", "-1", "1"}), vec<S>({"-1", "1", "1"}), vec<S>({"2", "1", "1"})})
    lp.at_least(r, S(0));
  lp.greater(vec<S>({"1", "1", "1"}), S(0));
  const auto w = lp.solve();
  ASSERT_TRUE(w.has_value());
  EXPECT_GT(w->x.sum(), S(0));
}

TYPED_TEST(LP, NoVariables) {
  using S = TypeParam;
  LinearSystem<S> yes(0), no(0);
  yes.greater(Vec<S>(0), v<S>("1/7"));
  yes.at_least(Vec<S>(0), S(0));
  no.greater(Vec<S>(0), S(0));
  EXPECT_TRUE(yes.solve().has_value());
  EXPECT_FALSE(no.solve().has_value());
  EXPECT_TRUE(same<S>(*yes.smallest_inequality(Vec<S>(0)), S(0)));
}

}  // namespace
}  // namespace rbhd::testing
