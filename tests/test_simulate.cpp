// Hybrid executions against closed forms (proofs/simulate_chapter.md, proofs/simulate_bodies.md):
// event times and post-event states within 1e-12 relative in double and 1e-40 in mp50, with the
// same sequence of modes.
#include "simulating.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace rbhd::testing {
namespace {

template <class S> Vec<S> v2(const S& a, const S& b) {
  Vec<S> r(2);
  r << a, b;
  return r;
}

/// "from>to" for each event, in the chapter's labels.
template <class S> std::vector<std::string> sequence(const ConstraintSet& K, const Simulation<S>& r) {
  std::vector<std::string> s;
  for (const auto& e : r.events) s.push_back(K.label(e.from) + ">" + K.label(e.to));
  return s;
}

template <class S> class SimulateChapter : public ::testing::Test {};
using Floating = ::testing::Types<double, mp50>;
TYPED_TEST_SUITE(SimulateChapter, Floating);

// proofs/simulate_chapter.md §A: wall 3, corner 23 (liftoff from 3 by the impact), wall 3, corner 34.
TYPED_TEST(SimulateChapter, WallsCornersLiftoff) {
  using S = TypeParam;
  const auto m = chapter_example<S>();
  const auto& K = m.constraints();
  const auto r = simulate(m, Mode(), State<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(0))}, constant(v2<S>(S(0), S(-10))), S(20));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence(K, r), (std::vector<std::string>{"0>3", "3>2", "2>3", "3>34"}));
  using std::sqrt;
  const S t1 = sqrt(v<S>("0.2"));
  EXPECT_TRUE(close(r.events[0].t, t1));
  EXPECT_TRUE(close(r.events[0].q, v2<S>(t1, S(-1))));
  EXPECT_TRUE(close(r.events[0].qd_plus, v2<S>(S(1), S(0))));
  EXPECT_TRUE(close(r.events[1].t, S(1)));
  EXPECT_TRUE(close(r.events[1].q, v2<S>(S(1), S(-1))));
  EXPECT_TRUE(close(r.events[1].qd_plus, v2<S>(v<S>("0.2"), v<S>("0.4"))));
  EXPECT_TRUE(close(r.events[2].t, v<S>("1.1")));
  EXPECT_TRUE(close(r.events[2].qd_plus, v2<S>(v<S>("-0.2"), S(0))));
  EXPECT_TRUE(close(r.events[3].t, v<S>("16.1")));
  EXPECT_TRUE(close(r.events[3].q, v2<S>(S(-2), S(-1))));
  EXPECT_TRUE(close(r.events[3].qd_plus, v2<S>(S(0), S(0))));
  EXPECT_EQ(r.mode, mode(K, "34"));
  EXPECT_TRUE(close(r.x.q, v2<S>(S(-2), S(-1))));
  EXPECT_EQ(r.t, S(20));
  for (std::size_t i = 0; i < r.events.size(); ++i) EXPECT_EQ(r.events[i].j, i + 1);
}

// proofs/simulate_chapter.md §B: an impact into {3} and, at the same instant, liftoff to {} (j = 1, 2).
TYPED_TEST(SimulateChapter, InstantaneousChain) {
  using S = TypeParam;
  using std::sqrt;
  const auto m = chapter_example<S>();
  const auto& K = m.constraints();
  const auto r = simulate(m, Mode(), State<S>{v2<S>(S(0), S(0)), v2<S>(v<S>("1/2"), S(-2))},
                          constant(v2<S>(S(0), S(1))), S(5));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence(K, r), (std::vector<std::string>{"0>3", "3>0", "0>1", "1>12"}));
  const S t1 = S(2) - sqrt(S(2));
  EXPECT_TRUE(close(r.events[0].t, t1));
  EXPECT_EQ(r.events[0].cause, EventCause::impact);
  EXPECT_EQ(r.events[0].kind, Case::impulsive);
  EXPECT_TRUE(close(r.events[0].qd_minus, v2<S>(v<S>("1/2"), S(-sqrt(S(2))))));
  EXPECT_TRUE(close(r.events[0].qd_plus, v2<S>(v<S>("1/2"), S(0))));
  EXPECT_EQ(r.events[1].t, r.events[0].t);  // the same instant, the next j
  EXPECT_EQ(r.events[1].j, 2u);
  EXPECT_EQ(r.events[1].cause, EventCause::chain);
  EXPECT_EQ(r.events[1].kind, Case::non_impulsive);
  EXPECT_TRUE(close(r.events[1].qd_plus, v2<S>(v<S>("1/2"), S(0))));
  EXPECT_TRUE(close(r.events[2].t, S(4) - sqrt(S(2))));
  EXPECT_TRUE(close(r.events[2].qd_minus, v2<S>(v<S>("1/2"), S(2))));
  EXPECT_TRUE(close(r.events[3].t, S(4)));
  EXPECT_TRUE(close(r.events[3].q, v2<S>(S(2), S(1))));
  EXPECT_TRUE(close(r.events[3].qd_plus, v2<S>(S(0), S(0))));
  EXPECT_EQ(r.mode, mode(K, "12"));
}

