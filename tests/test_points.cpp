// Contacts given by a point of a body and a fixed surface (docs/model-format.md §9.1) against the
// same contacts written by hand: the rocking block (nonlinear: gaps, rows and Ȧ qd at seeded random
// states and guards at several states in double and mp50, the Zeno execution in double), the V-groove
// (polyhedral, its normals of length 5: exact in rational) and the cube on its edges (3-D: the
// tangent basis); the frame of a surface (rbhd/model/surface.hpp); the errors of the new fields.
#include "guard_compare.hpp"
#include "model_files.hpp"
#include "simulating.hpp"

#include "rbhd/io/expression_model.hpp"
#include "rbhd/model/surface.hpp"

#include <array>
#include <cmath>
#include <random>

namespace rbhd::testing {
namespace {

const char* const kRockingPoints = R"json({
  "coordinates": ["x", "y", "theta"],
  "parameters": {"m": "1", "w": "1/2", "h": "1", "g": "9.81", "mu": "5"},
  "mass_matrix": [["m", "0", "0"], ["0", "m", "0"], ["0", "0", "m*(w^2+h^2)/3"]],
  "potential": "m*g*y",
  "constraints": [
    {"name": "L", "point": ["x - w*cos(theta) + h*sin(theta)", "y - w*sin(theta) - h*cos(theta)"],
     "surface": {"normal": ["0", "1"], "offset": "0"}, "friction": "mu"},
    {"name": "R", "point": ["x + w*cos(theta) + h*sin(theta)", "y + w*sin(theta) - h*cos(theta)"],
     "surface": {"normal": ["0", "1"], "offset": "0"}, "friction": "mu"}
  ],
  "configuration_box": {"x": ["-2", "2"], "y": ["-1", "3"], "theta": ["-1.6", "1.6"]}
})json";

// The V-groove with its walls' normals (±3, 4), of length 5: the frame normalises them exactly.
const char* const kVgroovePoints = R"({
  "coordinates": ["x", "y"],
  "parameters": {"m": "1", "g": "9.81", "mu": "1/2"},
  "mass_matrix": [["m", "0"], ["0", "m"]],
  "potential": "m*g*y",
  "constraints": [
    {"name": "L", "point": ["x", "y"], "surface": {"normal": ["3", "4"]}, "friction": "mu"},
    {"name": "R", "point": ["x", "y"], "surface": {"normal": ["-3", "4"]}, "friction": "mu"}
  ]
})";

// The cube's four edges, each a point of the cross-section (x, y) with z, on the floor (0, 1, 0):
// the corner (sx h, sy h) turned by theta.
std::string cube_points() {
  std::string c;
  const std::vector<std::array<std::string, 3>> corners{{"BL", "-", "-"}, {"BR", "+", "-"}, {"TL", "-", "+"}, {"TR", "+", "+"}};
  for (const auto& [name, sx, sy] : corners) {
    const std::string x = "x " + sx + " h*cos(theta) " + (sy == "+" ? "-" : "+") + " h*sin(theta)";
    const std::string y = "y " + sx + " h*sin(theta) " + sy + " h*cos(theta)";
    c += std::string(c.empty() ? "" : ",") + "{\"name\": \"" + name + "\", \"point\": [\"" + x + "\", \"" + y +
         "\", \"z\"], \"surface\": {\"normal\": [\"0\", \"1\", \"0\"]}, \"friction\": \"mu\"}";
  }
  return R"({"coordinates": ["x", "y", "z", "theta"], "parameters": {"m": "1", "h": "1/4", "g": "9.81", "mu": "2/5"},
    "mass_matrix": [["m", "0", "0", "0"], ["0", "m", "0", "0"], ["0", "0", "m", "0"], ["0", "0", "0", "2*m*h^2/3"]],
    "potential": "m*g*y", "constraints": [)" + c + "]}";
}

/// The same constraint set up to names: kinds and α in order.
void expect_same_structure(const ConstraintSet& a, const ConstraintSet& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.is_normal(k), b.is_normal(k)) << k;
    EXPECT_EQ(a.alpha(k), b.alpha(k)) << k;
  }
}

/// Gaps, rows and Ȧ qd of two models at `count` seeded random states in [-1.5, 1.5]ⁿ.
template <class S, class M> void expect_same_rows(const M& a, const M& b, unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int s = 0; s < count; ++s) {
    Vec<S> q(a.n()), qd(a.n());
    for (Eigen::Index i = 0; i < a.n(); ++i) q[i] = S(u(rng)), qd[i] = S(u(rng));
    EXPECT_TRUE(same<S>(a.gaps(q), b.gaps(q))) << "sample " << s;
    const Mat<S> A = a.rows(q), B = b.rows(q);
    for (Eigen::Index k = 0; k < A.rows(); ++k) EXPECT_TRUE(same<S>(Vec<S>(A.row(k).transpose()), Vec<S>(B.row(k).transpose()))) << "row " << k;
    EXPECT_TRUE(same<S>(a.rows_dot_qd(q, qd), b.rows_dot_qd(q, qd))) << "sample " << s;
  }
}

