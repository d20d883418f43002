// The figures of a guard at a corner (rbhd/io/figure.hpp, `rbhd figure`): every region's answer is
// the guard's at other interior directions than the ones the figure asked (rational), the chapter's
// corner of walls 1 and 4 has the cones worked out by hand, the SVG has what its legend promises,
// and models that are not planar polyhedral are refused. Also the simulate drawing's marks of modes
// visited for zero time and its view of the whole region (src/svg.cpp).
#include "model_files.hpp"
#include "testing.hpp"

#include "rbhd/io/figure.hpp"
#include "rbhd/io/plot.hpp"

#include <cmath>
#include <sstream>

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

double angle(const json& d) { return std::atan2(std::stod(d[1].get<std::string>()), std::stod(d[0].get<std::string>())); }
rational at(const json& d, std::size_t i) { return parse_scalar<rational>(d[i].get<std::string>()); }

/// The modes the guard admits (with slips) and its case at the plane's point `v`, asked directly.
json guard_at(Oracle& oracle, const json& fig, const rational& vx, const rational& vy) {
  const rational ax = at(fig["apex"], 0), ay = at(fig["apex"], 1);
  const json v = json::array({to_string(rational(ax + vx)), to_string(rational(ay + vy))});
  json r{{"op", "guard"}, {"scalar", "rational"}, {"mode", fig["mode"]}, {"q", fig["q"]}};
  if (fig["kind"] == "velocity") r["qd"] = v, r["u"] = fig["u"];
  else r["qd"] = json::array({"0", "0"}), r["u"] = v;
  const json a = oracle.answer(r);
  EXPECT_TRUE(a["ok"].get<bool>()) << a.dump();
  json adm = json::array();
  for (const auto& c : a["admissible"]) adm.push_back({{"mode", c["mode"]}, {"slip", c["slip"]}});
  return {{"case", a["case"]}, {"admissible", adm}};
}

json expected(const json& fig, const json& item) {
  const json& s = fig["answers"][item["answer"].get<std::size_t>()];
  return {{"case", s["case"]}, {"admissible", s["admissible"]}};
}

/// Every cone's answer is the guard's at two directions just inside its two edges (1000 from + perp(from)
/// and 1000 to − perp(to), strictly inside, exact), every ray's at 7 times its direction.
void check_regions(Oracle& oracle, const json& fig) {
  for (const auto& it : fig["items"]) {
    if (it["type"] == "ray") {
      EXPECT_EQ(guard_at(oracle, fig, 7 * at(it["direction"], 0), 7 * at(it["direction"], 1)), expected(fig, it)) << it.dump();
      continue;
    }
    EXPECT_TRUE(it["constant"].get<bool>()) << it.dump();
    const rational fx = at(it["from"], 0), fy = at(it["from"], 1), tx = at(it["to"], 0), ty = at(it["to"], 1);
    double span = angle(it["to"]) - angle(it["from"]);
    while (span <= 0) span += 2 * 3.14159265358979323846;
    ASSERT_GT(span, 2e-3) << it.dump();  // both samples are within atan(1/1000) of an edge
    EXPECT_EQ(guard_at(oracle, fig, 1000 * fx - fy, 1000 * fy + fx), expected(fig, it)) << it.dump();
    EXPECT_EQ(guard_at(oracle, fig, 1000 * tx + ty, 1000 * ty - tx), expected(fig, it)) << it.dump();
  }
  EXPECT_EQ(guard_at(oracle, fig, rational(0), rational(0)), expected(fig, fig["origin"]));
}

/// "label@case" of each item in order, the chapter's notation.
std::string outline(const Oracle& oracle, const json& fig) {
  const ConstraintSet& K = oracle.spec().K;
  std::string s;
  for (const auto& it : fig["items"]) {
    const json& a = fig["answers"][it["answer"].get<std::size_t>()];
    std::string m;
    for (const auto& c : a["admissible"]) m += (m.empty() ? "" : "|") + K.label(K.mode(c["mode"].get<std::vector<std::string>>()));
    s += (s.empty() ? "" : " ") + std::string(it["type"] == "ray" ? "ray(" : "cone(") + (m.empty() ? "none" : m) + (a["case"] == "impulsive" ? ",iv)" : ",fa)");
  }
  return s;
}

