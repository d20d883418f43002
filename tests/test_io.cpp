// Model files, expression models and the oracle (docs/model-format.md, docs/protocol.md): chapter.json answers exactly as the
// C++ polyhedral model; AD against central differences; Coriolis against hand-derived formulas; bad
// input gives coded errors and never stops a query stream.
#include "model_files.hpp"
#include "testing.hpp"

#include "rbhd/io/expression_model.hpp"
#include "rbhd/io/oracle.hpp"
#include "rbhd/compare/candidate.hpp"
#include "rbhd/io/plot.hpp"

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

json ask(Oracle& o, const std::string& line) { return o.answer_line(line); }

TEST(ModelFile, ChapterJsonIsPolyhedralAndMatchesTheCppModel) {
  const ModelSpec spec = load_model(model_path("chapter.json"), {{"m", "3/2"}});
  ASSERT_TRUE(spec.polyhedral());
  const auto file = polyhedral_model<rational>(spec);
  const auto cpp = chapter_example<rational>(rational(3, 2));
  EXPECT_EQ(file.mass(Vec<rational>::Zero(2)), cpp.mass(Vec<rational>::Zero(2)));
  EXPECT_EQ(file.gap_matrix(), cpp.gap_matrix());
  EXPECT_EQ(file.gap_offsets(), cpp.gap_offsets());
  EXPECT_EQ(file.input_matrix(), cpp.input_matrix());
  // Every component through the oracle equals the library on the C++ model, exactly.
  Oracle o(spec);
  const json modes = ask(o, R"({"op":"modes","scalar":"rational"})");
  ASSERT_TRUE(modes["ok"].get<bool>()) << modes.dump();
  const auto J = rbhd::modes(cpp);
  ASSERT_EQ(modes["count"].get<std::size_t>(), J.modes.size());
  for (std::size_t i = 0; i < J.modes.size(); ++i) {
    EXPECT_EQ(modes["modes"][i]["label"].get<std::string>(), cpp.constraints().label(J.modes[i].mode));
    EXPECT_EQ(modes["modes"][i]["witness"]["q"][0].get<std::string>(), to_string(J.modes[i].q[0]));
  }
  EXPECT_EQ(ask(o, R"({"op":"transitions"})")["count"].get<int>(), 40);
  const json A = ask(o, R"({"op":"achievable","scalar":"rational","u":["0","-15"]})");
  EXPECT_EQ(A["count"].get<int>(), static_cast<int>(achievable(cpp, Input<rational>{0, vec<rational>({"0", "-15"})}).transitions.size()));
  EXPECT_TRUE(A["exact"].get<bool>());
  const json f = ask(o, R"({"op":"flow","scalar":"rational","mode":["2"],"q":["3/2","0"],"qd":["1","2"],"u":["2","-5/3"]})");
  const auto F = flow(cpp, cpp.constraints().mode({"2"}), state<rational>({"3/2", "0"}, {"1", "2"}), input<rational>({"2", "-5/3"}));
  EXPECT_EQ(f["qdd"][0].get<std::string>(), to_string(F.qdd[0]));
  EXPECT_EQ(f["qdd"][1].get<std::string>(), to_string(F.qdd[1]));
  EXPECT_EQ(f["lambda"]["2"].get<std::string>(), to_string(F.lambda[0]));
  const json r = ask(o, R"({"op":"reset","scalar":"rational","from":["1"],"to":["4"],"q":["-1","1"],"qd":["-5","0"]})");
  EXPECT_EQ(r["qd"], json({"-1", "-2"}));
  EXPECT_EQ(r["impulse"]["4"].get<std::string>(), "3");  // P̂_4 = −2 m ẋ/5 with m = 3/2
  const json g = ask(o, R"({"op":"guard","scalar":"rational","mode":["1"],"q":["-1","1"],"qd":["-5","0"],"id":7})");
  EXPECT_EQ(g["id"], 7);
  EXPECT_EQ(g["case"], "impulsive");
  ASSERT_EQ(g["admissible"].size(), 1u);
  EXPECT_EQ(g["admissible"][0]["mode"], json({"4"}));
  EXPECT_EQ(g["next"], json({json({"4"})}));
  EXPECT_EQ(g["trend_order"], 0);
  const json d = ask(o, R"({"op":"domain","mode":["1","2"],"q":[2,1],"qd":[1,0]})");
  EXPECT_FALSE(d["in_domain"].get<bool>());
  EXPECT_EQ(d["violations"][0]["constraint"], "2");
  EXPECT_EQ(d["violations"][0]["kind"], "velocity");
}

TEST(ModelFile, DoubleOutputRoundTripsAndDecimalsAreExactInRational) {
  Oracle o(load_model(model_path("floor_friction.json"), {{"mu", "0.1"}}));
  const json g = ask(o, R"({"op":"guard","scalar":"rational","mode":["floor"],"q":[0,0],"qd":[0,0],"u":["0.1","-1"]})");
  ASSERT_TRUE(g["ok"].get<bool>()) << g.dump();
  EXPECT_EQ(g["admissible"][0]["mode"], json({"floor", "slide"}));  // |u_x| = μ(−u_y) exactly: sticks
  const json gd = ask(o, R"({"op":"flow","mode":["floor"],"q":[0,0],"qd":[1,0],"u":[1,-1]})");
  EXPECT_EQ(gd["qdd"][0].get<double>(), 0.9);  // u_x − μ(−u_y) in double, shortest round-trip
}