template <class S> class PointContacts : public ::testing::Test {};
using Floating = ::testing::Types<double, mp50>;
TYPED_TEST_SUITE(PointContacts, Floating);

TYPED_TEST(PointContacts, RockingBlockRowsAreTheHandWrittenOnes) {
  using S = TypeParam;
  const ModelSpec hand = load_model(model_path("rocking_block.json")), points = parse_model(kRockingPoints, "points.json");
  EXPECT_EQ(points.K.names(points.K.all()), (std::vector<std::string>{"L", "L_t", "R", "R_t"}));
  expect_same_structure(hand.K, points.K);
  EXPECT_FALSE(points.polyhedral());
  expect_same_rows<S>(ExpressionModel<S>(hand), ExpressionModel<S>(points), 20261215u, 200);
}

// Guards at rest flat, landing flat, on one corner at rest and tipping onto it, rocking onto the other.
TYPED_TEST(PointContacts, RockingBlockGuardsAgree) {
  using S = TypeParam;
  using std::cos;
  using std::sin;
  const ModelSpec hand = load_model(model_path("rocking_block.json")), points = parse_model(kRockingPoints, "points.json");
  const ExpressionModel<S> a(hand), b(points);
  const S theta = v<S>("0.1"), corner = S(v<S>("1/2") * sin(theta) + cos(theta));  // L on the floor at θ = 0.1
  const std::vector<std::pair<std::vector<std::string>, State<S>>> cases{
      {{}, state<S>({"0", "1", "0"}, {"0", "0", "0"})},
      {{"L", "Lt", "R", "Rt"}, state<S>({"0", "1", "0"}, {"0", "0", "0"})},
      {{}, state<S>({"0", "1", "0"}, {"1/2", "-1", "1/3"})},
      {{"L", "Lt"}, {Vec<S>((Vec<S>(3) << S(0), corner, theta).finished()), Vec<S>::Zero(3)}},
      {{}, {Vec<S>((Vec<S>(3) << S(0), corner, theta).finished()), Vec<S>((Vec<S>(3) << S(0), S(-1), S(0)).finished())}},
      {{"L", "Lt"}, {Vec<S>((Vec<S>(3) << S(0), corner, theta).finished()), Vec<S>((Vec<S>(3) << S(-corner), S(v<S>("1/2") * cos(theta) - sin(theta)), S(1)).finished())}},  // turning about L
  };
  for (const auto& [mode, x] : cases) {
    const Mode I = hand.K.mode(mode);
    const GuardResult<S> g = guard(snapshot(a, x), I), h = guard(snapshot(b, x), I);
    EXPECT_EQ(guard_difference(h, g), "") << "mode {" << hand.K.label(I) << "}";
    EXPECT_FALSE(g.admissible.empty()) << "mode {" << hand.K.label(I) << "}";
  }
}

// The Zeno execution of proofs/simulate_bodies.md §J from both files: the same events, in the same
// modes (in double: in mp50 the run takes minutes).
TEST(PointContactsDouble, RockingBlockExecutionsAgree) {
  using S = double;
  using std::cos;
  using std::sin;
  const ModelSpec hand = load_model(model_path("rocking_block.json")), points = parse_model(kRockingPoints, "points.json");
  const S theta = v<S>("0.1");
  const State<S> x0{Vec<S>((Vec<S>(3) << S(0), S(v<S>("1/2") * sin(theta) + cos(theta)), theta).finished()), Vec<S>::Zero(3)};
  const auto a = simulate(ExpressionModel<S>(hand), hand.K.mode({"L", "Lt"}), x0, {}, S(3));
  const auto b = simulate(ExpressionModel<S>(points), points.K.mode({"L", "L_t"}), x0, {}, S(3));
  ASSERT_EQ(a.status, SimulationStatus::zeno) << a.message;
  EXPECT_EQ(b.status, a.status) << b.message;
  ASSERT_EQ(b.events.size(), a.events.size());
  ASSERT_GE(a.events.size(), 9u);
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(b.events[i].to, a.events[i].to) << "event " << i;
    EXPECT_TRUE(close(b.events[i].t, a.events[i].t)) << "event " << i;
    EXPECT_TRUE(close(b.events[i].qd_plus, a.events[i].qd_plus)) << "event " << i;
  }
}

