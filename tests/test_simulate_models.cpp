// Executions of the example model files against closed forms (proofs/simulate_bodies.md), and the
// convergence of the integration with its tolerance.
#include "model_files.hpp"
#include "simulating.hpp"

#include "rbhd/io/expression_model.hpp"

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace rbhd::testing {
namespace {

template <class S> Vec<S> vs(std::initializer_list<S> xs) {
  Vec<S> r(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (const S& x : xs) r[i++] = x;
  return r;
}

/// The execution of a model file, through the model the oracle would use for it.
template <class S>
Simulation<S> run(const std::string& file, std::vector<std::string> mode, const State<S>& x0, InputFunction<S> u,
                  const S& until, SimulationOptions<S> o = {}) {
  const ModelSpec spec = load_model(model_path(file));
  const Mode I = spec.K.mode(mode);
  if (spec.polyhedral()) return simulate(polyhedral_model<S>(spec), I, x0, u, until, o);
  return simulate(ExpressionModel<S>(spec), I, x0, u, until, o);
}

template <class S> std::vector<std::string> sequence(const std::string& file, const Simulation<S>& r) {
  const ModelSpec spec = load_model(model_path(file));
  std::vector<std::string> s;
  for (const auto& e : r.events) s.push_back(spec.K.label(e.from) + ">" + spec.K.label(e.to));
  return s;
}

std::string spec_label(Mode I) { return load_model(model_path("rocking_block.json")).K.label(I); }

template <class S> class SimulateBodies : public ::testing::Test {};
using Floating = ::testing::Types<double, mp50>;
TYPED_TEST_SUITE(SimulateBodies, Floating);

// §E: t = √(2/g), qd⁺ = (1/2, 0), then it rests on the ground.
TYPED_TEST(SimulateBodies, BallDrop) {
  using S = TypeParam;
  using std::sqrt;
  const S g = v<S>("9.81");
  const auto r = run<S>("ball.json", {}, {vs<S>({S(0), S(1)}), vs<S>({v<S>("1/2"), S(0)})}, {}, S(1));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence("ball.json", r), std::vector<std::string>{"{}>{ground}"});
  const S t = sqrt(S(S(2) / g));
  EXPECT_TRUE(close(r.events[0].t, t));
  EXPECT_TRUE(close(r.events[0].qd_minus, vs<S>({v<S>("1/2"), S(-g * t)})));
  EXPECT_TRUE(close(r.events[0].qd_plus, vs<S>({v<S>("1/2"), S(0)})));
  EXPECT_TRUE(close(r.x.q, vs<S>({v<S>("1/2"), S(0)})));
}

// §F: both ends at once — one event into {left, right} at rest.
TYPED_TEST(SimulateBodies, BarFlat) {
  using S = TypeParam;
  using std::sqrt;
  const auto r = run<S>("bar.json", {}, {vs<S>({S(0), S(1), S(0)}), vs<S>({S(0), S(0), S(0)})}, {}, S(1));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence("bar.json", r), std::vector<std::string>{"{}>{left,right}"});
  EXPECT_EQ(r.events[0].kind, Case::impulsive);
  EXPECT_TRUE(close(r.events[0].t, S(sqrt(S(S(2) / v<S>("9.81"))))));
  EXPECT_TRUE(close(r.events[0].qd_plus, vs<S>({S(0), S(0), S(0)})));
  const S half = sqrt(S(S(2) * v<S>("9.81"))) / S(2);  // each end takes half of P̂ = m v, v = √(2g)
  EXPECT_TRUE(close(r.events[0].impulse, vs<S>({half, half})));
}

// §G: the left end first; the post-impact velocity of the plastic impact in closed form.
TYPED_TEST(SimulateBodies, BarTilted) {
  using S = TypeParam;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S g = v<S>("9.81"), l = v<S>("1/2"), theta = v<S>("0.3");
  const auto r = run<S>("bar.json", {}, {vs<S>({S(0), S(1), theta}), vs<S>({S(0), S(0), S(0)})}, {}, v<S>("1.5"));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence("bar.json", r), (std::vector<std::string>{"{}>{left}", "{left}>{left,right}"}));
  const S t = sqrt(S(S(2) * (S(1) - l * sin(theta)) / g)), vel = g * t, c = cos(theta), d = S(1) + S(3) * c * c;
  EXPECT_TRUE(close(r.events[0].t, t));
  EXPECT_TRUE(close(r.events[0].qd_plus, vs<S>({S(0), S(-S(3) * c * c * vel / d), S(-S(3) * c * vel / (l * d))})));
  EXPECT_TRUE(close(r.events[0].impulse, vs<S>({S(vel / d)})));
  EXPECT_EQ(r.events[1].kind, Case::impulsive);  // the right end lands: rest on both
  EXPECT_TRUE(close(r.x.qd, vs<S>({S(0), S(0), S(0)})));
}

