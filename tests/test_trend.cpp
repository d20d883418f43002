// Trending orders from Taylor jets (docs/conventions.md §5; proofs/trending_orders.md): jet arithmetic against
// known series, the model's jets against its snapshot and against central differences, and guards
// whose answer only a higher-order trend decides — exact in rational, the same in double and mp50.
#include "model_files.hpp"
#include "testing.hpp"

#include "rbhd/io/expression_model.hpp"
#include "rbhd/io/oracle.hpp"
#include "rbhd/model/jet.hpp"

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

template <class S> Jet<S> series(std::initializer_list<const char*> c) {
  std::vector<S> r;
  for (const char* x : c) r.push_back(v<S>(x));
  return Jet<S>(r);
}

template <class S> ::testing::AssertionResult same_series(const Jet<S>& a, const Jet<S>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "orders " << a.size() << " != " << b.size();
  for (std::size_t p = 0; p < a.size(); ++p)
    if (auto r = same<S>(a[p], b[p]); !r) return r << " at coefficient " << p;
  return ::testing::AssertionSuccess();
}

// Field operations are exact in rational: (1 + 2t)(3 − t) = 3 + 5t − 2t², 1/(1 − t) = Σ tᵖ.
TEST(Jet, FieldOperationsAreExact) {
  using R = rational;
  const Jet<R> a = series<R>({"1", "2", "0"}), b = series<R>({"3", "-1", "0"});
  EXPECT_TRUE(same_series(a * b, series<R>({"3", "5", "-2"})));
  EXPECT_TRUE(same_series(a - b, series<R>({"-2", "3", "0"})));
  EXPECT_TRUE(same_series(R(1) / series<R>({"1", "-1", "0", "0", "0"}), series<R>({"1", "1", "1", "1", "1"})));
  EXPECT_TRUE(same_series((a * b) / b, a));
  EXPECT_TRUE(same_series(pow_int(series<R>({"1", "1", "0", "0"}), 3), series<R>({"1", "3", "3", "1"})));
  EXPECT_TRUE(same_series(2 * a + 1, series<R>({"3", "4", "0"})));  // integers are constant jets
}

// Elementary functions of x(t) = t (or 1 + t) against their Maclaurin series, in mp50.
TEST(Jet, ElementaryFunctionsMatchTheirSeries) {
  using S = mp50;
  const Jet<S> t = series<S>({"0", "1", "0", "0", "0", "0"}), one_plus_t = series<S>({"1", "1", "0", "0", "0", "0"});
  EXPECT_TRUE(same_series(exp(t), series<S>({"1", "1", "1/2", "1/6", "1/24", "1/120"})));
  EXPECT_TRUE(same_series(sin(t), series<S>({"0", "1", "0", "-1/6", "0", "1/120"})));
  EXPECT_TRUE(same_series(cos(t), series<S>({"1", "0", "-1/2", "0", "1/24", "0"})));
  EXPECT_TRUE(same_series(tan(t), series<S>({"0", "1", "0", "1/3", "0", "2/15"})));
  EXPECT_TRUE(same_series(log(one_plus_t), series<S>({"0", "1", "-1/2", "1/3", "-1/4", "1/5"})));
  EXPECT_TRUE(same_series(sqrt(one_plus_t), series<S>({"1", "1/2", "-1/8", "1/16", "-5/128", "7/256"})));
}