TEST(ModelFile, BadInputGivesCodedErrorsAndTheStreamGoesOn) {
  const auto code = [](const std::string& text) {
    try {
      parse_model(text, "m.json");
    } catch (const Error& e) {
      return e.code() + ": " + e.what();
    }
    return std::string("no error");
  };
  const std::string base = R"("coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"x"}])";
  EXPECT_EQ(code("{" + base + ",").rfind("parse_error: m.json: malformed JSON", 0), 0u);
  EXPECT_EQ(code("{" + base + R"(,"name":1e400})").rfind("parse_error: m.json: malformed JSON", 0), 0u);  // out of range
  EXPECT_EQ(code("{" + base + R"(,"colour":1})"), "model_invalid: m.json: colour: unknown field");
  EXPECT_EQ(code(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"x +"}]})"),
            "parse_error: m.json: constraints[0].gap: expected a number, a name or '(' at position 4 in 'x +'");
  EXPECT_EQ(code(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"z"}]})").rfind("unknown_name", 0), 0u);
  EXPECT_EQ(code(R"({"coordinates":["x"],"mass_matrix":[["1","0"]],"constraints":[{"name":"a","gap":"x"}]})"),
            "dimension_mismatch: m.json: mass_matrix[0]: must have 1 entries");
  EXPECT_EQ(code(R"({"coordinates":["x"],"mass_matrix":[["x_dot"]],"constraints":[{"name":"a","gap":"x"}]})"),
            "model_invalid: m.json: mass_matrix[0][0]: may depend only on the coordinates and parameters");
  EXPECT_EQ(code(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"t1","tangent_of":"b","row":["1"]}]})")
                .rfind("unknown_constraint", 0), 0u);
  EXPECT_EQ(code(R"({"coordinates":["x"],"parameters":{"m":"1/0"},"mass_matrix":[["m"]],"constraints":[{"name":"a","gap":"x"}]})")
                .rfind("not_a_number", 0), 0u);
  // A query stream: each bad line gets its error, the good ones their answers, in order.
  Oracle o(load_model(model_path("chapter.json")));
  const std::vector<std::pair<std::string, std::string>> lines = {
      {"{not json", "parse_error"},
      {R"({"op":"flow","mode":["1"],"q":[1e400,0],"qd":[0,0]})", "parse_error"},
      {R"({"op":"fly"})", "unknown_op"},
      {R"({"op":"flow","mode":["9"],"q":[0,0],"qd":[0,0]})", "unknown_constraint"},
      {R"({"op":"flow","mode":["1"],"q":[0],"qd":[0,0]})", "dimension_mismatch"},
      {R"({"op":"flow","mode":["1"],"q":["nan",0],"qd":[0,0]})", "not_a_number"},
      {R"({"op":"flow","mode":["1"],"q":[0,0],"qd":[0,0]})", "state_not_in_domain"},
      {R"({"op":"guard","mode":["1","3"],"q":[0,1],"qd":[0,0]})", "state_not_in_domain"},
      {R"({"op":"transitions"})", ""}};
  for (const auto& [line, expected] : lines) {
    const json a = o.answer_line(line);
    if (expected.empty()) {
      EXPECT_TRUE(a["ok"].get<bool>()) << line;
    } else {
      EXPECT_EQ(a["error"]["code"], expected) << line << " → " << a.dump();
    }
  }
  // A non-SPD mass matrix is named with its configuration.
  Oracle bad(parse_model(R"({"coordinates":["x"],"mass_matrix":[["x"]],"constraints":[{"name":"a","gap":"x + 1"}]})", "bad.json"));
  const json a = bad.answer_line(R"({"op":"flow","mode":[],"q":["-1/2"],"qd":[0]})");
  EXPECT_EQ(a["error"]["code"], "model_invalid");
  const json c = bad.answer_line(R"({"op":"check"})");  // no box: only q = 0 is sampled, where M = 0
  EXPECT_EQ(c["valid"], false);
  EXPECT_EQ(c["problems"][0]["message"],
            "the mass matrix M(q) is not positive definite: pivot 1 of its elimination (leading minor 1 / leading minor 0) is 0 at q = (0)");
  // Transcendental functions in rational name the scalar to use.
  Oracle arm(load_model(model_path("two_link_arm.json")));
  EXPECT_EQ(arm.answer_line(R"({"op":"flow","scalar":"rational","mode":[],"q":[0,1],"qd":[0,0]})")["error"]["code"], "not_exact");
  EXPECT_EQ(arm.answer_line(R"({"op":"achievable"})")["exact"], false);  // a lower bound (witness search)
  Oracle boxless(parse_model(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"x^2 - 1"}]})", "b.json"));
  EXPECT_EQ(boxless.answer_line(R"({"op":"modes"})")["error"]["code"], "model_invalid");  // nonlinear gaps need a box
}

/// Central differences in mp100 with step h: (f(x + h e_j) − f(x − h e_j)) / 2h.
template <class F> Vec<mp100> central(F&& f, const Vec<mp100>& x, Eigen::Index j, const mp100& h) {
  Vec<mp100> e = Vec<mp100>::Zero(x.size());
  e[j] = h;
  return (f(Vec<mp100>(x + e)) - f(Vec<mp100>(x - e))) / (2 * h);
}