// §H: Coulomb sliding decelerates at μ g = 5 and sticks at t = 0.6, x = 0.9.
TYPED_TEST(SimulateBodies, FloorSlipToStick) {
  using S = TypeParam;
  const auto r = run<S>("floor_friction.json", {"floor"}, {vs<S>({S(0), S(0)}), vs<S>({S(3), S(0)})},
                        constant(vs<S>({S(0), S(-10)})), S(1));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence("floor_friction.json", r), std::vector<std::string>{"{floor}>{floor,slide}"});
  EXPECT_EQ(r.events[0].cause, EventCause::slip_to_stick);
  EXPECT_TRUE(close(r.events[0].t, v<S>("0.6")));
  EXPECT_TRUE(close(r.events[0].q, vs<S>({v<S>("0.9"), S(0)})));
  EXPECT_TRUE(close(r.x.q, vs<S>({v<S>("0.9"), S(0)})));
}

// §H: under u = (t, −10) it sticks until |u_x| = μ·10 at t = 5, then x = (t − 5)³/6.
TYPED_TEST(SimulateBodies, FloorStickToSlip) {
  using S = TypeParam;
  const InputFunction<S> u = [](const S& t) { return vs<S>({t, S(-10)}); };
  const auto r = run<S>("floor_friction.json", {"floor", "slide"}, {vs<S>({S(0), S(0)}), vs<S>({S(0), S(0)})}, u, S(6));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence("floor_friction.json", r), std::vector<std::string>{"{floor,slide}>{floor}"});
  EXPECT_EQ(r.events[0].cause, EventCause::stick_to_slip);
  EXPECT_TRUE(close(r.events[0].t, S(5)));
  EXPECT_EQ(r.events[0].slip.at(1), 1);
  EXPECT_TRUE(close(r.x.q, vs<S>({S(S(1) / S(6)), S(0)})));
  EXPECT_TRUE(close(r.x.qd, vs<S>({v<S>("1/2"), S(0)})));
}

/// §I: the oscillator hits the wall at π/12 with ẋ = √3, and at once lifts off; then x = ½cos 2(t − π/12).
template <class S> Simulation<S> oscillator(const S& tol) {
  SimulationOptions<S> o;
  o.tol = tol;
  const S pi = boost::math::constants::pi<S>();
  return run<S>("oscillator_wall.json", {}, {vs<S>({S(0)}), vs<S>({S(2)})}, {}, S(pi / S(12) + v<S>("1/2")), o);
}

template <class S> S oscillator_error(const Simulation<S>& r) {
  using std::cos;
  using std::sin;
  const S pi = boost::math::constants::pi<S>();
  S e = abs_value(S(r.events.at(0).t - pi / S(12)));
  e = std::max<S>(e, abs_value(S(r.x.q[0] - cos(S(1)) / S(2))));
  return std::max<S>(e, abs_value(S(r.x.qd[0] + sin(S(1)))));
}

TYPED_TEST(SimulateBodies, OscillatorChainAndConvergence) {
  using S = TypeParam;
  using std::sqrt;
  const auto r = oscillator<S>(S(0));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence("oscillator_wall.json", r), (std::vector<std::string>{"{}>{wall}", "{wall}>{}"}));
  EXPECT_EQ(r.events[1].t, r.events[0].t);
  // A nonlinear flow, integrated at the default tol (= tolerance<S>()): its errors are a small multiple of it.
  EXPECT_TRUE(close(r.events[0].qd_minus, vs<S>({S(sqrt(S(3)))}), S(100) * tolerance<S>()));
  EXPECT_LT(oscillator_error(r), S(100) * tolerance<S>());
}

