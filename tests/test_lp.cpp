// The exact feasibility LP (proofs/exact_lp.md).
#include "testing.hpp"

#include <random>
#include <sstream>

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

/// The partial system of a frictional impact (a point on two parallel walls and a third, μ = 1/2 and
/// 0), equilibrated: two homogeneous rows an ulp apart and a friction row with an entry 8e-4. Pivoting
/// on that entry raises the tableau's entries to 1250, and the rounding it spreads (2.3e-13, just
/// above the rows' own tolerance) once read as an infeasible phase 1 (the guard then had no
/// admissible mode, Units.PlanarFrictionImpactInAnyUnits). x = (0, 1, 0, 0, 0) meets every row.
TEST(LinearSystem, GrowthIsNotInfeasibility) {
  for (bool equilibrate : {false, true}) {
    LinearSystem<double> lp(5);
    const auto row = [&](std::initializer_list<double> a, double c) { lp.at_least(Vec<double>(Eigen::Map<const Vec<double>>(a.begin(), 5)), c); };
    row({1, 0, 0, 0, 0}, 0), row({0, 1, 0, 0, 0}, 0), row({0, 0, 1, 0, 0}, 0);
    row({0, 1, 0, -0x1.a36e2eb1c432dp-11, 0}, 0), row({0, 1, 0, 0x1.a36e2eb1c432dp-11, 0}, 0);
    row({0, 0, 0, 0, -1}, 0), row({0, 0, 0, 0, 1}, 0);
    row({1, 0, 1, 1, 0}, 0), row({0, 1, 0, 0, -1}, -1), row({0x1.ffffffffffffep-1, 0, 1, 1, 0}, 0);
    if (!equilibrate) lp.keep_scale();
    EXPECT_TRUE(lp.solve().has_value()) << "equilibrated: " << equilibrate;
  }
}

/// Seeded random systems with a known solution x0 (rows through x0 or beside it, each with the scale of
/// its terms; entries of
/// magnitudes 10^[−4, 0], near-copies of rows an ulp apart): every one is feasible in double.
TEST(LinearSystem, RandomFeasibleSystemsAreFeasible) {
  std::mt19937 rng(20261222);
  std::uniform_int_distribution<int> size(1, 6), coin(0, 3), exponent(-4, 0), digit(-9, 9);
  const auto entry = [&] { return coin(rng) == 0 ? 0.0 : digit(rng) * std::pow(10.0, exponent(rng)); };
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Index n = size(rng);
    Vec<double> x0(n);
    for (Eigen::Index j = 0; j < n; ++j) x0[j] = entry();
    LinearSystem<double> lp(n);
    std::vector<Vec<double>> rows;
    std::ostringstream system;
    for (int r = 0, m = size(rng) + size(rng); r < m; ++r) {
      Vec<double> a(n);
      for (Eigen::Index j = 0; j < n; ++j) a[j] = entry();
      if (!rows.empty() && coin(rng) == 0) {  // a near-copy of an earlier row
        a = rows[static_cast<std::size_t>(rng() % rows.size())];
        Eigen::Index j = 0;
        while (j + 1 < n && a[j] == 0.0) ++j;
        a[j] *= 1.0 + std::ldexp(1.0, -52);  // an ulp from the copy (a zero entry stays zero)
      }
      rows.push_back(a);
      const double slack = coin(rng) == 0 ? 0.0 : std::abs(entry());
      // a·x0 + c = slack ≥ 0, up to the rounding of c; its scale the size of the terms that formed c,
      // as every caller passes it (the LP reads a residual against it).
      lp.at_least(a, slack - a.dot(x0), a.cwiseAbs().dot(x0.cwiseAbs()) + slack);
      system << "  " << std::hexfloat << a.transpose() << " | " << slack - a.dot(x0) << "\n";
    }
    EXPECT_TRUE(lp.solve().has_value()) << "trial " << trial << ", x0 = " << std::hexfloat << x0.transpose() << ", rows:\n" << system.str();
  }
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