TEST(ExpressionModel, DerivativesAgreeWithCentralDifferencesInMp100) {
  for (const char* file : {"bar.json", "two_link_arm.json", "pendulum_wall.json"}) {
    const ExpressionModel<mp100> m(load_model(model_path(file)));
    const Eigen::Index n = m.n();
    Vec<mp100> q(n), qd(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      q[i] = mp100(i + 1) / 7;
      qd[i] = mp100(3 - 2 * i) / 5;
    }
    const mp100 h("1e-30"), tol("1e-50");  // central differences: error O(h²) = 1e-60 ≪ tol
    const Mat<mp100> A = m.rows(q);
    for (Eigen::Index j = 0; j < n; ++j) {
      const Vec<mp100> dg = central([&](const Vec<mp100>& x) { return m.gaps(x); }, q, j, h);
      for (std::size_t k = 0; k < m.constraints().size(); ++k)
        if (m.constraints().is_normal(k)) {
          EXPECT_LT(abs(A(static_cast<Eigen::Index>(k), j) - dg[static_cast<Eigen::Index>(k)]), tol) << file;
        }
      const Vec<mp100> dV = central([&](const Vec<mp100>& x) { return Vec<mp100>::Constant(1, m.potential(x)); }, q, j, h);
      EXPECT_LT(abs(m.potential_force(q)[j] - dV[0]), tol) << file;  // N = ∂V/∂q
    }
    // Ȧ qd = d/dt (A(q + t qd)) qd at t = 0.
    const Vec<mp100> Adot = m.rows_dot_qd(q, qd);
    const mp100 s("1e-30");
    const Vec<mp100> fd = (m.rows(Vec<mp100>(q + s * qd)) * qd - m.rows(Vec<mp100>(q - s * qd)) * qd) / (2 * s);
    for (Eigen::Index k = 0; k < Adot.size(); ++k) EXPECT_LT(abs(Adot[k] - fd[k]), tol) << file << " row " << k;
    // Energy identity: qdᵀ (Ṁ − 2C) qd = 0, i.e. qdᵀ Ṁ qd = 2 qdᵀ (C qd).
    const Mat<mp100> Mdot = (m.mass(Vec<mp100>(q + s * qd)) - m.mass(Vec<mp100>(q - s * qd))) / (2 * s);
    EXPECT_LT(abs(qd.dot(Mdot * qd) - 2 * qd.dot(m.coriolis(q, qd))), tol) << file;
  }
}

TEST(ExpressionModel, CoriolisMatchesHandDerivedFormulas) {
  // Two-link arm with point masses: h = m2 l1 l2 sin q2, C qd = (−h (2 q̇1 q̇2 + q̇2²), h q̇1²).
  const ExpressionModel<mp50> arm(load_model(model_path("two_link_arm.json"), {{"m2", "3/2"}, {"l1", "2"}, {"l2", "1/2"}}));
  Vec<mp50> q(2), qd(2);
  q << mp50("0.3"), mp50("-1.1");
  qd << mp50("0.7"), mp50("-2");
  const mp50 h = mp50(3) / 2 * 2 * mp50(1) / 2 * sin(q[1]);
  const Vec<mp50> c = arm.coriolis(q, qd);
  EXPECT_TRUE(same<mp50>(c[0], mp50(-h * (2 * qd[0] * qd[1] + qd[1] * qd[1]))));
  EXPECT_TRUE(same<mp50>(c[1], mp50(h * qd[0] * qd[0])));
  // The bar's mass matrix is constant: no Coriolis term; gravity N = (0, m g, 0).
  const ExpressionModel<mp50> bar(load_model(model_path("bar.json")));
  Vec<mp50> x(3), xd(3);
  x << mp50(0), mp50("0.4"), mp50("0.3");
  xd << mp50(1), mp50(-2), mp50(3);
  EXPECT_TRUE(same<mp50>(bar.coriolis(x, xd), Vec<mp50>(Vec<mp50>::Zero(3))));
  EXPECT_TRUE(same<mp50>(bar.potential_force(x), Vec<mp50>((Vec<mp50>(3) << 0, mp50("9.81"), 0).finished())));
}

TEST(ExpressionModel, DoubleAgreesWithMp50OnNonlinearModels) {
  Oracle o(load_model(model_path("two_link_arm.json")));
  Oracle b(load_model(model_path("bar.json")));
  for (const char* req : {R"({"op":"flow","mode":[],"q":["0.5","1"],"qd":["1","-1"],"u":["1","-2"],"scalar":"%"})"}) {
    std::string a = req, b = req;
    a.replace(a.find('%'), 1, "double");
    b.replace(b.find('%'), 1, "mp50");
    const json x = o.answer_line(a), y = o.answer_line(b);
    ASSERT_TRUE(x["ok"].get<bool>()) << x.dump();
    for (int i = 0; i < 2; ++i) {
      const double hi = std::stod(y["qdd"][i].get<std::string>());
      EXPECT_NEAR(x["qdd"][i].get<double>(), hi, 1e-12 * std::max(1.0, std::abs(hi)));
    }
  }
  // The bar resting flat on both ends (redundant? no: 2 rows, 3 dof): λ splits m g evenly.
  const json f = b.answer_line(R"({"op":"flow","mode":["left","right"],"q":[0,0,0],"qd":[0,0,0],"scalar":"mp50"})");
  ASSERT_TRUE(f["ok"].get<bool>()) << f.dump();
  EXPECT_EQ(f["lambda"]["left"].get<std::string>(), "4.905");
  EXPECT_EQ(f["lambda"]["right"].get<std::string>(), "4.905");
}

/// A Lagrangian model written in C++: a point mass in the bowl y ≥ x²/2 under gravity, with
/// Coulomb friction along the surface (row (1, x)). Every derived quantity comes from AD.
struct Bowl {
  ConstraintSet K = [] {
    ConstraintSet k;
    k.add_normal("floor");
    k.add_tangential("along", "floor");
    return k;
  }();
  rational m{3}, g{10}, mu{1, 2};
  Eigen::Index n() const { return 2; }
  Eigen::Index inputs() const { return 2; }
  const ConstraintSet& constraints() const { return K; }
  SlidingFriction sliding_friction() const { return SlidingFriction::coulomb; }
  rational friction(std::size_t i) const { return i == 1 ? mu : rational(0); }
  template <class T> T mass(Eigen::Index i, Eigen::Index j, const std::vector<T>&) const { return lift<T>(i == j ? m : rational(0)); }
  template <class T> T potential(const std::vector<T>& q) const { return lift<T>(rational(m * g)) * q[1]; }
  template <class T> T gap(std::size_t, const std::vector<T>& q) const { return q[1] - q[0] * q[0] / 2; }
  template <class T> T row(std::size_t, Eigen::Index j, const std::vector<T>& q) const { return j == 0 ? lift<T>(rational(1)) : q[0]; }
  template <class T>
  T force(Eigen::Index i, const T&, const std::vector<T>&, const std::vector<T>&, const std::vector<T>& u) const {
    return u[static_cast<std::size_t>(i)];
  }
};