// proofs/simulate_bodies.md §J: a block rocking on sticking corners with plastic impacts keeps
// Housner's ratio θ̇⁺/θ̇⁻ = 1 − (3/2) sin²α (tan α = w/h = 1/2: 0.7) at every impact, the impact
// intervals shrink towards the same ratio, and the run stops with zeno before the accumulation time.
TYPED_TEST(SimulateBodies, RockingBlockIsZeno) {
  using S = TypeParam;
  using std::cos;
  using std::sin;
  const S theta = v<S>("0.1"), w = v<S>("1/2"), h = S(1);
  const auto r = run<S>("rocking_block.json", {"L", "Lt"},
                        {vs<S>({S(0), S(w * sin(theta) + h * cos(theta)), theta}), vs<S>({S(0), S(0), S(0)})}, {}, S(3));
  ASSERT_EQ(r.status, SimulationStatus::zeno) << r.message;
  ASSERT_GE(r.events.size(), 9u);
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    const auto& e = r.events[i];
    EXPECT_EQ(e.kind, Case::impulsive);
    EXPECT_EQ(spec_label(e.to), i % 2 == 0 ? "{R,Rt}" : "{L,Lt}");
    EXPECT_TRUE(close(S(e.qd_plus[2] / e.qd_minus[2]), v<S>("0.7"))) << "impact " << i;
  }
  const auto& last = r.events.back();
  const S gap = last.t - r.events[r.events.size() - 2].t;
  ASSERT_TRUE(r.accumulation_time.has_value() && r.accumulation.has_value());
  EXPECT_GT(*r.accumulation_time, last.t);
  // The remaining intervals sum to Δ r/(1 − r) with r → 0.7 from below: the estimate lies between.
  EXPECT_LT(*r.accumulation_time, S(last.t + gap * S(7) / S(3) * S(1.01)));
  EXPECT_GT(*r.accumulation_time, S(last.t + gap * S(2)));
  // The bracket (proofs/simulate_method.md (g)) holds t∞ from quadrature (proofs/scripts/rocking_quadrature.py
  // 0.5 1 0.1: 1.4734947335637001322) and is at most zeno_width = 1e-6 wide, relative.
  const S t_inf = v<S>("1.4734947335637001322");
  EXPECT_LE(r.accumulation->lower, t_inf);
  EXPECT_GE(r.accumulation->upper, t_inf);
  EXPECT_LE(S(r.accumulation->upper - r.accumulation->lower), S(S(1e-6) * t_inf));
  EXPECT_EQ(r.t, last.t);  // stopped at the last event, not stepped on
  // The arcs between impacts are constrained and nonlinear (the drift projection works there): the
  // second impact against its quadrature value (proofs/simulate_bodies.md §J, 20 digits).
  EXPECT_TRUE(close(r.events[1].t, v<S>("0.65522704964328141780"), v<S>(std::is_same_v<S, double> ? "1e-11" : "1e-19")));
}

// A slender block (w = 0.3, h = 1.2: Housner's ratio 0.9118) released at θ₀ = 0.2: its ratios climb
// slowly to ρ, so a window's point estimate falls far short; the bracket still holds t∞ =
// 10.708426160494041190 (proofs/scripts/rocking_quadrature.py 0.3 1.2 0.2) and is 1e-6 narrow.
TEST(SimulateZeno, SlenderRockingBlockBracket) {
  const double theta = 0.2, w = 0.3, h = 1.2, t_inf = 10.708426160494041190;
  const ModelSpec spec = load_model(model_path("rocking_block.json"), {{"w", "3/10"}, {"h", "6/5"}});
  const auto r = simulate(ExpressionModel<double>(spec), spec.K.mode({"L", "Lt"}),
                          State<double>{vs<double>({0, w * std::sin(theta) + h * std::cos(theta), theta}), vs<double>({0, 0, 0})},
                          {}, 20.0);
  ASSERT_EQ(r.status, SimulationStatus::zeno) << r.message;
  ASSERT_TRUE(r.accumulation.has_value());
  EXPECT_LE(r.accumulation->lower, t_inf);
  EXPECT_GE(r.accumulation->upper, t_inf);
  EXPECT_LE(r.accumulation->upper - r.accumulation->lower, 1e-6 * t_inf);
  EXPECT_LE(r.accumulation->lower, *r.accumulation_time);
  EXPECT_LE(*r.accumulation_time, r.accumulation->upper);
}

