// The drawing section of a model file (docs/model-format.md §14): its errors, the shipped drawings,
// and the strobe of the bodies in the SVG of a simulation (src/svg_bodies.cpp).
#include "model_files.hpp"
#include "testing.hpp"

#include "rbhd/io/oracle.hpp"
#include "rbhd/io/plot.hpp"

#include <sstream>

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(Drawing, BadFieldsGiveCodedErrorsNamingThem) {
  const auto code = [](const std::string& drawing) {
    try {
      parse_model(R"({"coordinates":["x","y"],"parameters":{"l":"1"},"mass_matrix":[["1","0"],["0","1"]],
                      "constraints":[{"name":"a","gap":"y"}],"drawing":)" + drawing + "}", "m.json");
    } catch (const Error& e) {
      return e.code() + ": " + e.what();
    }
    return std::string("no error");
  };
  EXPECT_EQ(code(R"({"points":[["x","y"]],"segments":[[["0","0"],["x","y + l"]]],"polygons":[[["0","0"],["1","0"],["x","y"]]]})"), "no error");
  EXPECT_EQ(code(R"({"points":[["x","y +"]]})"), "parse_error: m.json: drawing.points[0][1]: expected a number, a name or '(' at position 4 in 'y +'");
  EXPECT_EQ(code(R"({"points":[["x","z"]]})").rfind("unknown_name: m.json: drawing.points[0][1]: unknown name 'z'", 0), 0u);
  EXPECT_EQ(code(R"({"points":[["x","y","0"]]})"), "dimension_mismatch: m.json: drawing.points[0]: must have 2 entries");
  EXPECT_EQ(code(R"({"segments":[[["0","0"],["x","y"],["1","1"]]]})"),
            "dimension_mismatch: m.json: drawing.segments[0]: a segment has 2 vertices [[x, y], [x, y]]");
  EXPECT_EQ(code(R"({"segments":[[["0","0"],["x"]]]})"), "dimension_mismatch: m.json: drawing.segments[0][1]: must have 2 entries");
  EXPECT_EQ(code(R"({"polygons":[[["0","0"],["x","y"]]]})"),
            "dimension_mismatch: m.json: drawing.polygons[0]: a polygon has at least 3 vertices [[x, y], …]");
  EXPECT_EQ(code(R"({"circles":[]})"), "model_invalid: m.json: drawing.circles: unknown field");
  EXPECT_EQ(code(R"({"points":{}})"), "model_invalid: m.json: drawing.points: must be an array");
  EXPECT_EQ(code(R"(["x","y"])").rfind("model_invalid: m.json: drawing: must be an object", 0), 0u);
  EXPECT_EQ(code(R"({"points":[["x_dot","y"]]})"), "model_invalid: m.json: drawing.points[0][0]: may depend only on the coordinates and parameters");
}

TEST(Drawing, ShippedModelsHaveTheirBodies) {
  struct Expected {
    const char* file;
    std::size_t points, segments, polygons;
  };
  for (const auto& e : {Expected{"bar.json", 1, 1, 1}, Expected{"rocking_block.json", 1, 0, 2}, Expected{"two_link_arm.json", 3, 2, 1},
                        Expected{"pendulum_wall.json", 2, 1, 1}}) {
    const ModelSpec spec = load_model(model_path(e.file));
    EXPECT_EQ(spec.drawing.points.size(), e.points) << e.file;
    EXPECT_EQ(spec.drawing.segments.size(), e.segments) << e.file;
    EXPECT_EQ(spec.drawing.polygons.size(), e.polygons) << e.file;
  }
  EXPECT_TRUE(load_model(model_path("ball.json")).drawing.empty());
}

// The rocking block from rest on its left corner for 1 s (impacts at t = 0.286 onto R, 0.655 back
// onto L, 0.905 onto R): the block at 12 instants, in both modes' colours, over the floor drawn once.
TEST(Drawing, TheSvgOfASimulationHasTheStrobe) {
  Oracle o(load_model(model_path("rocking_block.json")));
  const json a = o.answer_line(R"({"op":"simulate","mode":["L","Lt"],"q":[0,"1.0449208736014398","1/10"],"qd":[0,0,0],"until":1,"trajectory":true})");
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  ASSERT_EQ(a["events"].size(), 3u);
  std::ostringstream out;
  write_svg(out, a, o.spec());
  const std::string s = out.str();
  EXPECT_NE(s.find("bodies drawn at 12 instants, coloured by mode"), std::string::npos);
  EXPECT_EQ(count(s, "<polygon"), 12u + 1u);  // the block at each instant, the floor once
  EXPECT_EQ(count(s, "<circle cx"), 12u);     // its centre at each instant (the plane is absent: n = 3)
  EXPECT_NE(s.find("mode {L,Lt}"), std::string::npos);
  EXPECT_NE(s.find("mode {R,Rt}"), std::string::npos);
  EXPECT_NE(s.find(">scenery<"), std::string::npos);
  EXPECT_NE(s.find("gaps a_k(q(t))"), std::string::npos);  // the time plots follow

  // A model without a drawing has no strobe.
  Oracle ball(load_model(model_path("ball.json")));
  const json b = ball.answer_line(R"({"op":"simulate","mode":[],"q":[0,1],"qd":[0,0],"until":1,"trajectory":true})");
  std::ostringstream plain;
  write_svg(plain, b, ball.spec());
  EXPECT_EQ(plain.str().find("bodies"), std::string::npos);
}

}  // namespace
}  // namespace rbhd::testing