TEST(Figure, ChapterCornerVelocityConesAreTheHandWorkedOnes) {
  Oracle oracle(load_model(model_path("chapter.json")));
  const json fig = figure(oracle, {{"kind", "velocity"}, {"mode", json::array()}, {"q", {"-1", "1"}}});
  // Walls 1 (A_1 = (0, −1)) and 4 (A_4 = (2, −1)) at (−1, 1), M = I: qd⁻ with ẏ > 0, ẋ > 0 slides on
  // wall 1; between (0, 1) and (−2, 1) (the cone of −A_1ᵀ, −A_4ᵀ) stops; between (−2, 1) and (−1, −2)
  // slides on wall 4; the rest separates (non-impulsive, stays in 0). On ẏ = 0, ẋ > 0 and on 2ẋ = ẏ < 0
  // the scope is one wall, and with u = 0 the force λ = 0 keeps it.
  EXPECT_EQ(outline(oracle, fig), "ray(1,fa) cone(1,iv) ray(14,iv) cone(14,iv) ray(14,iv) cone(4,iv) ray(4,fa) cone(0,fa)");
  EXPECT_EQ(fig["items"][1]["from"], json::array({"1", "0"}));
  EXPECT_EQ(fig["items"][1]["to"], json::array({"0", "1"}));
  EXPECT_EQ(fig["items"][4]["direction"], json::array({"-2", "1"}));
  EXPECT_EQ(fig["items"][6]["direction"], json::array({"-1", "-2"}));
  EXPECT_EQ(fig["domain"], "plane");
  EXPECT_EQ(fig["touching"], json::array({"1", "4"}));
  check_regions(oracle, fig);
}

TEST(Figure, ChapterCornerInputsAtRestShowTheOutletOf44AndWhereItFails) {
  // Mode 1 at rest in the corner of walls 1 and 4: stays in 1 when u pushes into wall 1 and away from
  // wall 4, (40)–(42) lifts off to 0, (38) slides onto 4, (35) stops in 14 (non-empty at qd = 0).
  Oracle oracle(load_model(model_path("chapter.json")));
  const json fig = figure(oracle, {{"kind", "input"}, {"mode", {"1"}}, {"q", {"-1", "1"}}});
  EXPECT_EQ(outline(oracle, fig), "ray(1,fa) cone(1,fa) ray(14,fa) cone(14,fa) ray(14,fa) cone(4,fa) ray(4,fa) cone(0,fa)");
  EXPECT_EQ(fig["apex"], json::array({"0", "0"}));
  check_regions(oracle, fig);
  // On every open cone the outlet (8), (44) is exactly "1 is not admissible". On the ray u = (0, u_y > 0)
  // and at u = 0 they differ (docs/conventions.md §5.4): A_4 q̈ = 0 there, so 1 is not admissible
  // (A_4 q̈ ≻ 0 fails) while nothing trends negative, and (44) says the state stays; the guard goes to 14.
  for (const auto& it : fig["items"]) {
    const json& a = fig["answers"][it["answer"].get<std::size_t>()];
    const bool degenerate = it["type"] == "ray" && it["direction"] == json::array({"0", "1"});
    EXPECT_EQ(a["outlet"].get<bool>(), !a["stays"].get<bool>() && !degenerate) << it.dump();
  }
  const json& apex = fig["answers"][fig["origin"]["answer"].get<std::size_t>()];
  EXPECT_FALSE(apex["stays"].get<bool>());
  EXPECT_FALSE(apex["outlet"].get<bool>());
}