// With zeno = continue_past the run records zeno_limit at t∞, rests flat on both corners with every
// corner row in the mode and qd = 0 (proofs/simulate_method.md (g)), and goes on to `until`.
TEST(SimulateZeno, ContinuesAtRest) {
  using S = double;
  using std::cos;
  using std::sin;
  const S theta = v<S>("0.1"), w = v<S>("1/2"), h = S(1);
  SimulationOptions<S> o;
  o.zeno = ZenoPolicy::continue_past;
  const auto r = run<S>("rocking_block.json", {"L", "Lt"},
                        {vs<S>({S(0), S(w * sin(theta) + h * cos(theta)), theta}), vs<S>({S(0), S(0), S(0)})}, {}, S(3), o);
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_TRUE(r.accumulation.has_value());
  const auto limit = std::find_if(r.events.begin(), r.events.end(), [](const auto& e) { return e.cause == EventCause::zeno_limit; });
  ASSERT_NE(limit, r.events.end());
  EXPECT_GE(limit->t, r.accumulation->lower);
  EXPECT_LE(limit->t, r.accumulation->upper);
  EXPECT_EQ(spec_label(r.mode), "{L,Lt,R,Rt}");
  EXPECT_EQ(r.t, S(3));
  EXPECT_TRUE(close(r.x.qd, vs<S>({S(0), S(0), S(0)})));
  EXPECT_TRUE(close(r.x.q[2], S(0)));
}

// The tilted bar of proofs/scripts/bar_quadrature.py (θ₀ = π/6, its lower end 1/10 above the floor,
// frictionless) lands on its left end, slides, and lands flat: both events at every tolerance a user
// may ask for, and at the default tolerance their times to the last digits (2e-15 relative in double,
// 1e-45 in mp50) against the quadrature.
TYPED_TEST(SimulateBodies, BarTiltedAtEveryTolerance) {
  using S = TypeParam;
  const bool is_double = std::is_same_v<S, double>;
  const S pi = boost::math::constants::pi<S>();
  const State<S> x0{vs<S>({S(0), v<S>("0.35"), S(pi / S(6))}), vs<S>({S(0), S(0), S(0)})};
  const S t1 = v<S>("0.14278431229270644669672801877508532804585338605913");
  const S t2 = v<S>("0.3025013388293158169655884200417873914898868196166");
  std::vector<S> tolerances;
  if (is_double) tolerances = {S(0), S(1e-10), S(1e-11), S(1e-12), S(1e-13), S(1e-14), S(1e-15)};
  else tolerances = {S(0), v<S>("1e-30"), v<S>("1e-36"), v<S>("1e-42"), v<S>("1e-45"), v<S>("1e-48")};
  for (const S& tol : tolerances) {
    SimulationOptions<S> o;
    o.tol = tol;
    const auto r = run<S>("bar.json", {}, x0, {}, S(1), o);
    ASSERT_EQ(r.status, SimulationStatus::reached_time) << "tol " << to_string(tol) << ": " << r.message;
    ASSERT_EQ(sequence("bar.json", r), (std::vector<std::string>{"{}>{left}", "{left}>{left,right}"})) << "tol " << to_string(tol);
    const S bound = tol == S(0) ? v<S>(is_double ? "2e-15" : "1e-45") : S(S(1000) * tol);
    EXPECT_LE(abs_value(S(r.events[0].t - t1)), bound * t1) << "tol " << to_string(tol) << ": t₁ = " << to_string(r.events[0].t);
    EXPECT_LE(abs_value(S(r.events[1].t - t2)), bound * t2) << "tol " << to_string(tol) << ": t₂ = " << to_string(r.events[1].t);
  }
}

// The cube of the scenario cube_edge_3d in mp50 at loose tolerances (15 steps): its stick-to-slip of BLx
// lies in the step of BR's impact, 2 ms before it. The look-ahead that decides a force event was the
// end of that step whenever the projection alone put the crossing below −η at the event, i.e. past
// the impact: the guard then refused a state outside D (state_not_in_domain, a_BR = −0.0198). There
// the look-ahead is now the event's own projected state (proofs/simulate_method.md (c)).
/// The cube of cube_edge_3d in mp50 at each tolerance: the scenario's five events, its stick-to-slip
/// within 1000 tol of the mp100 answer.
void expect_cube_scenario(std::initializer_list<const char*> tolerances) {
  const std::vector<std::string> expected{"{}>{BL,BLx,BLz}", "{BL,BLx,BLz}>{BL,BLz}", "{BL,BLz}>{BR,BRz}",
                                          "{BR,BRz}>{BL,BLz,BR,BRz}", "{BL,BLz,BR,BRz}>{BL,BLx,BLz,BR,BRx,BRz}"};
  const State<mp50> x0{vs<mp50>({mp50(0), v<mp50>("0.5"), mp50(0), v<mp50>("0.7")}), vs<mp50>({mp50(1), mp50(0), v<mp50>("0.5"), mp50(0)})};
  const mp50 t_stick = v<mp50>("0.39872272325122187790332892220957189266");  // the scenario's mp100 answer
  for (const char* tol : tolerances) {
    SimulationOptions<mp50> o;
    o.tol = v<mp50>(tol);
    const auto r = run<mp50>("cube_edge_3d.json", {}, x0, {}, v<mp50>("0.6"), o);
    ASSERT_EQ(r.status, SimulationStatus::reached_time) << "tol " << tol << ": " << r.message;
    EXPECT_EQ(sequence("cube_edge_3d.json", r), expected) << "tol " << tol;
    EXPECT_LE(abs_value(mp50(r.events[1].t - t_stick)), mp50(1000) * o.tol) << "tol " << tol;
  }
}