// proofs/simulate_chapter.md §C: λ_3 = 10 − 20t reaches zero at t = 1/2 (liftoff), then a cubic arc.
TYPED_TEST(SimulateChapter, LiftoffUnderRampInput) {
  using S = TypeParam;
  using std::cbrt;
  using boost::multiprecision::cbrt;
  const auto m = chapter_example<S>();
  const auto& K = m.constraints();
  const InputFunction<S> ramp = [](const S& t) { return v2<S>(S(0), S(S(-10) + S(20) * t)); };
  const auto r = simulate(m, mode(K, "3"), State<S>{v2<S>(S(0), S(-1)), v2<S>(S(1), S(0))}, ramp, S(3));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence(K, r), (std::vector<std::string>{"3>0", "0>1", "1>12"}));
  EXPECT_EQ(r.events[0].cause, EventCause::liftoff);
  EXPECT_TRUE(close(r.events[0].t, v<S>("1/2")));
  EXPECT_TRUE(close(r.events[0].q, v2<S>(v<S>("1/2"), S(-1))));
  const S t2 = v<S>("1/2") + cbrt(v<S>("0.6"));
  EXPECT_TRUE(close(r.events[1].t, t2));
  EXPECT_TRUE(close(r.events[1].q, v2<S>(t2, S(1))));
  EXPECT_TRUE(close(r.events[1].qd_minus, v2<S>(S(1), S(S(10) * (t2 - v<S>("1/2")) * (t2 - v<S>("1/2"))))));
  EXPECT_TRUE(close(r.events[2].t, S(2)));
  EXPECT_TRUE(close(r.events[2].qd_plus, v2<S>(S(0), S(0))));
  EXPECT_EQ(r.mode, mode(K, "12"));
}

/// The grazing start of proofs/simulate_chapter.md §D: y = 1/2 + v t − 5t², apex 1 + ε.
template <class S> State<S> grazing_start(const S& eps) {
  using std::sqrt;
  return State<S>{v2<S>(S(0), v<S>("1/2")), v2<S>(S(0), S(sqrt(S(S(20) * (v<S>("1/2") + eps)))))};
}

// §D: the gap of wall 1 dips to −ε and back within one step; the impact must be found even when
// each step is examined only at its ends (samples = 1).
TYPED_TEST(SimulateChapter, GrazingIsNotMissed) {
  using S = TypeParam;
  using std::sqrt;
  const auto m = chapter_example<S>();
  const auto& K = m.constraints();
  const S eps = v<S>("1e-6");
  for (int samples : {1, 8}) {
    SimulationOptions<S> o;
    o.samples = samples;
    const auto x0 = grazing_start(eps);
    const auto r = simulate(m, Mode(), x0, constant(v2<S>(S(0), S(-10))), v<S>("1/2"), o);
    ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
    // It touches wall 1 at rest: impact into {1}, then gravity lifts it off at once.
    ASSERT_EQ(sequence(K, r), (std::vector<std::string>{"0>1", "1>0"})) << "samples = " << samples;
    const S vy = x0.qd[1];
    const S t = (vy - sqrt(S(vy * vy - S(10)))) / S(10);
    EXPECT_TRUE(close(r.events[0].t, t));
    EXPECT_TRUE(close(r.events[0].qd_plus, v2<S>(S(0), S(0))));
    // The gap is negative for 2√(2ε/10) s; the steps are far longer, so a step holds the whole dip.
    const S dip = S(2) * sqrt(S(S(2) * eps / S(10)));
    EXPECT_GT(S(r.events[0].t / S(static_cast<double>(r.stats.steps))), S(S(10) * dip));
  }
}

