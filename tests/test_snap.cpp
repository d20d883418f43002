// --snap (issue 24, "A state given in double, asked in a wider scalar"; rbhd/hybrid/snap.hpp,
// docs/protocol.md §4.13): a touching state typed in double is state_not_in_domain in mp50 (its gap
// is the rounding of double's arithmetic); with "snap" it is moved onto the manifold, reported, and answered as double answers it.
#include "rbhd/io/oracle.hpp"
#include "testing.hpp"

#include <memory>

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

std::unique_ptr<Oracle> oracle(const char* model) {
  return std::make_unique<Oracle>(load_model(std::string(RBHD_MODELS) + "/" + model));
}

/// The rocking block at rest on its left corner at θ = 0.1: y = w sin θ + h cos θ computed in
/// double (1.0449208736014398, a JSON number: the double itself), so its gap read in mp50 is the
/// rounding of double's arithmetic, −1.4e-16.
json block_flow(const char* scalar) {
  return json{{"op", "flow"}, {"scalar", scalar}, {"mode", {"L", "Lt"}}, {"q", {0, 1.0449208736014398, 0.1}}, {"qd", {0, 0, 0}}};
}

double number(const json& x) { return x.is_string() ? std::stod(x.get<std::string>()) : x.get<double>(); }

TEST(Snap, ATouchingStateTypedInDoubleIsStateNotInDomainInMp50WithoutSnap) {
  const auto o = oracle("rocking_block.json");
  const json a = o->answer(block_flow("mp50"));
  ASSERT_FALSE(a["ok"].get<bool>());
  EXPECT_EQ(a["error"]["code"], "state_not_in_domain");
  EXPECT_NE(a["error"]["message"].get<std::string>().find("a_L = -1.42"), std::string::npos) << a["error"]["message"];
}

TEST(Snap, ATouchingStateTypedInDoubleIsAnsweredInMp50WithSnapAsInDouble) {
  const auto o = oracle("rocking_block.json");
  json r = block_flow("mp50");
  r["snap"] = true;
  const json a = o->answer(r);
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  ASSERT_TRUE(a.contains("snapped"));
  const json& s = a["snapped"];
  // The move: within the default distance 8·2⁻⁵² of each component, and not nothing.
  const double moved = number(s["distance"]);
  EXPECT_GT(moved, 0);
  EXPECT_LE(moved, 8 * 0x1p-52);
  EXPECT_NEAR(number(s["q"][1]), 1.0449208736014398, 1e-15);
  EXPECT_NEAR(number(s["q"][2]), 0.1, 1e-15);
  // On the manifold in mp50: the domain of {L, Lt} at the snapped state holds without snapping again.
  const json d = o->answer(json{{"op", "domain"}, {"scalar", "mp50"}, {"mode", {"L", "Lt"}}, {"q", s["q"]}, {"qd", s["qd"]}});
  EXPECT_EQ(d["in_domain"], true) << d.dump();
  // The same answer as double's, to double precision.
  const json b = o->answer(block_flow("double"));
  ASSERT_TRUE(b["ok"].get<bool>()) << b.dump();
  EXPECT_FALSE(b.contains("snapped"));
  for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR(number(a["qdd"][j]), number(b["qdd"][j]), 1e-13) << j;
  EXPECT_NEAR(number(a["lambda"]["L"]), number(b["lambda"]["L"]), 1e-13);
  EXPECT_NEAR(number(a["lambda"]["Lt"]), number(b["lambda"]["Lt"]), 1e-13);
}

TEST(Snap, AStateFartherThanTheDistanceStaysStateNotInDomain) {
  const auto o = oracle("rocking_block.json");
  json r = block_flow("mp50");
  r["q"][1] = 1.0449208736014398 - 1e-3;  // 1e-3 into the floor
  r["snap"] = true;
  const json a = o->answer(r);
  ASSERT_FALSE(a["ok"].get<bool>()) << a.dump();
  EXPECT_EQ(a["error"]["code"], "state_not_in_domain");
  EXPECT_NE(a["error"]["message"].get<std::string>().find("a_L = -0.00100000"), std::string::npos) << a["error"]["message"];
  // A wider distance reaches it.
  r["snap_distance"] = "1e-2";
  EXPECT_TRUE(o->answer(r)["ok"].get<bool>());
}