// A Lagrangian model along a curve: coefficient 0 is the snapshot (M, f, A), coefficient 1 of A
// along qd is Ȧ qd (nested duals, an independent derivation), and coefficient 2 of M, f and A
// matches the central second difference of the curve in mp100.
TEST(Jet, ModelAlongACurveMatchesTheSnapshotAndCentralDifferences) {
  using S = mp100;
  const ExpressionModel<S> m(load_model(model_path("two_link_arm.json")));
  const Vec<S> q0 = vec<S>({"0.7", "-0.4"}), q1 = vec<S>({"1.3", "0.9"}), q2 = vec<S>({"-0.25", "0.5"});
  const Vec<S> u = vec<S>({"0.3", "-0.2"});
  const S t0 = v<S>("0.125");
  const auto curve = [&](const S& h) { return State<S>{q0 + h * q1 + h * h * q2, q1 + S(2) * h * q2}; };
  const ModelJet<S> J = m.along(t0, u, {q0, q1, q2}, {q1, S(2) * q2});
  ASSERT_EQ(J.M.size(), 3u);
  const auto at = [&](const S& h) { return snapshot(m, curve(h), Input<S>{S(t0 + h), u}); };
  const Snapshot<S> s0 = at(S(0));
  EXPECT_TRUE(same<S>(Vec<S>(J.M[0].reshaped()), Vec<S>(s0.M.reshaped())));
  EXPECT_TRUE(same<S>(J.f[0], s0.f));
  EXPECT_TRUE(same<S>(Vec<S>(J.A[0].reshaped()), Vec<S>(s0.A.reshaped())));
  EXPECT_TRUE(same<S>(Vec<S>(J.A[1] * q1), s0.Adot_qd));
  const S h = v<S>("1e-30");
  const Snapshot<S> sp = at(h), sm = at(S(-h));
  const auto second = [&](const auto& plus, const auto& zero, const auto& minus) {
    using T = std::decay_t<decltype(plus)>;
    return T((plus - S(2) * zero + minus) / (S(2) * h * h));
  };
  // A central second difference errs by O(h²) + O(ε/h²): about 1e-60 + 1e-40 here.
  const S bound = S(1000) * (h * h + std::numeric_limits<S>::epsilon() / (h * h));
  const auto close = [&](const Mat<S>& a, const Mat<S>& b) { return max_abs<S>(Mat<S>(a - b)) < bound; };
  EXPECT_TRUE(close(J.M[2], second(sp.M, s0.M, sm.M)));
  EXPECT_TRUE(close(J.A[2], second(sp.A, s0.A, sm.A)));
  EXPECT_TRUE(close(J.f[2], second(sp.f, s0.f, sm.f)));
}

// The jet of a sliding flow with Coriolis terms and friction (the two-link arm's tip sliding up the
// wall, s = +1) against the flow itself: λ and the sliding velocity at the states q(±h), qd(±h) of
// the jet's own Taylor polynomial, by central differences in mp100.
TEST(Jet, FlowJetMatchesTheFlowAlongItsTaylorPolynomial) {
  using S = mp100;
  const ExpressionModel<S> m(load_model(model_path("two_link_arm.json")));
  const ConstraintSet& K = m.constraints();
  const Mode wall = K.mode({"wall"});
  const Slip up{{1, 1}};
  const S pi = boost::math::constants::pi<S>();
  const State<S> x0{Vec<S>((Vec<S>(2) << S(0), S(pi / 3)).finished()), vec<S>({"1", "-1"})};  // tip at x = 3/2
  const Vec<S> u = vec<S>({"0.3", "-0.2"});
  const S t0 = v<S>("0.25");
  const Snapshot<S> s = snapshot(m, x0, Input<S>{t0, u});
  const FlowJet<S> jet = flow_jet(s, contact_system(s, wall, up, Case::non_impulsive), 6);
  const auto on_jet = [&](const S& h) {
    State<S> x{Vec<S>::Zero(2), Vec<S>::Zero(2)};
    S hp(1);
    for (std::size_t p = 0; p < jet.q.size(); ++p, hp *= h) {
      x.q += hp * jet.q[p];
      if (p < jet.qd.size()) x.qd += hp * jet.qd[p];
    }
    const FlowResult<S> F = flow(m, wall, x, Input<S>{S(t0 + h), u}, up);
    return std::pair{F.lambda[0], S(m.rows(x.q).row(1).dot(x.qd))};
  };
  const S h = v<S>("1e-20");
  const auto [l0, w0] = on_jet(S(0));
  const auto [lp, wp] = on_jet(h);
  const auto [lm, wm] = on_jet(S(-h));
  // Central differences err by O(h²) + O(ε/h²), the second by O(ε/h²) too: about 1e-40 + 1e-60 here.
  const S tol = S(1000) * (h * h + std::numeric_limits<S>::epsilon() / (h * h));
  EXPECT_LT(abs_value(S(l0 - jet.force[0][0])), tol);
  EXPECT_LT(abs_value(S((lp - lm) / (2 * h) - jet.force[1][0])), tol);
  EXPECT_LT(abs_value(S((lp - 2 * l0 + lm) / (2 * h * h) - jet.force[2][0])), tol);
  EXPECT_LT(abs_value(S((wp - wm) / (2 * h) - jet.velocity[1][1])), tol);
  EXPECT_LT(abs_value(S((wp - 2 * w0 + wm) / (2 * h * h) - jet.velocity[2][1])), tol);
  EXPECT_GT(abs_value(jet.force[2][0]), S(1e-3));  // the check is not vacuous
}