// A nonlinear guard: the pendulum reaches the wall at θ = π/6 (l sin θ = d) moving toward it: an
// impact into {wall}, qd⁺ = 0, P̂ = −Λ A qd = (4/3)·√3 for θ̇ = 2 (M = m l² = 1, A = −cos θ).
TEST(ExpressionModel, PendulumHitsTheWall) {
  Oracle o(load_model(model_path("pendulum_wall.json")));
  const json g = o.answer_line(R"({"op":"guard","mode":[],"q":[0.5235987755982988],"qd":[2]})");
  ASSERT_TRUE(g["ok"].get<bool>()) << g.dump();
  EXPECT_EQ(g["case"], "impulsive");
  ASSERT_EQ(g["admissible"].size(), 1u);
  EXPECT_EQ(g["admissible"][0]["mode"], json({"wall"}));
  EXPECT_NEAR(g["admissible"][0]["impulse"]["wall"].get<double>(), 4.0 / 3.0 * std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(g["trend_decided"].get<bool>());
  // At rest against the wall with no torque, gravity pulls the bob away (λ = 0 would need a trend):
  const json rest = o.answer_line(R"({"op":"guard","mode":["wall"],"q":[0.5235987755982988],"qd":[0],"u":[0]})");
  ASSERT_TRUE(rest["ok"].get<bool>()) << rest.dump();
  EXPECT_EQ(rest["admissible"][0]["mode"], json::array());  // liftoff: A q̈ > 0 under gravity
  // Pushed into the wall by a torque larger than gravity's: it stays.
  const json pushed = o.answer_line(R"({"op":"guard","mode":["wall"],"q":[0.5235987755982988],"qd":[0],"u":[10]})");
  EXPECT_EQ(pushed["admissible"][0]["mode"], json({"wall"}));
  EXPECT_TRUE(pushed["stays"].get<bool>());
}

// Modes of nonlinear gaps by witness search (each witness verified in mp50; not exact).
TEST(ExpressionModel, ModesOfNonlinearGapsByWitnessSearch) {
  const auto labels_of = [](const std::string& file) {
    Oracle o(load_model(model_path(file)));
    const json a = o.answer_line(R"({"op":"modes"})");
    EXPECT_TRUE(a["ok"].get<bool>()) << a.dump();
    EXPECT_FALSE(a["exact"].get<bool>());
    std::vector<std::string> r;
    for (const auto& m : a["modes"]) r.push_back(m["label"].get<std::string>());
    return r;
  };
  EXPECT_EQ(labels_of("bar.json"), (std::vector<std::string>{"{}", "{left}", "{right}", "{left,right}"}));
  EXPECT_EQ(labels_of("pendulum_wall.json"), (std::vector<std::string>{"{}", "{wall}"}));
  EXPECT_EQ(labels_of("two_link_arm.json"), (std::vector<std::string>{"{}", "{wall}", "{wall,wall_t}"}));
  // The witness of the bar resting on both ends touches both: y = l sin θ = −l sin θ, so θ = 0, y = 0.
  Oracle bar(load_model(model_path("bar.json")));
  const json m = bar.answer_line(R"({"op":"modes","scalar":"mp50"})");
  const json& both = m["modes"][3]["witness"]["q"];
  EXPECT_LT(std::abs(std::stod(both[1].get<std::string>())), 1e-40);
  EXPECT_EQ(bar.answer_line(R"({"op":"transitions"})")["count"], 12);  // all 4·3 pairs: 4 modes, union always a mode
}

// A box resting flat on two frictional corners (docs/conventions.md §2): 4 rows, 3 degrees of freedom. The
// motion is unique (q̈ = 0), the forces are a set, and the flat rest is the one admissible mode.
TEST(ExpressionModel, BoxRestingFlatOnTwoFrictionalCorners) {
  Oracle o(parse_model(R"json({"coordinates":["x","y","theta"],"parameters":{"m":"2","l":"1/2","g":"10","mu":"1/2"},
    "mass_matrix":[["m","0","0"],["0","m","0"],["0","0","m*l^2/3"]],"potential":"m*g*y",
    "constraints":[{"name":"left","gap":"y - l*sin(theta)"},
                   {"name":"left_t","tangent_of":"left","row":["1","0","l*sin(theta)"],"friction":"mu"},
                   {"name":"right","gap":"y + l*sin(theta)"},
                   {"name":"right_t","tangent_of":"right","row":["1","0","-l*sin(theta)"],"friction":"mu"}],
    "configuration_box":{"x":["-1","1"],"y":["-1","1"],"theta":["-1","1"]}})json", "box.json"));
  const json f = o.answer_line(R"({"op":"flow","mode":["left","left_t","right","right_t"],"q":[0,0,0],"qd":[0,0,0],"scalar":"mp50"})");
  ASSERT_TRUE(f["ok"].get<bool>()) << f.dump();
  EXPECT_TRUE(f["motion_unique"].get<bool>());
  EXPECT_FALSE(f["force_unique"].get<bool>());
  for (const auto& a : f["qdd"]) EXPECT_LT(std::abs(std::stod(a.get<std::string>())), 1e-45);
  const json g = o.answer_line(R"({"op":"guard","mode":["left","left_t","right","right_t"],"q":[0,0,0],"qd":[0,0,0]})");
  ASSERT_TRUE(g["ok"].get<bool>()) << g.dump();
  ASSERT_EQ(g["admissible"].size(), 1u);
  EXPECT_EQ(g["admissible"][0]["mode"], json({"left", "left_t", "right", "right_t"}));
  EXPECT_FALSE(g["admissible"][0]["force_unique"].get<bool>());
  EXPECT_TRUE(g["stays"].get<bool>());
}

template <class A, class B> bool rows_of_both_equal(const A& a, const B& b, const Vec<rational>& q) {
  return a.rows(q) == b.rows(q) && a.gaps(q) == b.gaps(q) && a.potential_force(q) == b.potential_force(q);
}

TEST(LagrangianModel, CppAndFileModelsGiveIdenticalAnswers) {
  const LagrangianModel<rational, Bowl> cpp{Bowl{}};
  const ExpressionModel<rational> file(parse_model(R"({"coordinates":["x","y"],"parameters":{"m":"3","g":"10","mu":"1/2"},
    "inputs":["ux","uy"],"mass_matrix":[["m","0"],["0","m"]],"potential":"m*g*y","forces":["ux","uy"],
    "constraints":[{"name":"floor","gap":"y - x^2/2"},{"name":"along","tangent_of":"floor","row":["1","x"],"friction":"mu"}]})",
                                                   "bowl.json"));
  static_assert(Model<LagrangianModel<rational, Bowl>> && Model<ExpressionModel<rational>>);
  const State<rational> sliding{vec<rational>({"1", "1/2"}), vec<rational>({"1", "1"})};
  const Input<rational> u{0, vec<rational>({"1", "-2"})};
  const Mode floor = cpp.constraints().mode({"floor"}), stick = cpp.constraints().mode({"floor", "along"});
  EXPECT_EQ(snapshot(cpp, sliding).Adot_qd, snapshot(file, sliding).Adot_qd);
  EXPECT_EQ(snapshot(cpp, sliding).Adot_qd[0], rational(-1));  // qdᵀ∇²a qd = −ẋ²: the curvature
  const auto a = flow(cpp, floor, sliding, u), b = flow(file, floor, sliding, u);
  EXPECT_EQ(a.qdd, b.qdd);
  EXPECT_EQ(a.lambda, b.lambda);
  EXPECT_EQ(a.slip, b.slip);
  const State<rational> rest{vec<rational>({"1", "1/2"}), vec<rational>({"0", "0"})};
  EXPECT_EQ(flow(cpp, stick, rest, u).lambda, flow(file, stick, rest, u).lambda);
  const State<rational> falling{vec<rational>({"1", "1/2"}), vec<rational>({"0", "-1"})};
  const auto r = reset(cpp, Mode(), floor, falling), s = reset(file, Mode(), floor, falling);
  EXPECT_EQ(r.qd, s.qd);
  EXPECT_EQ(r.impulse, s.impulse);
  EXPECT_EQ(rows_of_both_equal(cpp, file, sliding.q), true);
}