TEST(SimulateLookAhead, ProjectedCrossingBelowEtaLooksAheadAtTheEventItself) { expect_cube_scenario({"1e-15", "1e-18"}); }

// The same cube at tolerances between mp50's loosest and tightest: BLx, released at its stick-to-slip,
// starts to slide with the tie's residual rate s·(A q̈ + Ȧ qd) = −4e-22 (at tol 1e-22) against its slip,
// and the dense output's error (about tol) put its slip velocity 5e-29 below zero at once. The run
// stopped with step_failure ("crosses zero at once"); a watch that starts at zero is now read against
// the run's tolerance until it has left zero (proofs/simulate_method.md (i)).
TEST(SimulateStart, ASlipThatBeginsWithATiedRateIsNotACrossingAtOnce) { expect_cube_scenario({"1e-22", "1e-26", "1e-30"}); }

// A scene of the battery (box#65: h = 0.1, μ = 0.5, w = 0.5) in mp50 at tol 1e-20 and 1e-30: at BLt's
// slip-to-stick the slip was zeroed before settle projected q onto {BL} (the drift of mp50 runs is
// tol), which left A_BLt qd = 1.7e-43; the guard read it as sliding on, and the run crept on by 1e-44 s
// per arc (a run that did not end in 120 s). Now q is projected first.
TEST(SimulateStart, ASlipThatSticksIsZeroedOnTheManifold) {
  const ModelSpec spec = load_model(model_path("box.json"), {{"h", "0.1"}, {"mu", "0.5"}, {"w", "0.5"}});
  ASSERT_FALSE(spec.polyhedral());  // the box turns: its gaps are nonlinear
  const State<mp50> x0{vs<mp50>({v<mp50>("0.0222"), v<mp50>("0.3621"), v<mp50>("0.4884")}),
                       vs<mp50>({v<mp50>("0.9119"), mp50(0), v<mp50>("0.6065")})};
  const std::vector<std::string> expected{"{}>{BL}", "{BL}>{BL,BLt}", "{BL,BLt}>{BL}", "{BL}>{BL,BLt,BR,BRt}"};
  // The default tolerance's times (1e-47), which double reproduces to 1e-15.
  const auto reference = simulate(ExpressionModel<mp50>(spec), Mode(), x0, {}, v<mp50>("0.3"));
  ASSERT_EQ(reference.status, SimulationStatus::reached_time) << reference.message;
  for (const char* tol : {"1e-20", "1e-30"}) {
    SimulationOptions<mp50> o;
    o.tol = v<mp50>(tol);
    const auto r = simulate(ExpressionModel<mp50>(spec), Mode(), x0, {}, v<mp50>("0.3"), o);
    ASSERT_EQ(r.status, SimulationStatus::reached_time) << "tol " << tol << ": " << r.message;
    std::vector<std::string> seq;
    for (const auto& e : r.events) seq.push_back(spec.K.label(e.from) + ">" + spec.K.label(e.to));
    EXPECT_EQ(seq, expected) << "tol " << tol;
    for (std::size_t i = 0; i < r.events.size() && i < reference.events.size(); ++i)
      EXPECT_LE(abs_value(mp50(r.events[i].t - reference.events[i].t)), mp50(1000) * o.tol) << "tol " << tol << ", event " << i;
  }
}