// A bead outside the unit circle x² + y² ≥ 1, m = 1, gravity g = 1 (C++ Lagrangian model).
template <class S> struct Bead {
  ConstraintSet K = [] {
    ConstraintSet k;
    k.add_normal("c");
    return k;
  }();
  Eigen::Index n() const { return 2; }
  Eigen::Index inputs() const { return 0; }
  const ConstraintSet& constraints() const { return K; }
  SlidingFriction sliding_friction() const { return SlidingFriction::coulomb; }
  S friction(std::size_t) const { return S(0); }
  template <class T> T mass(Eigen::Index i, Eigen::Index j, const std::vector<T>&) const { return lift<T>(S(i == j ? 1 : 0)); }
  template <class T> T potential(const std::vector<T>& q) const { return q[1]; }
  template <class T> T gap(std::size_t, const std::vector<T>& q) const { return q[0] * q[0] + q[1] * q[1] - 1; }
  template <class T> T row(std::size_t, Eigen::Index, const std::vector<T>&) const { return lift<T>(S(0)); }
  template <class T> T force(Eigen::Index, const T&, const std::vector<T>&, const std::vector<T>&, const std::vector<T>&) const {
    return lift<T>(S(0));
  }
};

template <class S> class Trend : public ::testing::Test {};
TYPED_TEST_SUITE(Trend, Scalars);