// The simulate op (docs/protocol.md §4.10): events, final state, status and stats; bad requests are coded
// errors and the stream goes on.
TEST(Oracle, SimulateAnswersTheExecution) {
  Oracle o(load_model(model_path("chapter.json")));
  const json a = ask(o, R"({"op":"simulate","id":7,"mode":[],"q":[0,0],"qd":[1,0],"u":[0,-10],"until":20})");
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_EQ(a["id"], 7);
  EXPECT_EQ(a["status"], "reached_time");
  ASSERT_EQ(a["events"].size(), 4u);
  EXPECT_EQ(a["events"][0]["to"], json::array({"3"}));
  EXPECT_EQ(a["events"][0]["case"], "impulsive");
  EXPECT_EQ(a["events"][0]["cause"], "impact");
  EXPECT_NEAR(a["events"][0]["t"].get<double>(), std::sqrt(0.2), 1e-14);
  EXPECT_NEAR(a["events"][3]["t"].get<double>(), 16.1, 1e-12);
  EXPECT_EQ(a["final"]["mode"], json::array({"3", "4"}));
  EXPECT_EQ(a["final"]["t"].get<double>(), 20.0);
  EXPECT_GT(a["stats"]["steps"].get<int>(), 0);
  EXPECT_FALSE(a.contains("trajectory"));
  // mp50 answers in strings with every digit.
  const json b = ask(o, R"({"op":"simulate","scalar":"mp50","mode":[],"q":[0,0],"qd":[1,0],"u":[0,-10],"until":"1/2","trajectory":true})");
  ASSERT_TRUE(b["ok"].get<bool>()) << b.dump();
  EXPECT_EQ(b["events"][0]["t"].get<std::string>().substr(0, 40), "0.44721359549995793928183473374625524708");
  EXPECT_FALSE(b["trajectory"].empty());
  EXPECT_EQ(b["trajectory"].back()["t"], "0.5");
  const auto code = [&](const std::string& line) {
    const json e = ask(o, line);
    return e["ok"].get<bool>() ? std::string("ok") : e["error"]["code"].get<std::string>();
  };
  EXPECT_EQ(code(R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0]})"), "dimension_mismatch");  // no until
  EXPECT_EQ(code(R"({"op":"simulate","mode":["1"],"q":[0,0],"qd":[1,0],"until":1})"), "state_not_in_domain");
  EXPECT_EQ(code(R"({"op":"simulate","mode":["9"],"q":[0,0],"qd":[1,0],"until":1})"), "unknown_constraint");
  EXPECT_EQ(code(R"({"op":"simulate","scalar":"rational","mode":[],"q":[0,0],"qd":[1,0],"until":1})"), "not_supported");
  EXPECT_EQ(code(R"({"op":"simulate","mode":[],"q":[0,"nan"],"qd":[1,0],"until":1})"), "not_a_number");
  EXPECT_EQ(code(R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"until":1,"tol":-1})"), "usage");
  EXPECT_EQ(code(R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"until":1})"), "ok");
}

