// The exact feasibility LP (proofs/exact_lp.md).
#include "testing.hpp"

#include <random>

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

// LinearSystem::farkas: a certificate of infeasibility (Motzkin), checked from its definition on
// closed forms (both alternatives) and on seeded random systems in exact arithmetic.
enum class Kind { eq, ge, gt };
struct Row {
  Kind kind;
  std::vector<int> a;
  int c;
};
template <class S> LinearSystem<S> build(const std::vector<Row>& rows, Eigen::Index n) {
  LinearSystem<S> lp(n);
  for (const Row& r : rows) {
    Vec<S> a(n);
    for (Eigen::Index j = 0; j < n; ++j) a[j] = S(r.a[static_cast<std::size_t>(j)]);
    if (r.kind == Kind::eq) lp.equal(a, S(r.c));
    else if (r.kind == Kind::ge) lp.at_least(a, S(r.c));
    else lp.greater(a, S(r.c));
  }
  return lp;
}
/// y ≥ 0 on inequalities, Σ y a = 0, and Σ y c < 0, or Σ y c ≤ 0 with y > 0 on a strict row.
template <class S> ::testing::AssertionResult certifies(const std::vector<Row>& rows, Eigen::Index n, const Vec<S>& y) {
  if (static_cast<std::size_t>(y.size()) != rows.size()) return ::testing::AssertionFailure() << "size";
  S yc(0), strict(0);
  Vec<S> ya = Vec<S>::Zero(n);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const S yi = y[static_cast<Eigen::Index>(i)];
    if (rows[i].kind != Kind::eq && yi < S(0)) return ::testing::AssertionFailure() << "negative multiplier " << i;
    for (Eigen::Index j = 0; j < n; ++j) ya[j] += yi * S(rows[i].a[static_cast<std::size_t>(j)]);
    yc += yi * S(rows[i].c);
    if (rows[i].kind == Kind::gt) strict += yi;
  }
  if (!same<S>(ya, Vec<S>(Vec<S>::Zero(n)))) return ::testing::AssertionFailure() << "Σ y a ≠ 0";
  if (!(yc < S(0) || (!(yc > S(0)) && strict > S(0)))) return ::testing::AssertionFailure() << "no contradiction";
  return ::testing::AssertionSuccess();
}

TYPED_TEST(LP, FarkasCertificates) {
  using S = TypeParam;
  // x ≥ 1, −x ≥ 0: y = (1, 1) sums them to the constant −1, which the rows would make ≥ 0.
  const std::vector<Row> closed = {{Kind::ge, {1}, -1}, {Kind::ge, {-1}, 0}};
  const auto y1 = build<S>(closed, 1).farkas();
  ASSERT_TRUE(y1.has_value());
  EXPECT_TRUE(certifies<S>(closed, 1, *y1));
  // x > 0, −x ≥ 0: only the strict alternative (Σ y c = 0 with a strict row).
  const std::vector<Row> open = {{Kind::gt, {1}, 0}, {Kind::ge, {-1}, 0}};
  const auto y2 = build<S>(open, 1).farkas();
  ASSERT_TRUE(y2.has_value());
  EXPECT_TRUE(certifies<S>(open, 1, *y2));
  // Feasible: no certificate.
  EXPECT_FALSE(build<S>({{Kind::ge, {1}, 0}}, 1).farkas().has_value());
}

TEST(LPRational, FarkasCertificatesOfRandomSystems) {
  std::mt19937 rng(20261215);
  std::uniform_int_distribution<int> coef(-3, 3), kind(0, 2);
  int infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Row> rows;
    for (int r = 0; r < 5; ++r) rows.push_back({static_cast<Kind>(kind(rng) == 0 ? 0 : kind(rng)), {coef(rng), coef(rng)}, coef(rng)});
    const auto lp = build<rational>(rows, 2);
    const auto y = lp.farkas();
    EXPECT_EQ(y.has_value(), !lp.solve().has_value());
    if (!y) continue;
    ++infeasible;
    EXPECT_TRUE(certifies<rational>(rows, 2, *y)) << trial;
  }
  EXPECT_GT(infeasible, 20);  // the draw makes both answers common
}

}  // namespace
}  // namespace rbhd::testing