TEST(Figure, EveryCornerAndModeOfTheChapterAgreesWithTheGuard) {
  Oracle oracle(load_model(model_path("chapter.json")));
  const std::pair<const char*, const char*> corners[] = {{"-1", "1"}, {"2", "1"}, {"1", "-1"}, {"-2", "-1"}};
  for (const auto& [x, y] : corners) {
    const json q = json::array({x, y});
    for (const json& mode : {json::array(), json::array({"1"}), json::array({"2"}), json::array({"3"}), json::array({"4"})}) {
      json fig;
      try {
        fig = figure(oracle, {{"kind", "velocity"}, {"mode", mode}, {"q", q}, {"u", {"1", "-3"}}});
      } catch (const Error& e) {  // the mode's wall does not touch at this corner
        EXPECT_EQ(e.code(), "state_not_in_domain") << q.dump() << mode.dump();
        continue;
      }
      EXPECT_EQ(fig["domain"], mode.empty() ? "plane" : "line");
      check_regions(oracle, fig);
      check_regions(oracle, figure(oracle, {{"kind", "input"}, {"mode", mode}, {"q", q}}));
    }
  }
}

TEST(Figure, FrictionGivesTheConeAndGravityMovesTheApex) {
  // floor_friction.json: a point on a floor, μ = 1/2: it sticks for u in the cone |u_x| ≤ −u_y / 2.
  Oracle oracle(load_model(model_path("floor_friction.json")));
  const json fig = figure(oracle, {{"kind", "input"}, {"mode", {"floor", "slide"}}, {"q", {"0", "0"}}});
  check_regions(oracle, fig);
  const std::string labels = outline(oracle, fig);
  EXPECT_EQ(labels, "ray({floor},fa) cone({},fa) ray({floor},fa) cone({floor},fa) ray({floor,slide},fa) cone({floor,slide},fa) "
                    "ray({floor,slide},fa) cone({floor},fa)");
  EXPECT_EQ(fig["items"][4]["direction"], json::array({"-1", "-2"}));
  // The same floor under gravity g = 10 (Y₀ = (0, −10)): the cones' apex is u₀ = (0, 10), where f = 0.
  Oracle heavy(parse_model(R"({"coordinates": ["x", "y"], "parameters": {"g": "10"}, "inputs": ["ux", "uy"],
      "mass_matrix": [["1", "0"], ["0", "1"]], "forces": ["ux", "uy - g"],
      "constraints": [{"name": "floor", "gap": "y"}, {"name": "slide", "tangent_of": "floor", "row": ["1", "0"], "friction": "1/2"}]})",
                           "heavy.json"));
  const json h = figure(heavy, {{"kind", "input"}, {"mode", {"floor", "slide"}}, {"q", {"0", "0"}}});
  EXPECT_EQ(h["apex"], json::array({"0", "10"}));
  EXPECT_EQ(outline(heavy, h), labels);
  check_regions(heavy, h);
}

TEST(Figure, RedundantRowsUnderGravityAndPainleveAgreeWithTheGuard) {
  // vgroove.json: two frictional walls in 2 dimensions (4 rows; the full mode's matrix is singular,
  // its boundaries come from the smaller candidates); painleve.json: several answers on one cone.
  Oracle groove(load_model(model_path("vgroove.json")));
  const json v = figure(groove, {{"kind", "velocity"}, {"mode", json::array()}, {"q", {"0", "0"}}});
  check_regions(groove, v);
  EXPECT_EQ(outline(groove, v).find("cone({L,Lt,R,Rt},iv)") != std::string::npos, true) << outline(groove, v);
  Oracle painleve(load_model(model_path("painleve.json")));
  const json p = figure(painleve, {{"kind", "input"}, {"mode", {"n", "t"}}, {"q", {"0", "0"}}});
  check_regions(painleve, p);
  EXPECT_NE(outline(painleve, p).find("cone(0|n|nt,fa)"), std::string::npos) << outline(painleve, p);  // indeterminate
  check_regions(painleve, figure(painleve, {{"kind", "velocity"}, {"mode", json::array()}, {"q", {"0", "0"}}, {"u", {"-2", "-1"}}}));
}