// Γ̃ of a nonlinear model is a lower bound from a witness search: each reported pair is re-checked by
// the guard at its witness state, and the pendulum's impact and liftoff are found.
TEST(Oracle, AchievableOfNonlinearModelsIsAVerifiedLowerBound) {
  for (const char* file : {"pendulum_wall.json", "bar.json", "rocking_block.json"}) {
    Oracle o(load_model(model_path(file)));
    const json a = ask(o, R"({"op":"achievable"})");
    ASSERT_TRUE(a["ok"].get<bool>()) << file << ": " << a.dump();
    EXPECT_FALSE(a["exact"].get<bool>());
    EXPECT_GT(a["count"].get<int>(), 0) << file;
    for (const auto& t : a["achievable"]) {
      json g{{"op", "guard"}, {"mode", t["from"]}, {"q", t["witness"]["q"]}, {"qd", t["witness"]["qd"]}};
      const json answer = o.answer(g);
      ASSERT_TRUE(answer["ok"].get<bool>()) << answer.dump();
      EXPECT_NE(std::find(answer["next"].begin(), answer["next"].end(), t["to"]), answer["next"].end()) << file << " " << t.dump();
      EXPECT_EQ(answer["case"], t["case"]);
    }
  }
  Oracle p(load_model(model_path("pendulum_wall.json")));
  const json a = ask(p, R"({"op":"achievable","u":[0]})");
  ASSERT_EQ(a["count"], 2);
  EXPECT_EQ(a["achievable"][0]["to"], json::array({"wall"}));
  EXPECT_EQ(a["achievable"][0]["case"], "impulsive");
  EXPECT_EQ(a["achievable"][1]["from"], json::array({"wall"}));
}

// --csv and --svg: one CSV row per dense point with every column; an SVG with the region, the path and
// the time plots; a missing trajectory is a usage error.
TEST(Oracle, SimulateCsvAndSvg) {
  Oracle o(load_model(model_path("chapter.json")));
  const json a = ask(o, R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"u":[0,-10],"until":2,"output_step":0.25,"trajectory":true})");
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  std::ostringstream csv;
  write_csv(csv, a, o.spec());
  std::istringstream in(csv.str());
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "t,j,mode,q_x,q_y,qd_x,qd_y,lambda_1,lambda_2,lambda_3,lambda_4,gap_1,gap_2,gap_3,gap_4");
  std::size_t rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 14) << row;
  }
  EXPECT_EQ(rows, a["trajectory"].size());
  EXPECT_GE(rows, 9u);  // t = 0, 0.25, …, 2 at least
  std::ostringstream svg;
  write_svg(svg, a, o.spec());
  const std::string s = svg.str();
  EXPECT_EQ(s.rfind("<svg", 0) == 0 || s.rfind("<?xml", 0) == 0, true);
  EXPECT_NE(s.find("</svg>"), std::string::npos);
  EXPECT_NE(s.find("<path d=\"M"), std::string::npos);  // the path and the time plots
  json no_points = a;
  no_points.erase("trajectory");
  std::ostringstream sink;
  EXPECT_THROW(write_svg(sink, no_points, o.spec()), Error);
}

// A frictional mode is one CSV field (RFC 4180 quotes it), and only normals have gap columns; read back
// by the candidate reader of `rbhd compare` (read_csv_records).
TEST(Oracle, CsvOfAFrictionalRunHasOneModeFieldAndTheGapsOfNormals) {
  Oracle o(load_model(model_path("rocking_block.json")));
  const json a = ask(o, R"({"op":"simulate","mode":["L","Lt"],"q":[0,1.0449208736014398,0.1],"qd":[0,0,0],"until":0.1,"trajectory":true})");
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  std::stringstream csv;
  write_csv(csv, a, o.spec());
  const auto records = read_csv_records(csv, "run.csv");
  ASSERT_EQ(records.size(), a["trajectory"].size() + 1);
  const std::vector<std::string> header = {"t", "j", "mode", "q_x", "q_y", "q_theta", "qd_x", "qd_y", "qd_theta",
                                           "lambda_L", "lambda_Lt", "lambda_R", "lambda_Rt", "gap_L", "gap_R"};
  EXPECT_EQ(records[0], header);
  for (std::size_t i = 1; i < records.size(); ++i) ASSERT_EQ(records[i].size(), header.size()) << "row " << i;
  EXPECT_EQ(records[1][2], "{L,Lt}");
}

// A field the op does not read is a usage error naming it and the fields the op reads, on both the
// general and the fast path: a misspelt "uu" must not silently leave u at zero.
TEST(Oracle, UnknownFieldsAreUsageErrors) {
  Oracle o(load_model(model_path("chapter.json")));
  const std::string line = R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0],"uu":[0,-10]})";
  const json a = ask(o, line);
  ASSERT_FALSE(a["ok"].get<bool>());
  EXPECT_EQ(a["error"]["code"], "usage");
  EXPECT_EQ(a["error"]["message"], "unknown field \"uu\" for op guard (it reads: op, id, scalar, mode, q, qd, u, t, max_trend_order, explain, snap, snap_distance)");
  std::string text;
  o.answer_text(line, text);
  EXPECT_EQ(text, json_text(a));
  EXPECT_EQ(ask(o, R"({"op":"modes","u":[0,0]})")["error"]["code"], "usage");
  EXPECT_EQ(ask(o, R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"until":1,"tolerance":1e-9})")["error"]["code"], "usage");
  EXPECT_TRUE(ask(o, R"({"op":"guard","id":3,"scalar":"double","mode":["1"],"q":[-1,1],"qd":[-5,0],"u":[0,-10],"t":0,"max_trend_order":2})")["ok"]
                  .get<bool>());
}