// proofs/simulate_method.md (h): the grazing root is ill-conditioned (the gap's slope at t₋ is √(20ε)).
// Reference: the root of 1/2 − v t + 5t², t₋ = (v − √(v² − 10))/10, in mp50 from the double v of the start.
// Measured (relative): ε = 1e-6, 1.4e-14 at the default tol and 5.0e-14 at tol 1e-10; ε = 1e-9 (slope 1.4e-4),
// 2.1e-12 and 5.8e-13. The bounds hold them with a margin of about 3.
TEST(SimulateEventTimes, GrazingRootInDouble) {
  const auto m = chapter_example<double>();
  for (const char* eps : {"1e-6", "1e-9"}) {
    for (double tol : {0.0, 1e-10}) {
      SimulationOptions<double> o;
      o.tol = tol;
      const auto x0 = grazing_start(v<double>(eps));
      const auto r = simulate(m, Mode(), x0, constant(v2<double>(0, -10)), 0.5, o);
      ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
      ASSERT_FALSE(r.events.empty());
      const mp50 vy(x0.qd[1]), t = (vy - sqrt(mp50(vy * vy - 10))) / 10;
      const double error = static_cast<double>(mp50(abs(mp50(r.events[0].t) - t) / t));
      const bool moderate = std::string(eps) == "1e-6";
      EXPECT_LE(error, moderate ? (tol == 0 ? 5e-14 : 1.5e-13) : (tol == 0 ? 6e-12 : 2e-12)) << "ε = " << eps << ", tol " << tol;
    }
  }
}

// proofs/simulate_method.md (j): the same roots asked again of the model in mp50 from the arc's start
// (SimulationOptions::refine, what `rbhd simulate` does in double): the arithmetic's error is gone, and the
// root is the double nearest the exact one of the double start. Measured 1.6e-17 (ε = 1e-6) and 7.6e-17
// (ε = 1e-9) through the command line (proofs/scripts/event_time_errors.py); bound 2.2e-16, one ulp.
TEST(SimulateEventTimes, GrazingRootRefinedInMp50) {
  const auto m = chapter_example<double>();
  const auto wide = chapter_example<mp50>();
  for (const char* eps : {"1e-6", "1e-9"}) {
    SimulationOptions<double> o;
    const InputFunction<double> u = constant(v2<double>(0, -10));
    o.refine = refinement(wide, u);
    const auto x0 = grazing_start(v<double>(eps));
    const auto r = simulate(m, Mode(), x0, u, 0.5, o);
    ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
    ASSERT_FALSE(r.events.empty());
    EXPECT_GE(r.stats.refinements, 1u);
    const mp50 vy(x0.qd[1]), t = (vy - sqrt(mp50(vy * vy - 10))) / 10;
    EXPECT_LE(static_cast<double>(mp50(abs(mp50(r.events[0].t) - t) / t)), std::numeric_limits<double>::epsilon()) << "ε = " << eps;
  }
}

// proofs/simulate_method.md (h): an impact's snap puts q on the contact to the last bit. In the chapter's
// §A a floor gap left at rounding's 16ε after t₁ (1.3e-15 with the compensated stepper's dense output)
// moved t₃ by 3.4e-15 and, through the slide at 0.2 after it (dt₄/dt₃ = 15·4/0.2 = 300), t₄ = 16.1 by
// 9.6e-13. Snapped, q at t₁ is on the floor exactly; t₂ and t₃ are within 1 ulp (t₃ is the double just
// below 1.1) and t₄ is measured off by 3.3e-14, 300 times t₃'s; the bound 1e-13 is t₃ within 1.5 ulp.
TEST(SimulateEventTimes, ImpactsSnapOntoTheContactToTheLastBit) {
  const auto m = chapter_example<double>();
  const auto r = simulate(m, Mode(), State<double>{v2<double>(0, 0), v2<double>(1, 0)}, constant(v2<double>(0, -10)), 20.0);
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence(m.constraints(), r), (std::vector<std::string>{"0>3", "3>2", "2>3", "3>34"}));
  EXPECT_EQ(r.events[0].q[1], -1.0);  // wall 3, y = −1
  const double ulp = std::numeric_limits<double>::epsilon();
  EXPECT_LE(std::abs(r.events[1].t - 1.0), ulp);
  EXPECT_LE(std::abs(r.events[2].t - 1.1), 1.1 * ulp);
  EXPECT_LE(std::abs(r.events[3].t - 16.1), 1e-13);
}