// At the top of the circle with the critical speed v² = gR, λ = 0 and ä = 0 at order 0. On the
// circle λ(t) = (3/2)(cos θ − 1) = −3t²/4 − 3t⁴/16 + …; in free flight a(t) = t⁴/4, so ȧ = t³.
// The trends decide at order 2: the bead leaves the circle (proofs/trending_orders.md §2).
TYPED_TEST(Trend, BeadLeavesTheCircleAtTheCriticalSpeedByItsSecondOrderTrend) {
  using S = TypeParam;
  const LagrangianModel<S, Bead<S>> m{Bead<S>{}};
  const ConstraintSet& K = m.constraints();
  const Mode c = K.mode({"c"});
  const State<S> top{vec<S>({"0", "1"}), vec<S>({"1", "0"})};
  const Snapshot<S> s = snapshot(m, top);
  const FlowJet<S> on = flow_jet(s, contact_system(s, c, {}, Case::non_impulsive), 4);
  ASSERT_EQ(on.force.size(), 5u);
  const Vec<S> lambda = (Vec<S>(5) << on.force[0][0], on.force[1][0], on.force[2][0], on.force[3][0], on.force[4][0]).finished();
  EXPECT_TRUE(same<S>(lambda, vec<S>({"0", "0", "-3/4", "0", "-3/16"})));
  const FlowJet<S> off = flow_jet(s, contact_system(s, Mode(), {}, Case::non_impulsive), 3);
  ASSERT_EQ(off.velocity.size(), 5u);
  const Vec<S> w = (Vec<S>(5) << off.velocity[0][0], off.velocity[1][0], off.velocity[2][0], off.velocity[3][0], off.velocity[4][0]).finished();
  EXPECT_TRUE(same<S>(w, vec<S>({"0", "0", "0", "1", "0"})));

  const GuardResult<S> g = guard(m, c, top);
  EXPECT_EQ(g.kind, Case::non_impulsive);
  EXPECT_EQ(admissible_labels(K, g), std::vector<std::string>{"0"});
  EXPECT_FALSE(g.stays);
  EXPECT_TRUE(g.outlet);  // λ ≺ 0 on the circle
  EXPECT_EQ(g.trend_order, 2);
  EXPECT_TRUE(g.decided);
  // Read only to order 1 the zeros remain: λ counts as ⪰ 0, ä as not ≻ 0, and the answer says so.
  const GuardResult<S> short_read = guard(m, c, top, {}, 1);
  EXPECT_EQ(admissible_labels(K, short_read), std::vector<std::string>{"c"});
  EXPECT_EQ(short_read.trend_order, 1);
  EXPECT_FALSE(short_read.decided);
  EXPECT_FALSE(short_read.outlet);
  // Away from the critical speed order 0 decides.
  const GuardResult<S> slow = guard(m, c, State<S>{top.q, vec<S>({"1/2", "0"})});
  EXPECT_TRUE(slow.stays);
  EXPECT_TRUE(slow.next.empty());
  EXPECT_EQ(slow.trend_order, 0);
  EXPECT_TRUE(slow.decided);
  const GuardResult<S> fast = guard(m, c, State<S>{top.q, vec<S>({"2", "0"})});
  EXPECT_EQ(admissible_labels(K, fast), std::vector<std::string>{"0"});
  EXPECT_EQ(fast.trend_order, 0);
}

// The stated order through the oracle: read only to order 1 the bead's answer is provisional.
TEST(TrendOracle, TheStatedOrderIsARequestField) {
  Oracle o(load_model(model_path("bead.json")));
  const std::string at = R"({"op":"guard","mode":["circle"],"q":[0,1],"qd":[1,0],"scalar":"rational")";
  const json full = o.answer_line(at + "}");
  ASSERT_TRUE(full["ok"].get<bool>()) << full.dump();
  EXPECT_EQ(full["next"], json::array({json::array()}));
  EXPECT_EQ(full["trend_order"], 2);
  EXPECT_TRUE(full["trend_decided"].get<bool>());
  const json short_read = o.answer_line(at + R"(,"max_trend_order":1})");
  EXPECT_TRUE(short_read["stays"].get<bool>()) << short_read.dump();
  EXPECT_EQ(short_read["trend_order"], 1);
  EXPECT_FALSE(short_read["trend_decided"].get<bool>());
  for (const char* bad : {R"(-1)", R"(65)", R"("2")", R"(1.5)"}) {
    const json e = o.answer_line(at + R"(,"max_trend_order":)" + bad + "}");
    EXPECT_EQ(e["error"]["code"], "usage") << e.dump();
  }
}

Oracle floor_oracle(const std::string& forces, const std::string& extra_constraint = "") {
  return Oracle(parse_model(R"({"coordinates":["x","y"],"parameters":{"mu":"1/2"},"inputs":["ux","uy"],
    "mass_matrix":[["1","0"],["0","1"]],"forces":)" + forces + R"(,
    "constraints":[{"name":"floor","gap":"y"})" + extra_constraint + "]}",
                            "floor_t.json"));
}