// "scalar" defaults to "auto": the set-valued ops of a polyhedral model answer exactly (rational), and
// say which arithmetic they used; every other op, and every op of a nonlinear model, in double.
TEST(Oracle, AutoScalarIsRationalForTheSetValuedOpsOfPolyhedralModels) {
  Oracle o(load_model(model_path("chapter.json")));
  for (const char* op : {"modes", "transitions", "achievable"}) {
    const json a = ask(o, std::string(R"({"op":")") + op + "\"}");
    ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
    EXPECT_EQ(a["scalar"], "rational") << op;
    EXPECT_TRUE(a["exact"].get<bool>()) << op;
  }
  EXPECT_EQ(ask(o, R"({"op":"modes","scalar":"double"})")["scalar"], "double");
  const json g = ask(o, R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0]})");
  EXPECT_TRUE(g["admissible"][0]["qd_plus"][0].is_number());  // double: numbers, not exact strings
  Oracle bead(load_model(model_path("bead.json")));
  EXPECT_EQ(ask(bead, R"({"op":"modes"})")["scalar"], "double");
  EXPECT_EQ(ask(o, R"({"op":"modes","scalar":"quad"})")["error"]["code"], "usage");
}

// check reports each problem once, at the first sample point that shows it, with the entry or pivot
// that fails; a nonlinear model without a configuration box gets a warning, not a problem.
TEST(Oracle, CheckNamesEachProblemOnceWithWhatFails) {
  Oracle bad(parse_model(R"({"coordinates":["x","y"],"mass_matrix":[["1","x"],["x","1"]],"constraints":[{"name":"a","gap":"y"}],
                             "configuration_box":{"x":["-2","2"],"y":["-1","1"]}})",
                         "bad.json"));
  const json a = ask(bad, R"({"op":"check"})");
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_FALSE(a["valid"].get<bool>());
  ASSERT_EQ(a["problems"].size(), 1u) << a.dump();
  EXPECT_EQ(a["problems"][0]["message"],
            "the mass matrix M(q) is not positive definite: pivot 2 of its elimination (leading minor 2 / leading minor 1) is -3 "
            "at q = (-2, -1) (and at 3 more sample points)");
  Oracle fine(parse_model(R"({"coordinates":["x"],"mass_matrix":[["1"]],"constraints":[{"name":"a","gap":"x"}]})", "one.json"));
  EXPECT_TRUE(ask(fine, R"({"op":"check"})")["valid"].get<bool>());
  EXPECT_TRUE(ask(fine, R"({"op":"check"})")["warnings"].empty());  // polyhedral: no box needed
  Oracle nobox(parse_model(R"({"coordinates":["x","y"],"mass_matrix":[["1","0"],["0","1"]],"constraints":[{"name":"a","gap":"x^2+y^2-1"}]})",
                           "disk.json"));
  const json c = ask(nobox, R"({"op":"check"})");
  EXPECT_TRUE(c["valid"].get<bool>());
  ASSERT_EQ(c["warnings"].size(), 1u);
  EXPECT_EQ(c["warnings"][0]["code"], "no_configuration_box");
}