// Two bars of the battery in double at loose tolerances (one spinning at 3.1544, tol 1e-8; one dropped
// from 79.7 at tol 1e-6): the left end's impact is followed by its liftoff in a chain, so the arc after
// it starts with the left gap at 0 and its rate 0 exactly (the impact's snap puts q on the contact to
// the last bit), and the dense output's error (about tol) read the gap below zero at once. A row
// released at the instant by a non-impulsive transition is read against the run's tolerance until it
// has left zero (proofs/simulate_method.md (i)).
TEST(SimulateStart, ACornerLiftedInAChainIsNotAnImpactAtOnce) {
  struct Case {
    State<double> x0;
    double until, tol;
  };
  for (const Case& c : {Case{{vs<double>({0, 1.1046, -0.3434}), vs<double>({0, 0, 3.1544})}, 1.1394, 1e-8},
                        Case{{vs<double>({0, 79.7077, 0.0572}), vs<double>({0, 0, 0})}, 5.9852, 1e-6}}) {
    SimulationOptions<double> o;
    o.tol = c.tol;
    const auto r = run<double>("bar.json", {}, c.x0, {}, c.until, o);
    ASSERT_EQ(r.status, SimulationStatus::reached_time) << "tol " << c.tol << ": " << r.message;
    ASSERT_GE(r.events.size(), 2u);
    EXPECT_EQ(sequence("bar.json", r)[0], "{}>{left}") << "tol " << c.tol;
  }
}

/// The impact times of a rocking block (half-width w, half-height h) released at rest on L at tilt θ₀, at
/// the default tolerance.
/// With `refined` (double), ill-conditioned roots are asked again of the model in mp50, as the command
/// line does (SimulationOptions::refine).
template <class S> Simulation<S> rock(const char* w, const char* h, const char* theta0, const S& until, bool refined = false) {
  using std::cos;
  using std::sin;
  const ModelSpec spec = load_model(model_path("rocking_block.json"), {{"w", w}, {"h", h}});
  const S theta = v<S>(theta0), half_width = v<S>(w), half_height = v<S>(h);
  const State<S> x0{vs<S>({S(0), S(half_width * sin(theta) + half_height * cos(theta)), theta}), vs<S>({S(0), S(0), S(0)})};
  SimulationOptions<S> o;
  const ExpressionModel<mp50> wide(spec);
  if constexpr (std::is_same_v<S, double>) {
    if (refined) o.refine = refinement(wide);
  }
  return simulate(ExpressionModel<S>(spec), spec.K.mode({"L", "Lt"}), x0, {}, until, o);
}

// rocking_quadrature.py 0.5 1 0.1 (60 digits)
const std::vector<const char*> block_times{
    "0.2863055496181893606793236355221188497812390780133936534", "0.6552270496432814177978067769327138954478528245048725337",
    "0.9047600574018229508906303829022453576711677371367156669", "1.0767219536691614223360067522024212336448602411042604913",
    "1.1962061919981414803875161183618446183494056158478234954", "1.2795466640292700382063721290080431164582902915411741078",
    "1.3377836659248673492526627067099327879314328924068384997", "1.3785149864441241889566790747027636672237894517467854695",
    "1.4070150787820784711781224164813483129488801030513861889", "1.4269610899237625912142541308876122699619969312726273882",
    "1.4409219081946961608182592167424952446522594468241303029", "1.4506940045139527139255043231644900950384470567628040317"};
// rocking_quadrature.py 0.3 1.2 0.2 at 130 working digits (100 agree with it to 9e-50), a slender block
// (Housner's ratio 0.912). The list before (80 working digits) was itself off by 3.0e-43 and 7.5e-42 at
// the first two impacts: that was the "error" of the mp50 runs measured against it.
const std::vector<const char*> slender_times{
    "0.97631505019770924899499954429249296128688371238281", "2.17108396232492463599954077196641019468968836349607",
    "3.11624663457805073493283459505276275766117069964757", "3.90846593660638051449185792912506261452643586623803",
    "4.59074886935121344530260230526496428267378567559083", "5.18769960823493993132414118500645623554045725633321",
    "5.71537105568041683984222680979134917427032990467649", "6.18513223310622757633656913450515095744954482564506",
    "6.60550052281505288387478842937687348109672461061689", "6.98312261455027869404874195551966994380425622476621",
    "7.32334729382226299185281141072470957691939420635030", "7.63058244202855499118763862959587700618211362787881"};

/// Every event time of r within `bound` relative of the references, and at least `least` of them.
template <class S>
void expect_times(const char* scene, const Simulation<S>& r, const std::vector<const char*>& reference, std::size_t least,
                  const char* bound) {
  ASSERT_GE(r.events.size(), least) << r.message;
  S worst = S(0);
  for (std::size_t i = 0; i < r.events.size() && i < reference.size(); ++i) {
    const S t = v<S>(reference[i]), error = S(abs_value(S(r.events[i].t - t)) / t);
    EXPECT_LE(error, v<S>(bound)) << "event " << i << ": " << to_string(r.events[i].t) << " against " << reference[i];
    worst = std::max(worst, error);
  }
  ::testing::Test::RecordProperty(scene, to_string(worst));  // the largest relative error, in the XML output
}