TYPED_TEST(SimulateChapter, NearMissHasNoEvent) {
  using S = TypeParam;
  const auto m = chapter_example<S>();
  const auto x0 = grazing_start(S(-v<S>("1e-6")));
  const auto r = simulate(m, Mode(), x0, constant(v2<S>(S(0), S(-10))), v<S>("1/2"));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  EXPECT_TRUE(r.events.empty());
  const S t = v<S>("1/2");
  EXPECT_TRUE(close(r.x.q, v2<S>(S(0), S(v<S>("1/2") + x0.qd[1] * t - S(5) * t * t))));
  EXPECT_TRUE(close(r.x.qd, v2<S>(S(0), S(x0.qd[1] - S(10) * t))));
}

// ---- statuses: the events up to a stop are always returned -------------------------------------

/// A point on a frictional floor (μ) with the Painlevé mass matrix [[1, 1], [1, 2]] (proofs/painleve.md).
template <class S> PolyhedralModel<S> painleve(const S& mu) {
  ConstraintSet K;
  K.add_normal("n");
  K.add_tangential("t", "n");
  Mat<S> M(2, 2), C(2, 2);
  M << S(1), S(1), S(1), S(2);
  C << S(0), S(1), S(1), S(0);
  Vec<S> friction(2);
  friction << S(0), mu;
  return PolyhedralModel<S>(K, M, C, Vec<S>(Vec<S>::Zero(2)), friction);
}

/// Sliding left (s = −1) on the Painlevé floor with μ = 2 under the force f.
template <class S> Simulation<S> painleve_slide(const PolyhedralModel<S>& m, const S& fx, const S& fy) {
  return simulate(m, m.constraints().mode({"n"}), State<S>{v2<S>(S(0), S(0)), v2<S>(S(-1), S(0))}, constant(v2<S>(fx, fy)), S(1));
}

// With f = (0, 1), liftoff and sliding are both admissible (indeterminate): ambiguous, with the set.
TYPED_TEST(SimulateChapter, AmbiguousStopsWithTheAdmissibleSet) {
  using S = TypeParam;
  const auto m = painleve<S>(S(2));
  const auto r = painleve_slide(m, S(0), S(1));
  EXPECT_EQ(r.status, SimulationStatus::ambiguous);
  ASSERT_EQ(r.admissible.size(), 2u);
  EXPECT_EQ(r.admissible[0].mode, Mode());
  EXPECT_EQ(r.admissible[1].mode, m.constraints().mode({"n"}));
  EXPECT_EQ(r.t, S(0));
  EXPECT_NE(r.message.find("several admissible modes"), std::string::npos);
}

// With f = (1, 0) no mode is admissible (inconsistent).
TYPED_TEST(SimulateChapter, NoAdmissibleModeStops) {
  using S = TypeParam;
  const auto m = painleve<S>(S(2));
  const auto r = painleve_slide(m, S(1), S(0));
  EXPECT_EQ(r.status, SimulationStatus::no_admissible_mode);
  EXPECT_TRUE(r.admissible.empty());
  EXPECT_EQ(r.mode, m.constraints().mode({"n"}));
}

// A limit on steps stops with step_failure, keeping the events and the state reached.
TYPED_TEST(SimulateChapter, StepFailureKeepsThePartialExecution) {
  using S = TypeParam;
  const auto m = chapter_example<S>();
  SimulationOptions<S> o;
  o.max_step = v<S>("0.01");
  o.max_steps = 60;  // t = 0.6: past the first impact (t = √0.2), before the corner (t = 1)
  const auto r = simulate(m, Mode(), State<S>{v2<S>(S(0), S(0)), v2<S>(S(1), S(0))}, constant(v2<S>(S(0), S(-10))), S(20), o);
  EXPECT_EQ(r.status, SimulationStatus::step_failure);
  EXPECT_NE(r.message.find("max_steps"), std::string::npos) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.mode, mode(m.constraints(), "3"));
  EXPECT_GT(r.t, r.events[0].t);
  EXPECT_TRUE(close(r.x.qd, v2<S>(S(1), S(0))));
  EXPECT_TRUE(close(r.x.q, v2<S>(r.t, S(-1))));
  EXPECT_FALSE(r.arcs.empty());
}