// Polyhedral and exact: the frame turns (±3, 4) into (±3/5, 4/5) and τ = (4/5, ∓3/5), vgroove.json's
// hand-written walls, so every snapshot and guard is the same rational answer.
TEST(PointContactsExact, VgrooveWithNormalsOfLengthFive) {
  using S = rational;
  const ModelSpec hand = load_model(model_path("vgroove.json")), points = parse_model(kVgroovePoints, "points.json");
  ASSERT_TRUE(points.polyhedral());
  expect_same_structure(hand.K, points.K);
  const PolyhedralModel<S> a = polyhedral_model<S>(hand), b = polyhedral_model<S>(points);
  const std::vector<std::pair<std::vector<std::string>, State<S>>> cases{
      {{}, state<S>({"0", "1"}, {"1", "-2"})},
      {{}, state<S>({"0", "0"}, {"0", "-1"})},
      {{"L", "Lt", "R", "Rt"}, state<S>({"0", "0"}, {"0", "0"})},
      {{"L"}, state<S>({"-4", "3"}, {"4", "-3"})},
      {{"L", "Lt"}, state<S>({"-4", "3"}, {"0", "0"})}};
  for (const auto& [mode, x] : cases) {
    const Snapshot<S> s = snapshot(a, x), t = snapshot(b, x);
    EXPECT_EQ(t.A, s.A);
    EXPECT_EQ(t.gap, s.gap);
    EXPECT_EQ(t.mu, s.mu);
    const Mode I = hand.K.mode(mode);
    EXPECT_EQ(guard_difference(guard(t, I), guard(s, I)), "") << "mode {" << hand.K.label(I) << "}";
  }
}

// 3-D: on the floor (0, 1, 0) the basis is τ₁ = (1, 0, 0), τ₂ = (0, 0, 1), cube_edge_3d.json's rows
// across the edge (BLx) and along it (BLz).
TEST(PointContactsSpace, CubeEdgesHaveTheHandWrittenPyramid) {
  const ModelSpec hand = load_model(model_path("cube_edge_3d.json")), points = parse_model(cube_points(), "cube.json");
  EXPECT_EQ(points.K.names(points.K.mode({"BL", "BL_t1", "BL_t2"})), (std::vector<std::string>{"BL", "BL_t1", "BL_t2"}));
  expect_same_structure(hand.K, points.K);
  expect_same_rows<mp50>(ExpressionModel<mp50>(hand), ExpressionModel<mp50>(points), 7u, 100);
}

// The frame of seeded random normals: ν and the τ_r orthonormal (exactly in rational when |n| is
// rational, to 1e-45 in mp50 otherwise); τ = (ν₂, −ν₁) in 2-D; the documented examples.
TEST(SurfaceFrame, OrthonormalAndExactWhenTheLengthIsRational) {
  const auto check = [](const auto& f, const auto& eps) {
    using S = std::decay_t<decltype(eps)>;
    std::vector<std::vector<S>> all = f.tangents;
    all.insert(all.begin(), f.normal);
    for (std::size_t i = 0; i < all.size(); ++i)
      for (std::size_t j = 0; j < all.size(); ++j) {
        S dot(0);
        for (std::size_t d = 0; d < all[i].size(); ++d) dot += all[i][d] * all[j][d];
        EXPECT_LE(abs_value(S(dot - S(i == j ? 1 : 0))), eps) << i << "·" << j;
      }
  };
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> entry(-5, 5);
  for (int s = 0; s < 200; ++s) {
    std::vector<mp50> n{mp50(entry(rng)), mp50(entry(rng)), mp50(entry(rng))};
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) continue;
    const auto axis = static_cast<std::size_t>(std::min_element(n.begin(), n.end()) - n.begin());
    check(surface_frame<mp50>(n, mp50(0), axis, "n"), mp50("1e-45"));
    if (n[0] != 0 || n[1] != 0) check(surface_frame<mp50>({n[0], n[1]}, mp50(0), 0, "n"), mp50("1e-45"));
  }
  for (const auto& n : std::vector<std::vector<int>>{{1, 2, 2}, {2, -3, 6}, {-4, 4, 7}, {0, 0, -3}, {0, 3, 4}, {3, 4}, {0, -2}}) {
    std::vector<rational> r(n.begin(), n.end());
    const auto axis = static_cast<std::size_t>(std::min_element(r.begin(), r.end()) - r.begin());
    check(surface_frame<rational>(r, rational(5), axis, "n"), rational(0));
  }
  const SurfaceFrame<rational> floor = surface_frame<rational>({0, 2, 0}, rational(-3), 0, "n");
  EXPECT_EQ(floor.normal, (std::vector<rational>{0, 1, 0}));
  EXPECT_EQ(floor.offset, rational(-3, 2));  // the signed distance: (n·x + offset)/|n|
  EXPECT_EQ(floor.tangents, (std::vector<std::vector<rational>>{{1, 0, 0}, {0, 0, 1}}));
  EXPECT_EQ(surface_frame<rational>({1, 0, 0}, rational(0), 1, "n").tangents, (std::vector<std::vector<rational>>{{0, 1, 0}, {0, 0, 1}}));
  EXPECT_EQ(surface_frame<rational>({-3, 4}, rational(0), 0, "n").tangents, (std::vector<std::vector<rational>>{{rational(4, 5), rational(3, 5)}}));
  try {
    (void)surface_frame<rational>({1, 1}, rational(0), 0, "m.json: constraints[0].surface.normal");
    ADD_FAILURE() << "(1, 1) has no rational length";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), "not_exact");
    EXPECT_EQ(std::string(e.what()).rfind("m.json: constraints[0].surface.normal: |n| = √(2) is not rational", 0), 0u) << e.what();
  }
  const SurfaceFrame<double> diagonal = surface_frame<double>({1, 1}, 0.0, 0, "n");  // a floating scalar normalises any normal
  EXPECT_NEAR(diagonal.normal[0], std::sqrt(0.5), 1e-15);
}