// proofs/simulate_method.md (h): the impact times of two rocking blocks at the default tolerance against
// quadrature (proofs/scripts/rocking_quadrature.py w h θ₀, 60 digits). The target is 2e-15
// relative in double and 1e-45 in mp50. With the compensated Dormand–Prince (rbhd/core/dormand_prince.hpp)
// and the impacts snapped to the last bit the double errors are 1.3e-15 at the first impact, growing to
// 2.0e-14 at the 11th and 12th (3.0e-13 with odeint's uncompensated one; 1.3e-14 compensated without the
// snap): the bounds hold them with a margin of 2 to 3, so that a change that makes them worse fails. In double only here: the block in mp50 (this test typed on mp50, first two
// impacts) measured 1.0e-46; the slender block's mp50 run is SlenderBlockInMp50.
TEST(SimulateEventTimes, RockingBlocksInDouble) {
  using S = double;
  expect_times("block", rock<S>("1/2", "1", "0.1", 1.46), block_times, 6, "4e-14");
  // measured 2.4e-15, 6.6e-15, 9.5e-15, 1.2e-14 (odeint's Dormand–Prince: 5.5e-15, 5.8e-14, 3.7e-14, 2.3e-14)
  expect_times("slender_block", rock<S>("3/10", "6/5", "0.2", 4.0), slender_times, 4, "5e-14");
}

// proofs/simulate_method.md (j): the same blocks with their ill-conditioned roots asked again in mp50 from
// each arc's start (what `rbhd simulate` does by default in double). Measured: the block ≤ 5.1e-16 over
// its 12 impacts, the slender block ≤ 8.6e-16 over 12 (until 7.7); the bound is the 2e-15.
TEST(SimulateEventTimes, RockingBlocksRefinedToTheLastDigits) {
  expect_times("block_refined", rock<double>("1/2", "1", "0.1", 1.46, true), block_times, 12, "2e-15");
  const auto slender = rock<double>("3/10", "6/5", "0.2", 7.7, true);
  expect_times("slender_block_refined", slender, slender_times, 12, "2e-15");
  EXPECT_GE(slender.stats.refinements, 12u);
}

// proofs/simulate_method.md (h): the slender block's first two impacts in mp50 at the default tolerance
// (1e-47), against the 130-digit quadrature; measured ≤ 1.0e-47 (t = 0.976…, 2.171…; 4.3e-47 and 1.8e-46
// with Boost's Bulirsch–Stoer); the bound is the 1e-45. About 16 s: mp50 over 2.2 s of rocking.
TEST(SimulateEventTimes, SlenderBlockInMp50) {
  expect_times("slender_block_mp50", rock<mp50>("3/10", "6/5", "0.2", v<mp50>("2.2")), slender_times, 2, "1e-45");
}

// The pendulum on the wall released from rest at θ = −4/5 hits the wall at sin θ = 1/2, stops and lifts
// off at once: t₁ = (K(k²) + F(φ₁ | k²))/ω in closed form (proofs/scripts/pendulum_wall_closed_form.py
// 0.8). Target 2e-15 relative in double, 1e-45 in mp50. Measured 1.9e-16 in double (until 0.8; 9.9e-17
// with until 2, where odeint's uncompensated Dormand–Prince gave 1.07e-14) and 1.3e-47 in mp50.
TYPED_TEST(SimulateBodies, PendulumOnTheWallToTheLastDigit) {
  using S = TypeParam;
  const auto r = run<S>("pendulum_wall.json", {}, {vs<S>({v<S>("-4/5")}), vs<S>({S(0)})}, constant(vs<S>({S(0)})), v<S>("0.8"));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  ASSERT_EQ(sequence("pendulum_wall.json", r), (std::vector<std::string>{"{}>{wall}", "{wall}>{}"}));
  const char* t1 = "0.757337454424024967059181969862115327079213892704448309";
  expect_times("pendulum", r, {t1, t1}, 2, std::is_same_v<S, double> ? "1e-15" : "1e-45");
}