// Errors before the start are thrown with their codes; nothing is simulated.
TYPED_TEST(SimulateChapter, BadStartsAreCodedErrors) {
  using S = TypeParam;
  const auto m = chapter_example<S>();
  const auto code = [&](Mode I, State<S> x, const S& until) {
    try {
      simulate(m, I, x, constant(v2<S>(S(0), S(-10))), until);
    } catch (const Error& e) {
      return e.code();
    }
    return std::string("no error");
  };
  EXPECT_EQ(code(mode(m.constraints(), "1"), {v2<S>(S(0), S(0)), v2<S>(S(0), S(0))}, S(1)), "state_not_in_domain");
  EXPECT_EQ(code(Mode(), {v2<S>(S(0), S(5)), v2<S>(S(0), S(0))}, S(1)), "state_not_in_domain");
  EXPECT_EQ(code(Mode(), {Vec<S>(Vec<S>::Zero(3)), v2<S>(S(0), S(0))}, S(1)), "dimension_mismatch");
  EXPECT_EQ(code(Mode(), {v2<S>(S(0), S(0)), v2<S>(S(0), S(0))}, S(-1)), "usage");  // until before t0
}

// The accumulation estimate: t_k = 1 − r^k has t∞ = 1 exactly; irregular instants give none.
TYPED_TEST(SimulateChapter, ZenoAccumulationOfGeometricInstants) {
  using S = TypeParam;
  std::vector<S> t;
  S p = S(1);
  for (int k = 0; k < 12; ++k) t.push_back(S(1) - (p *= v<S>("0.7")));
  const auto z = zeno_accumulation(t, 8);
  ASSERT_TRUE(z.has_value());
  EXPECT_TRUE(close(*z, S(1)));
  EXPECT_FALSE(zeno_accumulation(std::vector<S>(t.begin(), t.begin() + 8), 8).has_value());  // too few
  t.push_back(t.back() + S(1));  // an interval that grows
  EXPECT_FALSE(zeno_accumulation(t, 8).has_value());
  const std::vector<S> chapter{S(0), v<S>("0.447"), S(1), v<S>("1.1"), v<S>("16.1")};
  EXPECT_FALSE(zeno_accumulation(chapter, 3).has_value());
}

// A point driven into corner 23 by u = (2, −12) from (1/8, −0.35): impacts alternate between walls 3 and
// 2, a long interval after 3 and a short one after 2, so the intervals shrink geometrically every
// second impact (stride 2, proofs/simulate_method.md (g)). The run ends with zeno and a bracket of
// t∞ at most 1e-6 wide; it used to run on for ever (found by the Python properties).
TYPED_TEST(SimulateChapter, CornerZenoAlternatingWalls) {
  using S = TypeParam;
  const auto m = chapter_example<S>();
  const auto& K = m.constraints();
  const auto r = simulate(m, Mode(), State<S>{v2<S>(v<S>("1/8"), v<S>("-0.35")), v2<S>(v<S>("-1/3"), S(0))},
                          constant(v2<S>(S(2), S(-12))), S(1.9));
  ASSERT_EQ(r.status, SimulationStatus::zeno) << r.message;
  ASSERT_TRUE(r.accumulation.has_value());
  ASSERT_GE(r.events.size(), 6u);
  const std::size_t n = r.events.size();
  EXPECT_EQ(K.label(r.events[n - 1].to) + K.label(r.events[n - 2].to), K.label(r.events[n - 3].to) + K.label(r.events[n - 4].to));
  EXPECT_LE(r.events.back().t, r.accumulation->upper);
  EXPECT_LE(S(r.accumulation->upper - r.accumulation->lower), S(S(1e-6) * r.accumulation->upper));
  // Every second interval shrinks by the same ratio ρ < 1: t∞ = t_n + Δ ρ/(1 − ρ) lies in the bracket.
  const auto dt = [&](std::size_t k) { return S(r.events[k].t - r.events[k - 2].t); };
  const S rho = dt(n - 1) / dt(n - 3), t_inf = r.events[n - 1].t + dt(n - 1) * rho / (S(1) - rho);
  EXPECT_LT(rho, S(1));
  EXPECT_LE(r.accumulation->lower, S(t_inf + S(1e-9)));
  EXPECT_GE(r.accumulation->upper, S(t_inf - S(1e-9)));
}

}  // namespace
}  // namespace rbhd::testing