TEST(Figure, ModelsThatAreNotPlanarPolyhedralAreRefusedSayingWhy) {
  const auto code = [](const std::string& model, const json& request) {
    Oracle oracle(load_model(model_path(model)));
    try {
      figure(oracle, request);
    } catch (const Error& e) {
      return e.code() + ": " + e.what();
    }
    return std::string("no error");
  };
  EXPECT_EQ(code("bar.json", {{"kind", "velocity"}, {"mode", json::array()}, {"q", {"0", "1", "0"}}}).rfind("not_supported: figure: the model has 3 coordinates", 0), 0u);
  EXPECT_EQ(code("bead.json", {{"kind", "velocity"}, {"mode", json::array()}, {"q", {"0", "1"}}}).rfind("not_supported: figure: the model is not polyhedral", 0), 0u);
  EXPECT_EQ(code("chapter.json", {{"kind", "velocity"}, {"mode", {"1"}}, {"q", {"0", "0"}}}).rfind("state_not_in_domain", 0), 0u);
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
  return n;
}

TEST(Figure, SvgHasARegionPerConeTheNormalsAndTheLegend) {
  Oracle oracle(load_model(model_path("chapter.json")));
  const json fig = figure(oracle, {{"kind", "velocity"}, {"mode", json::array()}, {"q", {"-1", "1"}}});
  std::ostringstream out;
  write_figure_svg(out, fig, oracle.spec());
  const std::string svg = out.str();
  EXPECT_EQ(count(svg, "fill-opacity=\"0.28\""), 4u);  // the four cones
  EXPECT_EQ(count(svg, "marker-end=\"url(#arrow)\""), 2u + 1u);  // A_1, A_4 and the legend's arrow
  for (const char* s : {"G_{0,14}", "G_{0,4}", "G_{0,1}", "stays in 0", "(5) with scope {14} by (6)", "(5) with scope {} by (7)", "touching {14}"})
    EXPECT_NE(svg.find(s), std::string::npos) << s;
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(SimulateSvg, ModesForZeroTimeAreMarkedAndTheWholeRegionIsInView) {
  Oracle oracle(load_model(model_path("chapter.json")));
  // Thrown up at wall 1 under u = (0, −1): the impact into 1 stops it (qd⁺ = 0), and at once the force
  // λ_1 = −1 < 0 lifts it off to 0: mode 1 is visited for zero time (a chain).
  const json a = oracle.answer({{"op", "simulate"}, {"scalar", "double"}, {"mode", json::array()}, {"q", {"0", "0"}}, {"qd", {"0", "5"}},
                                {"u", {"0", "-1"}}, {"until", "1"}, {"trajectory", true}});
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  std::ostringstream out;
  write_svg(out, a, oracle.spec());
  const std::string svg = out.str();
  // The region's corners (−2, −1), (1, −1), (2, 1), (−1, 1) are in view though the path is near (0, 0).
  for (const char* tick : {">-2<", ">2<"}) EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  EXPECT_NE(svg.find("stroke=\"#3b3b3b\" stroke-width=\"1.8\""), std::string::npos);  // gap 1 in constraint 1's colour, not mode 0's
  EXPECT_NE(svg.find("stroke=\"#7b3294\" stroke-width=\"1.8\" stroke-dasharray=\"7,3\""), std::string::npos);  // gap 2, dashed
  EXPECT_NE(svg.find("mode 1 for zero time"), std::string::npos);
  EXPECT_NE(svg.find(">1 for zero time at t = 0.2042<"), std::string::npos);  // rounded for display: t = 5 − √23
  EXPECT_EQ(count(svg, "stroke-width=\"1.2\"/>"), 3u + 3u);  // the diamonds: in the plane and both time panels, and in their legends
}

}  // namespace
}  // namespace rbhd::testing