// The double pendulum's tip hits the wall x = 6/5 after a nonlinear free flight, then leaves it at
// once. References: proofs/scripts/double_pendulum_ode.py (mpmath's Taylor method; 40 and 80 digits
// agree to 38), from the run's own start: in double, −0.6 rounded to double (option `double`: 80 digits;
// from the exact decimal t₁ is 1.2e-16 smaller). In double the long swing from rest at θ = (−0.6, −1.0), 1.12 s (about 2,700 steps):
// measured 2.0e-16 (until 2) and 4.7e-16 (until 2.5; with odeint's stepper 1.47e-14 and 3.1e-15), bound
// 2e-15, the target. In mp50 (whose steps at 1e-47 cost a minute per second of swing) the short one from θ = (0.3,
// 0.9), θ̇ = (1, 1), 0.092 s, a sticking impact: measured 4.3e-47, bound 1e-45 (the long swing in mp50:
// 4.4e-47, measured once, 111 s).
TYPED_TEST(SimulateBodies, DoublePendulumTipOnTheWall) {
  using S = TypeParam;
  const bool is_double = std::is_same_v<S, double>;
  const State<S> x0 = is_double ? State<S>{vs<S>({v<S>("-0.6"), v<S>("-1.0")}), vs<S>({S(0), S(0)})}
                                : State<S>{vs<S>({v<S>("0.3"), v<S>("0.9")}), vs<S>({S(1), S(1)})};
  const auto r = run<S>("double_pendulum_wall.json", {}, x0, {}, is_double ? S(2) : v<S>("0.15"));
  ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
  const std::vector<std::string> long_swing{"{}>{wall}", "{wall}>{}"}, short_swing{"{}>{wall,wall_t}", "{wall,wall_t}>{}"};
  ASSERT_EQ(sequence("double_pendulum_wall.json", r), is_double ? long_swing : short_swing);
  const char* t1 = is_double ? "1.116456616960059020253971405259171060856172514789808"
                             : "0.09157090463030365286218990808481289265317963876462627";
  expect_times("double_pendulum", r, {t1, t1}, 2, is_double ? "2e-15" : "1e-45");
}

// Convergence on a constrained nonlinear arc (rocking about L): the error of the second impact time
// falls with the tolerance, also when the state is projected back onto the constraints after every
// step (drift = 0) — the projection does not lower the order.
TEST(SimulateConvergence, RockingArcsConvergeWithTheTolerance) {
  const double theta = 0.1;
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    SimulationOptions<double> o;
    o.tol = tol;
    o.drift = 0;
    const auto r = run<double>("rocking_block.json", {"L", "Lt"},
                               {vs<double>({0, 0.5 * std::sin(theta) + std::cos(theta), theta}), vs<double>({0, 0, 0})}, {}, 0.7, o);
    ASSERT_EQ(r.events.size(), 2u) << "tol " << tol;
    EXPECT_LT(std::abs(r.events[1].t - 0.65522704964328141780), 100 * tol) << "tol " << tol;
    EXPECT_GT(r.stats.projections, 0u);
  }
}

// Convergence (double, Dormand–Prince 5): the error falls in proportion to the tolerance, and
// against the number of steps at the method's order, error ∝ steps⁻⁵.
TEST(SimulateConvergence, OscillatorErrorFallsAtOrderFive) {
  std::vector<double> log_steps, log_error;
  for (double tol : {1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
    const auto r = oscillator<double>(tol);
    ASSERT_EQ(r.status, SimulationStatus::reached_time) << r.message;
    const double e = oscillator_error(r);
    EXPECT_LT(e, 100 * tol) << "tol " << tol;
    log_steps.push_back(std::log(static_cast<double>(r.stats.steps)));
    log_error.push_back(std::log(e));
  }
  // Least-squares slope of log error against log steps.
  const double n = static_cast<double>(log_steps.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < log_steps.size(); ++i) {
    sx += log_steps[i], sy += log_error[i], sxx += log_steps[i] * log_steps[i], sxy += log_steps[i] * log_error[i];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  // Order 5, measured 5.86 (rbhd_io_tests --gtest_filter='*OrderFive*'): the band [4.5, 6.5] holds it
  // and rejects the embedded order-4 solution (an error estimate used as the step) by half an order.
  EXPECT_GT(slope, -6.5) << "order " << -slope;
  EXPECT_LT(slope, -4.5) << "order " << -slope;
  RecordProperty("order", std::to_string(-slope));
  std::cout << "observed order " << -slope << "\n";
}

}  // namespace
}  // namespace rbhd::testing