TEST(Oracle, AnswerTextIsTheAnswerLineDumped) {
  // answer_text reads flat request lines with simdjson and writes their answers without JSON trees;
  // every line must get byte for byte the codec's text of answer_line(line): answers of every op and
  // scalar, errors, odd JSON.
  Oracle chapter(load_model(model_path("chapter.json"))), floor(load_model(model_path("floor_friction.json")));
  std::vector<std::string> lines = {
      R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0]})",
      R"({"op":"guard","mode":[],"q":[0.5,1],"qd":[0.25,2],"id":7})",
      R"( { "op" : "guard" , "mode" : [ "1" ] , "q" : [ "1/2" , 1 ] , "qd" : [ 1.0 , -0 ] , "u" : [ 0 , -1e0 ] } )",
      R"({"op":"guard","mode":["1","2"],"q":[2,1],"qd":[0,0],"u":[-1,1],"t":"1/3","id":"a"})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"u":[0,-9.81],"id":1.5,"extra":[1,"x",null]})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"id":null,"t":2})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"id":-3,"scalar":"double"})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"id":18446744073709551615})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1e-320,123456789012345678901234567890],"id":true})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"scalar":"rational","id":"\u00e9"})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"scalar":"mp50"})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"id":{"n":1}})",
      R"({"op":"guard","mode":["1"],"q":[0,0],"qd":[0,0]})",
      R"({"op":"guard","mode":["9"],"q":[0,1],"qd":[0,0]})",
      R"({"op":"guard","mode":[1],"q":[0,1],"qd":[0,0]})",
      R"({"op":"guard","mode":"1","q":[0,1],"qd":[0,0]})",
      R"({"op":"guard","mode":[],"q":[0],"qd":[0,0]})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[0,"x"]})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[0,[0]]})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[0,0],"u":null})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[0,0],"t":true})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[0,0],"scalar":3})",
      R"({"op":"guard","mode":[],"mode":["1"],"q":[0,1],"qd":[0,0]})",
      R"({"op":"guard","mode":[],"q":[01,0],"qd":[0,0]})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[0,0]} x)",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[0,0])",
      R"({"op":"guard"})",
      R"({"op":"flow","mode":["1"],"q":[0,1],"qd":[1,0],"u":[0,-1]})",
      R"({"op":"fly"})",
      "[1,2]",
      R"({"op":"guard","mode":[],"q":[1e400,0],"qd":[0,0]})",  // out of range for json::parse too
      R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0],"max_trend_order":0})",
      R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0],"max_trend_order":"x"})",
      R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0]}  )",
      R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0],"id":"a\"b\u0001\u00e9"})",
      R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0],"id":[1]})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"id":"x","id":"y"})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"u":[0,tru]})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"x":{"a":nul}})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"x":"\ud800"})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1e-5,-0.0001],"t":0.1,"scalar":"mp50"})",
      R"({"op":"flow","mode":[],"q":[0,0],"qd":[1,1],"u":["1/3",-1],"t":"1/2","scalar":"rational","id":2})",
      R"({"op":"flow","mode":["1"],"q":[0,1],"qd":[1,0],"u":[0,-1],"slip":{}})",
      R"({"op":"domain","mode":["1"],"q":[0,1.5],"qd":[1,1]})",
      R"({"op":"domain","mode":["1","2"],"q":[2,1],"qd":[0,0],"scalar":"mp100"})",
      R"({"op":"reset","from":["1"],"to":["1","4"],"q":[-1,1],"qd":[-5,0],"scalar":"rational"})",
      R"({"op":"reset","from":[],"to":["1"],"q":[0,1],"qd":[1,2]})",
      R"({"op":"modes"})",
      R"({"op":"modes","scalar":"rational","id":1e300})",
      R"({"op":"transitions","id":-0})",
      R"({"op":"achievable","u":[0,-1]})",
      R"({"op":"check"})",
      R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"u":[0,-10],"until":20})",
      R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"u":[0,-10],"until":"3/2","trajectory":true,"output_step":0.25})",
      R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"until":1,"samples":2.5})",
      R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"until":-1})",
      R"({"op":"simulate","mode":[],"q":[0,0],"qd":[1,0],"until":1,"scalar":"rational"})",
      "{not json"};
  for (int x = -2; x <= 2; ++x)
    for (int y = -1; y <= 1; ++y)
      for (const char* qd : {"[0,0]", "[1,-1]", "[-2,0.5]", "[0,1]"})
        for (const char* mode : {"[]", R"(["1"])", R"(["2"])", R"(["3"])", R"(["4"])", R"(["1","4"])", R"(["2","3"])"})
          lines.push_back(R"({"op":"guard","mode":)" + std::string(mode) + R"(,"q":[)" + std::to_string(x) + "," +
                          std::to_string(y) + R"(],"qd":)" + qd + R"(,"u":[1,-1]})");
  for (const char* mode : {"[]", R"(["floor"])", R"(["floor","slide"])"})
    for (const char* qd : {"[0,0]", "[1,0]", "[-1,0]", "[0,-1]"})
      for (const char* u : {"[0,-1]", "[1,-1]", "[0.5,-1]", "[-3,-4]", "[1,1]"})
        lines.push_back(R"({"op":"guard","mode":)" + std::string(mode) + R"(,"q":[0,0],"qd":)" + qd + R"(,"u":)" + u + "}");
  int answered = 0;
  for (const char* slip : {"{}", R"({"slide":1})", R"({"slide":-1})", R"({"slide":2})", R"({"floor":1})", R"({"slide":1.0})"})
    lines.push_back(R"({"op":"flow","mode":["floor","slide"],"q":[0,0],"qd":[1,0],"u":[0,-1],"slip":)" + std::string(slip) + "}");
  for (Oracle* o : {&chapter, &floor})
    for (const auto& line : lines) {
      std::string text = "before:";
      o->answer_text(line, text);
      const json a = o->answer_line(line);
      EXPECT_EQ(text, "before:" + json_text(a)) << line;  // the codec's text of the general way's answer
      EXPECT_EQ(json::parse(text.substr(7)), a) << line;   // the same values
      answered += a["ok"].get<bool>() && a.contains("admissible");
    }
  EXPECT_GT(answered, 100);  // many guard answers, not only errors
}

TEST(Oracle, JsonTextIsDumpsLayoutWithShortestDigits) {
  // Doubles: std::to_chars's shortest digits that read back, in nlohmann::json::dump's layout; the
  // text is dump's except where its Grisu2 gives a longer or less close string.
  for (double x : {0.0, -0.0, 1.0, -2.5, 100.0, 1e15, 1e16, 123456789012345.6, 0.001, 0.0001, 1e-5, 1.5e-7, 1e300, 5e-324,
                   0.1, 1.0 / 3, -9.81})
    EXPECT_EQ(json_text(json(x)), json(x).dump()) << x;
  EXPECT_EQ(json_text(json(std::nan(""))), "null");
  std::mt19937_64 g(20261215);
  int differ = 0, tried = 0;
  for (int i = 0; i < 200000; ++i) {
    double x;
    const std::uint64_t bits = g();
    if (i % 2) std::memcpy(&x, &bits, sizeof x);
    else x = std::ldexp(static_cast<double>(bits >> 11), -53) * 20 - 10;  // values of the size states have
    if (!std::isfinite(x)) continue;
    ++tried;
    const std::string ours = json_text(json(x)), dump = json(x).dump();
    ASSERT_EQ(json::parse(ours).get<double>(), x) << ours;  // reads back to x
    ASSERT_LE(ours.size(), dump.size()) << ours << " vs " << dump;
    const auto e = ours.find('e'), f = dump.find('e');
    ASSERT_EQ(e == std::string::npos, f == std::string::npos) << ours << " vs " << dump;  // the same layout
    if (e != std::string::npos) {
      ASSERT_EQ(ours.substr(e), dump.substr(f)) << ours << " vs " << dump;
    }
    differ += ours != dump;
  }
  EXPECT_LT(differ, tried / 200) << differ << " of " << tried;  // about 0.1%
  // Strings: escaped as dump escapes them; integers as they are.
  for (const json& j : {json("a\"b\\c\x01\x1f\x7f\n\t\r\b\f é ∂"), json(-3), json(18446744073709551615ull), json::array(),
                        json::object(), json{{"b", 1}, {"a", {1.5, nullptr, true}}}})
    EXPECT_EQ(json_text(j), j.dump());
  EXPECT_EQ(json_text(json("bad \xff byte")), "\"bad \xef\xbf\xbd byte\"");  // where dump would throw
}

}  // namespace
}  // namespace rbhd::testing