TEST(PointContactsFile, BadFieldsGiveCodedErrorsNamingThem) {
  const auto code = [](const std::string& contact) {
    try {
      parse_model(R"({"coordinates":["x","y"],"parameters":{"mu":"1/2"},"mass_matrix":[["1","0"],["0","1"]],"constraints":[)" + contact + "]}", "m.json");
    } catch (const Error& e) {
      return e.code() + ": " + e.what();
    }
    return std::string("no error");
  };
  const std::string floor = R"("surface":{"normal":["0","1"]})";
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"],)" + floor + "}"), "no error");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"],)" + floor + R"(,"frition":"mu"})"), "model_invalid: m.json: constraints[0].frition: unknown field");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"],"surface":{"nromal":["0","1"]}})"), "model_invalid: m.json: constraints[0].surface.nromal: unknown field");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"],"surface":{"normal":["0","1","0"]}})"),
            "dimension_mismatch: m.json: constraints[0].surface.normal: must have 2 entries, as the point has");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y","x","y"],)" + floor + "}"),
            "dimension_mismatch: m.json: constraints[0].point: must have 2 or 3 entries (a point in the plane or in space)");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"],"surface":{"normal":["0","mu*0"]}})"), "model_invalid: m.json: constraints[0].surface.normal: is zero");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"],"surface":{"normal":["0","x"]}})"),
            "model_invalid: m.json: constraints[0].surface.normal[1]: may depend only on parameters");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y_dot"],)" + floor + "}"),
            "model_invalid: m.json: constraints[0].point[1]: may depend only on the coordinates and parameters");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y +"],)" + floor + "}"),
            "parse_error: m.json: constraints[0].point[1]: expected a number, a name or '(' at position 4 in 'y +'");
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"],"gap":"y",)" + floor + "}").rfind("model_invalid: m.json: constraints[0]: a constraint is a normal", 0), 0u);
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"]})").rfind("model_invalid: m.json: constraints[0].surface: is required", 0), 0u);
  EXPECT_EQ(code(R"({"name":"a",)" + floor + "}").rfind("model_invalid: m.json: constraints[0].point: is required", 0), 0u);
  EXPECT_EQ(code(R"({"name":"a","point":["x","y"],)" + floor + R"(,"friction":"x"})"),
            "model_invalid: m.json: constraints[0].friction: may depend only on parameters");
  EXPECT_EQ(code(R"({"name":"a_t","gap":"x"},{"name":"a","point":["x","y"],)" + floor + R"(,"friction":"mu"})").rfind("model_invalid: m.json: constraints[1]: ", 0), 0u);
  // In rational a normal of irrational length is not exact, named where it is; in double it is normalised.
  const ModelSpec diagonal = parse_model(R"({"coordinates":["x","y"],"mass_matrix":[["1","0"],["0","1"]],
      "constraints":[{"name":"a","point":["x","y"],"surface":{"normal":["1","1"],"offset":"1"}}]})", "d.json");
  EXPECT_TRUE(diagonal.polyhedral());
  try {
    (void)polyhedral_model<rational>(diagonal);
    ADD_FAILURE() << "not exact";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("d.json: constraints[0].surface.normal: |n| = √(2)", 0), 0u) << e.what();
  }
  EXPECT_NEAR(polyhedral_model<double>(diagonal).gaps(Vec<double>::Zero(2))[0], std::sqrt(0.5), 1e-15);  // (n·0 + 1)/|n|
}

}  // namespace
}  // namespace rbhd::testing