// A force that changes sign along the flow: Y_y = t − 1 (resting on the floor at t = 1). In {floor}
// λ = 1 − t, trending negative; in {} ÿ = t − 1, so ẏ = (t − 1)²/2 ≻ 0: liftoff, decided at order 1.
// With Y_y = 1 − t the trends reverse: {} is not admissible and the state is in the outlet of {}.
TEST(TrendOracle, LiftoffAndTouchdownDecidedByTheFirstOrderTrend) {
  for (const char* scalar : {"rational", "double", "mp50"}) {
    SCOPED_TRACE(scalar);
    Oracle up = floor_oracle(R"(["ux", "uy + t - 1"])");
    const std::string at = std::string(R"(,"q":["0","0"],"qd":["0","0"],"u":["0","0"],"t":"1","scalar":")") + scalar + "\"}";
    const json g = up.answer_line(R"({"op":"guard","mode":["floor"])" + at);
    ASSERT_TRUE(g["ok"].get<bool>()) << g.dump();
    EXPECT_EQ(g["next"], json::array({json::array()}));
    EXPECT_FALSE(g["stays"].get<bool>());
    EXPECT_TRUE(g["outlet"].get<bool>());
    EXPECT_EQ(g["trend_order"], 1);
    EXPECT_TRUE(g["trend_decided"].get<bool>());
    const json free = up.answer_line(R"({"op":"guard","mode":[])" + at);
    EXPECT_TRUE(free["stays"].get<bool>()) << free.dump();
    EXPECT_FALSE(free["outlet"].get<bool>());
    Oracle down = floor_oracle(R"(["ux", "uy + 1 - t"])");
    const json d = down.answer_line(R"({"op":"guard","mode":[])" + at);
    ASSERT_TRUE(d["ok"].get<bool>()) << d.dump();
    EXPECT_EQ(d["next"], json::array({json::array({"floor"})}));
    EXPECT_FALSE(d["stays"].get<bool>());
    EXPECT_TRUE(d["outlet"].get<bool>());
    EXPECT_EQ(d["trend_order"], 1);
    EXPECT_TRUE(d["trend_decided"].get<bool>());
  }
}

// Stick-to-slip at the friction limit: Y_x = 1/2 + (t − 1), Y_y = −1, μ = 1/2, at rest at t = 1.
// Sticking needs μλ_n + λ_t = −(t − 1) ⪰ 0, which fails at order 1; sliding forward has
// ẍ = t − 1, so ẋ = (t − 1)²/2 ≻ 0; sliding backward has ẍ = 1 + (t − 1) and fails at order 0.
TEST(TrendOracle, StickToSlipAtTheFrictionLimitDecidedByTheFirstOrderTrend) {
  Oracle o = floor_oracle(R"(["ux + t - 1", "uy"])", R"(,{"name":"slide","tangent_of":"floor","row":["1","0"],"friction":"mu"})");
  const json g = o.answer_line(
      R"({"op":"guard","mode":["floor","slide"],"q":["0","0"],"qd":["0","0"],"u":["1/2","-1"],"t":"1","scalar":"rational"})");
  ASSERT_TRUE(g["ok"].get<bool>()) << g.dump();
  ASSERT_EQ(g["admissible"].size(), 1u) << g.dump();
  EXPECT_EQ(g["admissible"][0]["mode"], json::array({"floor"}));
  EXPECT_EQ(g["admissible"][0]["slip"], json({{"slide", 1}}));
  EXPECT_EQ(g["admissible"][0]["lambda"]["floor"], "1");
  EXPECT_FALSE(g["stays"].get<bool>());
  EXPECT_TRUE(g["outlet"].get<bool>());
  EXPECT_EQ(g["trend_order"], 1);
  EXPECT_TRUE(g["trend_decided"].get<bool>());
  // Half a unit of time earlier the force is inside the cone: it sticks, decided at order 0.
  const json early = o.answer_line(
      R"({"op":"guard","mode":["floor","slide"],"q":["0","0"],"qd":["0","0"],"u":["1/2","-1"],"t":"1/2","scalar":"rational"})");
  EXPECT_TRUE(early["stays"].get<bool>()) << early.dump();
  EXPECT_EQ(early["trend_order"], 0);
}

}  // namespace
}  // namespace rbhd::testing