// The bar tilted by θ = 0.3 with its left end on the floor, falling: y = l sin θ computed in double
// (0.14776010333066977). Double reads the end as touching and the guard as an impact; mp50 reads the
// rounding of sin as a gap of ±1e-17 and, without the snap, no impact. With it, the impact as double.
TEST(Snap, TheBarsEndOnTheFloorInMp50IsTheImpactDoubleSees) {
  const auto o = oracle("bar.json");
  json r{{"op", "guard"}, {"mode", json::array()}, {"q", {0, 0.14776010333066977, 0.3}}, {"qd", {0, -1, 0}}};
  r["scalar"] = "double";
  const json b = o->answer(r);
  ASSERT_TRUE(b["ok"].get<bool>()) << b.dump();
  ASSERT_EQ(b["case"], "impulsive");
  r["scalar"] = "mp50";
  const json unsnapped = o->answer(r);
  EXPECT_TRUE(!unsnapped["ok"].get<bool>() || unsnapped["case"] != "impulsive") << unsnapped.dump();
  r["snap"] = true;
  const json a = o->answer(r);
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  ASSERT_TRUE(a.contains("snapped"));
  EXPECT_EQ(a["case"], b["case"]);
  EXPECT_EQ(a["scope"], b["scope"]);
  ASSERT_EQ(a["admissible"].size(), b["admissible"].size());
  for (std::size_t i = 0; i < a["admissible"].size(); ++i) {
    EXPECT_EQ(a["admissible"][i]["mode"], b["admissible"][i]["mode"]);
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_NEAR(number(a["admissible"][i]["qd_plus"][j]), number(b["admissible"][i]["qd_plus"][j]), 1e-13);
  }
}

// The chapter's point on wall 2 (−2x + y + 3 = 0) at x = 4/3 typed in double: its gap in rational is
// −1e-16. The snap gives an exact state on the wall, in one linear solve.
TEST(Snap, TheChapterInRationalSnapsToAnExactStateOnTheWall) {
  const auto o = oracle("chapter.json");
  json r{{"op", "flow"}, {"scalar", "rational"}, {"mode", {"2"}}, {"q", {1.3333333333333333, -0.3333333333333335}}, {"qd", {1, 2}}};
  const json before = o->answer(r);
  EXPECT_EQ(before["error"]["code"], "state_not_in_domain") << before.dump();
  r["snap"] = true;
  const json a = o->answer(r);
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  const Vec<rational> q = vec<rational>({a["snapped"]["q"][0].get<std::string>().c_str(), a["snapped"]["q"][1].get<std::string>().c_str()});
  EXPECT_EQ(rational(-2 * q[0] + q[1] + 3), rational(0));  // exactly on wall 2
  EXPECT_EQ(a["snapped"]["qd"], json({"1", "2"}));          // A_2 qd = 0 already: qd stays
  EXPECT_EQ(a["qdd"], json({"0", "0"}));
}

// A nonlinear gap in rational cannot be snapped exactly: refused, saying so.
TEST(Snap, ANonlinearGapInRationalIsRefused) {
  const auto o = oracle("bead.json");
  const json a = o->answer(json{{"op", "guard"}, {"scalar", "rational"}, {"mode", {"circle"}}, {"q", {0.6000000000000001, 0.8}},
                                {"qd", {0.8, -0.6}}, {"snap", true}});
  ASSERT_FALSE(a["ok"].get<bool>());
  EXPECT_EQ(a["error"]["code"], "not_exact");
  EXPECT_NE(a["error"]["message"].get<std::string>().find("snap: one linear step leaves a_circle"), std::string::npos) << a["error"]["message"];
}

TEST(Snap, TheFieldsAreCheckedAndTheFastWayAnswersAsTheGeneral) {
  const auto o = oracle("rocking_block.json");
  json r = block_flow("mp50");
  r["snap_distance"] = "1e-10";
  EXPECT_EQ(o->answer(r)["error"]["code"], "usage");  // without "snap": it would be ignored
  r["snap"] = true;
  r["snap_distance"] = "-1";
  EXPECT_EQ(o->answer(r)["error"]["code"], "usage");
  r.erase("snap_distance");
  for (const char* op : {"domain", "flow", "guard"}) {
    r["op"] = op;
    std::string text;
    o->answer_text(r.dump(), text);
    EXPECT_EQ(text, json_text(o->answer(r))) << op;
    EXPECT_TRUE(json::parse(text).contains("snapped")) << op << ": " << text;
  }
}

TEST(Snap, SimulateStartsFromTheSnappedState) {
  const auto o = oracle("rocking_block.json");
  json r = block_flow("mp50");
  r["op"] = "simulate";
  r["until"] = "0.01";
  EXPECT_EQ(o->answer(r)["error"]["code"], "state_not_in_domain");
  r["snap"] = true;
  const json a = o->answer(r);
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump().substr(0, 400);
  EXPECT_EQ(a["status"], "reached_time");
  EXPECT_TRUE(a.contains("snapped"));
}

}  // namespace
}  // namespace rbhd::testing
