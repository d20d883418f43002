// A guard asked in double whose linear programs grew past coarse_growth is asked again in mp50 and
// says so (docs/protocol.md §4.14): the point at the apex of three walls with friction near zero,
// where double alone answered "no admissible mode"; the same apex off the origin, where mp50 cannot
// take the state, is the error undecided; and seeded random apexes, asked in double as a user does,
// answer as rational does or refuse.
#include "testing.hpp"

#include "rbhd/io/model_file.hpp"
#include "rbhd/io/oracle.hpp"

#include <cmath>
#include <random>
#include <sstream>

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

struct Wall {
  double angle, mu;
};

std::string decimal(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// A point mass (M = I) at the apex of walls through (x0, 0), wall w with normal (sin, cos) of its
/// angle and a tangential row of friction μ_w.
std::string apex(const std::vector<Wall>& walls, const std::string& x0 = "0") {
  std::string c;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const std::string s = decimal(std::sin(walls[w].angle)), k = decimal(std::cos(walls[w].angle)), n = "w" + std::to_string(w);
    c += std::string(w ? "," : "") + R"({"name": ")" + n + R"(", "gap": ")" + s + "*(x - (" + x0 + ")) + " + k + R"(*y"},)" +
         R"({"name": ")" + n + R"(t", "tangent_of": ")" + n + R"(", "row": [")" + k + R"(", "-)" + s + R"("], "friction": ")" +
         decimal(walls[w].mu) + R"("})";
  }
  return R"({"name": "apex", "coordinates": ["x", "y"], "mass_matrix": [["1", "0"], ["0", "1"]], "constraints": [)" + c + "]}";
}

json guard_request(const json& q, const json& qd, const std::string& scalar) {
  return json{{"op", "guard"}, {"mode", json::array()}, {"q", q}, {"qd", qd}, {"scalar", scalar}};
}

/// The modes and slips of an answer, in order.
json decisions(const json& a) {
  json d = json::array();
  for (const auto& c : a["admissible"]) d.push_back({c["mode"], c["slip"]});
  return d;
}

// The walls of the counterexample (a random search over apexes): growth 1.8e12, double alone found
// no admissible mode; rational answers {w2} sliding with slip −1.
const std::vector<Wall> found = {{std::atan2(0.45334121906826169, 0.89133705134124341), 1e-12},
                                 {std::atan2(0.12305385171399301, 0.99239999474926976), 1e-10},
                                 {std::atan2(0.85195227341894308, 0.5236194456055796), 1e-12}};
const json qd_found = json::array({-0.72839526518111031, -0.1524261928886752});

TEST(Escalation, ACoarseDoubleGuardIsAskedAgainInMp50) {
  Oracle oracle(parse_model(apex(found), "apex.json"));
  const json d = oracle.answer(guard_request({0, 0}, qd_found, "double"));
  const json r = oracle.answer(guard_request({0, 0}, qd_found, "rational"));
  ASSERT_TRUE(d["ok"].get<bool>()) << d.dump();
  ASSERT_TRUE(r["ok"].get<bool>()) << r.dump();
  EXPECT_EQ(d.value("escalated", ""), "mp50");
  EXPECT_FALSE(r.contains("escalated"));
  ASSERT_EQ(decisions(d), decisions(r)) << d.dump() << "\n" << r.dump();
  ASSERT_FALSE(d["admissible"].empty());
  for (std::size_t j = 0; j < 2; ++j) {  // qd⁺ in double: the rational one rounded
    const double exact = static_cast<double>(rational(r["admissible"][0]["qd_plus"][j].get<std::string>()));
    EXPECT_NEAR(d["admissible"][0]["qd_plus"][j].get<double>(), exact, 1e-15);
  }
}

TEST(Escalation, AnOrdinaryGuardIsNotEscalated) {
  Oracle oracle(load_model(std::string(RBHD_MODELS) + "/chapter.json"));
  const json a = oracle.answer(json{{"op", "guard"}, {"mode", {"1"}}, {"q", {-1, 1}}, {"qd", {-5, 0}}, {"scalar", "double"}});
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_FALSE(a.contains("escalated"));
}

TEST(Escalation, WhereMp50CannotTakeTheStateItIsUndecided) {
  // The same walls through (−1, 0), at a q one ulp left of it: touching in double, and in mp50 a
  // penetration that the snap cannot remove (three walls at one point of the plane).
  Oracle oracle(parse_model(apex(found, "-1"), "apex.json"));
  const json a = oracle.answer(guard_request({-1.0000000000000002, 0}, qd_found, "double"));
  ASSERT_FALSE(a["ok"].get<bool>()) << a.dump();
  EXPECT_EQ(a["error"]["code"], "undecided");
  EXPECT_NE(a["error"]["message"].get<std::string>().find("grew by"), std::string::npos) << a.dump();
}

TEST(Escalation, RandomApexesAnswerAsRationalOrRefuse) {
  // Three walls through the origin, some nearly parallel, friction from 1 down to 1e-12, a random
  // velocity into them: the double answer (escalated or not) is rational's, or the error undecided.
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-12, 0);
  int escalated = 0, refused = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Wall> walls;
    for (int w = 0; w < 3; ++w)
      walls.push_back({1.5 * unit(rng) + (w % 2 ? std::pow(10.0, exponent(rng)) : 0.0), std::pow(10.0, exponent(rng))});
    const json qd = json::array({decimal(unit(rng)), decimal(unit(rng))});
    Oracle oracle(parse_model(apex(walls), "apex.json"));
    const json d = oracle.answer(guard_request({0, 0}, qd, "double"));
    const json r = oracle.answer(guard_request({0, 0}, qd, "rational"));
    if (!d["ok"].get<bool>() && d["error"]["code"] == "undecided") {
      ++refused;
      continue;
    }
    ASSERT_EQ(d["ok"], r["ok"]) << "trial " << trial << ": " << d.dump() << "\n" << r.dump();
    if (!r["ok"].get<bool>()) continue;  // the velocity does not enter the walls' domain
    escalated += d.contains("escalated");
    EXPECT_EQ(decisions(d), decisions(r)) << "trial " << trial << ": " << d.dump() << "\n" << r.dump();
  }
  EXPECT_GT(escalated, 0);
  RecordProperty("escalated", escalated);
  RecordProperty("refused", refused);
}

}  // namespace
}  // namespace rbhd::testing
