// rbhd compare (rbhd/compare/compare.hpp, docs/protocol.md §4 compare): rbhd's own trajectories agree
// at rounding level; doctored ball drops (an elastic bounce, a missed impact, a penetrating rest, a
// late impact, a pulling contact force) are each named; bad candidates get coded errors naming the row
// and the column; the CSV reader follows RFC 4180.
#include "model_files.hpp"

#include "rbhd/compare/candidate.hpp"
#include "rbhd/io/oracle.hpp"
#include "rbhd/io/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace rbhd::testing {
namespace {

using json = nlohmann::json;
constexpr double g = 9.81;
const double T = std::sqrt(2 / g);  // the ball from y = 1 lands at T

/// rbhd simulate's --csv of an execution, written to a file; returns its path.
std::string own_csv(Oracle& o, const json& request, const std::string& name) {
  json r = request;
  r["op"] = "simulate", r["trajectory"] = true;
  const json a = o.answer(r);
  EXPECT_TRUE(a["ok"].get<bool>()) << a.dump();
  const std::string path = ::testing::TempDir() + "rbhd_compare_" + name + ".csv";
  std::ofstream f(path);
  write_csv(f, a, o.spec());
  return path;
}

json compare_csv(Oracle& o, const std::string& path, json extra = json::object()) {
  extra["op"] = "compare", extra["csv"] = path;
  return o.answer(extra);
}

struct OwnCase {
  const char* model;
  const char* request;
};

// The candidate is rbhd's own CSV (17 digits, the rows at each event written twice: before and after).
TEST(Compare, OwnCsvAgreesAtRoundingLevel) {
  for (const OwnCase& c : {OwnCase{"ball.json", R"({"mode":[],"q":[0,1],"qd":[1,0],"until":1})"},
                           OwnCase{"bar.json", R"({"mode":[],"q":[0,1,0.3],"qd":[0,0,0],"until":1})"},
                           OwnCase{"chapter.json", R"({"mode":[],"q":[0,0],"qd":[0.5,-2],"u":[0,1],"until":5})"},
                           OwnCase{"disk.json", R"({"mode":["floor"],"q":[0,0.5,0],"qd":[3,0,0],"until":1})"},
                           OwnCase{"pendulum_wall.json", R"({"mode":[],"q":[-0.8],"qd":[0],"until":2})"},
                           // each row of the pyramid sticks on its own; the row before the first jump already reads stuck
                           OwnCase{"block_3d.json", R"({"mode":["floor"],"q":[0,0,0],"qd":[2,0,-1],"until":1})"}}) {
    SCOPED_TRACE(c.model);
    Oracle o(load_model(model_path(c.model)));
    json req = json::parse(c.request);
    json a = compare_csv(o, own_csv(o, req, c.model), req.contains("u") ? json{{"u", req["u"]}} : json::object());
    ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
    EXPECT_EQ(a["verdict"], "agrees") << a["differences"].dump();
    EXPECT_LT(a["max_state_error"]["total"]["relative"].get<double>(), 1e-12);
    EXPECT_FALSE(a["events"].empty());
    for (const auto& e : a["events"]) {
      ASSERT_FALSE(e["missing"].get<bool>()) << e.dump();
      EXPECT_LT(std::abs(e["dt"].get<double>()), 1e-12) << e.dump();
    }
    EXPECT_TRUE(a["extra_events"].empty()) << a["extra_events"].dump();
    EXPECT_TRUE(a["reset_violations"].empty()) << a["reset_violations"].dump();
    EXPECT_TRUE(a["force_violations"].empty()) << a["force_violations"].dump();
  }
}

// The rocking block's impacts accumulate at t∞ (Zeno): its CSV has no row between the last impact
// and the limit (the execution jumps from the last impact to t∞), so that impact and the limit are one
// change of its contact set, {L,Lt} → {L,Lt,R,Rt}. compare matches that one event to both reference
// events, marked unresolved, instead of two missing and one extra; every other impact is matched exactly.
// Each impact is at θ = 0, where the other corner's gap is 0 too, separating: R joins at the limit, not at
// the 12th impact's row, where its gap reads +0.0 (−8.9e-16 before the compensated stepper of
// 2026-12-19); read as a join there, the limit merged into the 12th impact (src/compare/events.cpp skips
// such rows).
TEST(Compare, ImpactsCloserThanTheRowsAreOneUnresolvedEvent) {
  Oracle o(load_model(model_path("rocking_block.json")));
  const json req = {{"mode", {"L", "Lt"}}, {"q", {0, 0.5 * std::sin(0.1) + std::cos(0.1), 0.1}}, {"qd", {0, 0, 0}}, {"until", 3},
                    {"zeno", "continue"}};
  const json a = compare_csv(o, own_csv(o, req, "rocking_block"));
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_EQ(a["verdict"], "agrees") << a["differences"].dump();
  ASSERT_EQ(a["events"].size(), 14u);
  EXPECT_TRUE(a["extra_events"].empty()) << a["extra_events"].dump();
  for (std::size_t i = 0; i < 14; ++i) {
    const json& e = a["events"][i];
    EXPECT_FALSE(e["missing"].get<bool>()) << e.dump();
    EXPECT_EQ(e["unresolved"].get<bool>(), i >= 12) << e.dump();
    if (i < 12) {
      EXPECT_EQ(e["dt"].get<double>(), 0) << e.dump();
    }
  }
  EXPECT_EQ(a["events"][13]["cause"], "zeno_limit");
  EXPECT_EQ(a["events"][12]["t_candidate"], a["events"][13]["t_candidate"]);
  EXPECT_EQ(a["impacts_checked"], 12u);  // not at the unresolved event: its next row is the limit, not the impact's qd⁺
  EXPECT_TRUE(a["reset_violations"].empty()) << a["reset_violations"].dump();
}

/// The CSV at `path` without its j and mode columns (a candidate whose contact sets compare infers), written
/// next to it; returns its path.
std::string without_modes(const std::string& path) {
  std::ifstream in(path);
  const auto records = read_csv_records(in, path);
  const std::string out = path + ".inferred.csv";
  std::ofstream f(out);
  for (const auto& r : records) {
    std::string line;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (records.front()[i] != "j" && records.front()[i] != "mode") line += (line.empty() ? "" : ",") + csv_field(r[i]);
    f << line << "\n";
  }
  return out;
}

// The cube's stick-to-slip 0.002 before its next impact starts slipping from zero velocity. Its own CSV
// gives the change in its mode column. Without it, the rows read it once the slip exceeds vel_tol: the
// default (tol (1 + Σ|A_ki qd_i|), 3e-9 here, whatever the spacing) sees it; 1.2e-3 (gap_tol over the median
// row spacing, the default before) does not — one candidate event for two.
TEST(Compare, AStickToSlipIsSeenWhenItsSlipExceedsVelTol) {
  Oracle o(load_model(model_path("cube_edge_3d.json")));
  const json req = json::parse(R"({"mode":[],"q":[0,0.5,0,0.7],"qd":[1,0,0.5,0],"until":0.6})");
  const std::string path = own_csv(o, req, "cube_edge_3d");
  for (const std::string& p : {path, without_modes(path)}) {
    SCOPED_TRACE(p);
    json a = compare_csv(o, p);
    ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
    EXPECT_EQ(a["start"]["contact_sets"], p == path ? "candidate" : "inferred");
    EXPECT_EQ(a["verdict"], "agrees") << a["differences"].dump();
    EXPECT_LT(a["tolerances"]["vel_tol"].get<double>(), 1e-8);
    ASSERT_EQ(a["events"].size(), 5u);
    EXPECT_EQ(a["events"][1]["cause"], "stick_to_slip");
    EXPECT_FALSE(a["events"][1]["missing"].get<bool>());
  }
  const json a = compare_csv(o, without_modes(path), json{{"vel_tol", 1.2e-3}});
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_TRUE(a["events"][1]["missing"].get<bool>()) << a["events"].dump();
  ASSERT_EQ(a["extra_events"].size(), 1u) << a["extra_events"].dump();
}

// The default vel_tol is the same at any row spacing: the disk's run written every 0.1 and every 1e-3.
TEST(Compare, TheDefaultVelTolDoesNotDependOnTheRowSpacing) {
  Oracle o(load_model(model_path("disk.json")));
  json req = json::parse(R"({"mode":["floor"],"q":[0,0.5,0],"qd":[3,0,0],"until":1})");
  std::vector<double> tol;
  for (double h : {0.1, 1e-3}) {
    req["output_step"] = h;
    const json a = compare_csv(o, without_modes(own_csv(o, req, "disk_" + std::to_string(h))));
    ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
    EXPECT_EQ(a["verdict"], "agrees") << h << ": " << a["differences"].dump();
    tol.push_back(a["tolerances"]["vel_tol"].get<double>());
  }
  EXPECT_NEAR(tol[0], tol[1], 1e-3 * tol[1]);
}

// A mode column that names a constraint the model does not have, or a tangential row without its normal,
// is an error naming the row.
TEST(Compare, AModeColumnTheModelDoesNotHaveIsAnErrorNamingTheRow) {
  Oracle o(load_model(model_path("box.json")));
  const std::string path = ::testing::TempDir() + "rbhd_compare_bad_mode.csv";
  const auto error = [&](const std::string& second) {
    std::ofstream(path) << "t,j,mode,q_x,q_y,q_theta,qd_x,qd_y,qd_theta\n0,0,{},0,1,0,0,0,0\n" << second << "\n";
    const json a = compare_csv(o, path);
    EXPECT_FALSE(a["ok"].get<bool>()) << a.dump();
    return a["error"];
  };
  json e = error("0.1,0,\"{BL,XY}\",0,0.95,0,0,-1,0");
  EXPECT_EQ(e["code"], "unknown_constraint");
  EXPECT_NE(e["message"].get<std::string>().find("row 2 (line 3), column 'mode'"), std::string::npos) << e;
  EXPECT_NE(e["message"].get<std::string>().find("'XY'"), std::string::npos) << e;
  e = error("0.1,0,{BLt},0,0.95,0,0,-1,0");
  EXPECT_EQ(e["code"], "not_a_mode");
  EXPECT_NE(e["message"].get<std::string>().find("row 2 (line 3), column 'mode'"), std::string::npos) << e;
  e = error("0.1,x,{},0,0.95,0,0,-1,0");
  EXPECT_EQ(e["code"], "not_a_number");
  EXPECT_NE(e["message"].get<std::string>().find("row 2 (line 3), column 'j'"), std::string::npos) << e;
}

// The box's modes are written "BL,BLt": the CSV's mode field is quoted (RFC 4180) and reads back.
TEST(Compare, OwnCsvWithCommasInTheModeReadsBack) {
  Oracle o(load_model(model_path("box.json")));
  const std::string path = own_csv(o, json::parse(R"({"mode":[],"q":[0,0.3,0.2],"qd":[0,0,0],"until":1})"), "box");
  std::ifstream in(path);
  const auto records = read_csv_records(in, path);
  ASSERT_GT(records.size(), 2u);
  for (const auto& r : records) ASSERT_EQ(r.size(), records.front().size());
  json a = compare_csv(o, path);
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_EQ(a["verdict"], "agrees") << a["differences"].dump();
}

/// A ball drop from (0, 1) at rest sampled every dt, with the rows at the impact before and after.
/// `after(t)` gives (y, ẏ) from T on.
json drop_rows(double dt, double until, const std::function<std::pair<double, double>(double)>& after, double t_impact = T,
               double gravity = g) {
  json rows = json::array();
  for (int k = 0;; ++k) {
    const double t = k * dt;
    if (t > until) break;
    if (t < t_impact) rows.push_back({t, 0, 1 - gravity * t * t / 2, 0, -gravity * t});
    if (t < t_impact && (k + 1) * dt >= t_impact) {
      rows.push_back({t_impact, 0, 0, 0, -gravity * t_impact});
      const auto [y, v] = after(t_impact);
      rows.push_back({t_impact, 0, y, 0, v});
    }
    if (t > t_impact) {
      const auto [y, v] = after(t);
      rows.push_back({t, 0, y, 0, v});
    }
  }
  return rows;
}

json compare_rows(const json& rows, json extra = json::object()) {
  Oracle o(load_model(model_path("ball.json")));
  extra["op"] = "compare", extra["rows"] = rows;
  const json a = o.answer(extra);
  EXPECT_TRUE(a["ok"].get<bool>()) << a.dump();
  return a;
}

bool mentions(const json& a, const std::string& words) {
  for (const auto& d : a["differences"])
    if (d.get<std::string>().find(words) != std::string::npos) return true;
  return false;
}

TEST(Compare, TheClosedFormDropAgrees) {
  const json a = compare_rows(drop_rows(0.01, 1, [](double) { return std::pair{0.0, 0.0}; }));
  EXPECT_EQ(a["verdict"], "agrees") << a["differences"].dump();
  ASSERT_EQ(a["events"].size(), 1u);
  EXPECT_NEAR(a["events"][0]["t_candidate"].get<double>(), T, 1e-12);
  EXPECT_EQ(a["impacts_checked"], 1u);
}

TEST(Compare, AnElasticBounceIsAResetViolation) {
  const double v = g * T;
  const json a = compare_rows(drop_rows(0.01, 1, [v](double t) {
    const double s = t - T;
    return std::pair{v * s - g * s * s / 2, v - g * s};
  }));
  EXPECT_EQ(a["verdict"], "differs");
  ASSERT_FALSE(a["reset_violations"].empty()) << a.dump();
  const json& r = a["reset_violations"][0];
  EXPECT_NEAR(r["t"].get<double>(), T, 1e-9);
  EXPECT_NEAR(r["expected_qd_plus"][1].get<double>(), 0, 1e-9);
  EXPECT_NEAR(r["candidate_qd_plus"][1].get<double>(), v, 1e-9);
  EXPECT_TRUE(a["events"][0]["missing"].get<bool>());
  ASSERT_FALSE(a["extra_events"].empty());
  EXPECT_TRUE(a["extra_events"][0]["bounce"].get<bool>());
  EXPECT_TRUE(mentions(a, "plastic reset (9)"));
}

TEST(Compare, AMissedImpactIsMissingAndPenetrates) {
  json rows = json::array();
  for (int k = 0; k <= 100; ++k) rows.push_back({k * 0.01, 0, 1 - g * k * k * 1e-4 / 2, 0, -g * k * 0.01});
  const json a = compare_rows(rows);
  EXPECT_EQ(a["verdict"], "differs");
  ASSERT_EQ(a["events"].size(), 1u);
  EXPECT_TRUE(a["events"][0]["missing"].get<bool>());
  EXPECT_NEAR(a["max_penetration"]["depth"].get<double>(), g / 2 - 1, 1e-12);
  EXPECT_EQ(a["max_penetration"]["constraint"], "ground");
  EXPECT_TRUE(a["difference"].get<std::string>().find("missing") != std::string::npos) << a["difference"];
  EXPECT_TRUE(mentions(a, "penetrates 'ground'"));
}

TEST(Compare, APenetratingRestIsNamed) {
  const json a = compare_rows(drop_rows(0.01, 1, [](double) { return std::pair{-0.01, 0.0}; }));
  EXPECT_EQ(a["verdict"], "differs");
  EXPECT_NEAR(a["max_penetration"]["depth"].get<double>(), 0.01, 1e-15);
  EXPECT_TRUE(mentions(a, "penetrates 'ground' by 0.01")) << a["differences"].dump();
}

TEST(Compare, ALateImpactIsNamedWithItsOffset) {
  const double late = 0.02, t1 = T + late, g1 = 2 / (t1 * t1);  // a weaker gravity lands 0.02 later
  const json a = compare_rows(drop_rows(0.01, 1, [](double) { return std::pair{0.0, 0.0}; }, t1, g1));
  EXPECT_EQ(a["verdict"], "differs");
  ASSERT_EQ(a["events"].size(), 1u);
  EXPECT_NEAR(a["events"][0]["dt"].get<double>(), late, 1e-12);
  EXPECT_TRUE(mentions(a, "late in the candidate"));
}

TEST(Compare, ForcesThatPullAreNamed) {
  json rows = drop_rows(0.01, 1, [](double) { return std::pair{0.0, 0.0}; });
  for (auto& r : rows) r.push_back(r[0].get<double>() > T ? json(-1.0) : json());
  const json a = compare_rows(rows, json{{"columns", {"t", "q_x", "q_y", "qd_x", "qd_y", "lambda_ground"}}});
  ASSERT_FALSE(a["force_violations"].empty());
  EXPECT_EQ(a["force_violations"][0]["kind"], "negative_normal_force");
  EXPECT_EQ(a["force_violations"][0]["constraint"], "ground");
}

json error_of(const std::string& csv) {
  const std::string path = ::testing::TempDir() + "rbhd_compare_bad.csv";
  std::ofstream(path) << csv;
  Oracle o(load_model(model_path("ball.json")));
  const json a = compare_csv(o, path);
  EXPECT_FALSE(a["ok"].get<bool>()) << csv;
  return a["error"];
}

TEST(Compare, BadCandidatesGetCodedErrorsNamingRowAndColumn) {
  json e = error_of("t,q_x,q_y,qd_x\n0,0,1,0\n0.1,0,0.9,0\n");
  EXPECT_EQ(e["code"], "dimension_mismatch");
  EXPECT_NE(e["message"].get<std::string>().find("no column 'qd_y'"), std::string::npos) << e;
  e = error_of("t,q_x,q_y,qd_x,qd_y\n0,0,1,0,0\n0.2,0,0.9,0,-1\n0.1,0,0.8,0,-2\n");
  EXPECT_EQ(e["code"], "parse_error");
  EXPECT_NE(e["message"].get<std::string>().find("row 3 (line 4), column 't'"), std::string::npos) << e;
  e = error_of("t,q_x,q_y,qd_x,qd_y\n0,0,1,0,0\n0.1,0,0.9,0\n");
  EXPECT_EQ(e["code"], "dimension_mismatch");
  EXPECT_NE(e["message"].get<std::string>().find("row 2 (line 3) has 4 fields"), std::string::npos) << e;
  e = error_of("t,q_x,q_y,qd_x,qd_y\n0,0,1,0,0\n0.1,0,nan,0,-1\n");
  EXPECT_EQ(e["code"], "not_a_number");
  EXPECT_NE(e["message"].get<std::string>().find("row 2 (line 3), column 'q_y'"), std::string::npos) << e;
  e = error_of("t,q_x,q_y,qd_x,qd_y\n0,0,-0.5,0,0\n0.1,0,-0.6,0,-1\n");
  EXPECT_EQ(e["code"], "state_not_in_domain");
  EXPECT_NE(e["message"].get<std::string>().find("row 1 (line 2): the first state penetrates 'ground'"), std::string::npos) << e;
  e = error_of("t,q_x,q_y,qd_x,qd_y\n0,0,1,0,0\n");
  EXPECT_EQ(e["code"], "dimension_mismatch");
  e = error_of("t,q_x,q_y,qd_x,qd_y\n0,\"0,1,0,0\n");
  EXPECT_EQ(e["code"], "parse_error");
}

/// The chapter's point pushed by u(t) = (1, −4t) from rest at the origin, every 0.01 to t = 1.3, with
/// its u_ux, u_uy columns: x = t²/2, y = −2t³/3 until wall 3 (y = −1) at T3 = (3/2)^(1/3), where the
/// plastic impact stops ẏ (rows before and after it at T3) and the point slides along the wall.
json pushed_rows(bool with_input) {
  const double T3 = std::cbrt(1.5);
  json rows = json::array();
  const auto add = [&](double t, bool after) {
    const bool on_wall = after || t > T3;
    json r = {t, t * t / 2, on_wall ? -1.0 : -2 * t * t * t / 3, t, on_wall ? 0.0 : -2 * t * t};
    if (with_input) r.push_back(1.0), r.push_back(-4 * t);
    rows.push_back(r);
  };
  for (int k = 0; k <= 130; ++k) {
    const double t = k * 0.01;
    if (t > T3 && (k - 1) * 0.01 < T3) add(T3, false), add(T3, true);
    add(t, false);
  }
  return rows;
}

json compare_chapter(const json& rows, json extra) {
  Oracle o(load_model(model_path("chapter.json")));
  extra["op"] = "compare", extra["rows"] = rows;
  return o.answer(extra);
}

const json pushed_columns = {"t", "q_x", "q_y", "qd_x", "qd_y", "u_ux", "u_uy"};

// The reference runs under the candidate's own input, piecewise linear between its rows (exact here:
// u is linear in t), so the closed form agrees; under a constant u instead it does not.
TEST(Compare, PerRowInputsDriveTheReference) {
  const double T3 = std::cbrt(1.5);
  json a = compare_chapter(pushed_rows(true), json{{"columns", pushed_columns}});
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_EQ(a["verdict"], "agrees") << a["differences"].dump();
  EXPECT_EQ(a["reference"]["input"], "candidate");
  ASSERT_EQ(a["events"].size(), 1u) << a["events"].dump();
  EXPECT_EQ(a["events"][0]["to"], json{"3"});
  EXPECT_NEAR(a["events"][0]["t_reference"].get<double>(), T3, 1e-12);
  EXPECT_LT(a["max_state_error"]["total"]["relative"].get<double>(), 1e-12);
  a = compare_chapter(pushed_rows(false), json{{"u", {1, -2}}});
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_EQ(a["reference"]["input"], "constant");
  EXPECT_EQ(a["verdict"], "differs");
  EXPECT_GT(a["max_state_error"]["total"]["relative"].get<double>(), 1e-2);
}

TEST(Compare, BadInputColumnsGetCodedErrorsNamingRowAndColumn) {
  json a = compare_chapter(pushed_rows(true), json{{"columns", pushed_columns}, {"u", {1, 0}}});
  EXPECT_EQ(a["error"]["code"], "usage") << a.dump();
  json rows = pushed_rows(true);
  for (auto& r : rows) r.erase(r.size() - 1);
  a = compare_chapter(rows, json{{"columns", {"t", "q_x", "q_y", "qd_x", "qd_y", "u_ux"}}});
  EXPECT_EQ(a["error"]["code"], "dimension_mismatch") << a.dump();
  EXPECT_NE(a["error"]["message"].get<std::string>().find("gives 1 of the 2 input columns u_ux, u_uy"), std::string::npos) << a.dump();
  a = compare_chapter(pushed_rows(true), json{{"columns", {"t", "q_x", "q_y", "qd_x", "qd_y", "u_ux", "u_uz"}}});
  EXPECT_EQ(a["error"]["code"], "dimension_mismatch") << a.dump();
  EXPECT_NE(a["error"]["message"].get<std::string>().find("column 'u_uz' names no input of chapter-example"), std::string::npos)
      << a.dump();
  rows = pushed_rows(true);
  rows[4][6] = "nan";
  a = compare_chapter(rows, json{{"columns", pushed_columns}});
  EXPECT_EQ(a["error"]["code"], "not_a_number") << a.dump();
  EXPECT_NE(a["error"]["message"].get<std::string>().find("rows[4], column 'u_uy'"), std::string::npos) << a.dump();
  rows = pushed_rows(true);
  rows[7].erase(6);
  a = compare_chapter(rows, json{{"columns", pushed_columns}});
  EXPECT_EQ(a["error"]["code"], "dimension_mismatch") << a.dump();
  EXPECT_NE(a["error"]["message"].get<std::string>().find("rows[7] has 6 fields, the header 7"), std::string::npos) << a.dump();
  // the ball has no inputs: a u_ column is an error, not ignored
  const std::string path = ::testing::TempDir() + "rbhd_compare_u.csv";
  std::ofstream(path) << "t,q_x,q_y,qd_x,qd_y,u_0\n0,0,1,0,0,0\n0.1,0,0.95,0,-1,0\n";
  Oracle o(load_model(model_path("ball.json")));
  a = compare_csv(o, path);
  EXPECT_EQ(a["error"]["code"], "dimension_mismatch") << a.dump();
  EXPECT_NE(a["error"]["message"].get<std::string>().find("column 'u_0' names no input of ball (it has no inputs)"), std::string::npos)
      << a.dump();
}

TEST(CompareCsv, TheCandidateInputIsPiecewiseLinearAndTakesTheLaterRowAtAJump) {
  CandidateTrajectory c;
  c.t = {0, 1, 1, 3};
  c.u = {Vec<double>::Constant(1, 0), Vec<double>::Constant(1, 2), Vec<double>::Constant(1, 10), Vec<double>::Constant(1, 14)};
  EXPECT_EQ(candidate_input(c, -1)[0], 0);
  EXPECT_EQ(candidate_input(c, 0.5)[0], 1);
  EXPECT_EQ(candidate_input(c, 1)[0], 10);
  EXPECT_EQ(candidate_input(c, 2)[0], 12);
  EXPECT_EQ(candidate_input(c, 5)[0], 14);
}

/// Rows [t, x, y, ẋ, ẏ] as the ball's candidate CSV, each number to `digits` significant digits.
std::string ball_csv(const json& rows, const std::string& name, int digits = 17, const std::string& extra_header = "") {
  const std::string path = ::testing::TempDir() + "rbhd_compare_" + name + ".csv";
  std::ofstream f(path);
  f.precision(digits);
  f << "t,q_x,q_y,qd_x,qd_y" << extra_header << "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      f << (i ? "," : "");
      if (r[i].is_string()) f << r[i].get<std::string>();
      else f << r[i].get<double>();
    }
    f << "\n";
  }
  return path;
}

// A sampler's duplicate (issue 24): a row that repeats the one before it — the same t and state to the
// digits written, the same j where there is a j column — is read as one row, not as an event at its t
// (which dated the impact at t = 0 when the first row was written twice); two rows at one t with another
// velocity, or another j, stay two: an event.
TEST(CompareCsv, ARepeatedRowIsReadAsOneRowNotAsAnEvent) {
  const ModelSpec spec = load_model(model_path("ball.json"));
  const json drop = drop_rows(0.01, 1, [](double) { return std::pair{0.0, 0.0}; });
  json doubled = json::array();
  for (std::size_t i = 0; i < drop.size(); ++i) {
    doubled.push_back(drop[i]);
    if (i == 0 || i == 30) doubled.push_back(drop[i]);  // the start and a row in flight, written twice
  }
  const std::string path = ball_csv(doubled, "repeated");
  const CandidateTrajectory c = read_candidate_csv(spec, path);
  ASSERT_EQ(c.size(), drop.size());  // the impact's two rows (another velocity) stay two
  EXPECT_EQ(c.where[1], "row 3 (line 4)");  // row 2 repeats row 1
  std::size_t jumps = 0;
  for (std::size_t i = 1; i < c.size(); ++i) jumps += c.t[i] == c.t[i - 1];
  EXPECT_EQ(jumps, 1u);
  Oracle o(load_model(model_path("ball.json")));
  const json a = compare_csv(o, path);
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  EXPECT_EQ(a["verdict"], "agrees") << a["differences"].dump();
  ASSERT_EQ(a["events"].size(), 1u);
  EXPECT_NEAR(a["events"][0]["t_candidate"].get<double>(), T, 1e-12);

  // To the candidate's own precision, 6 significant digits here: within a unit in the 6th digit a repeat, one
  // row; two units off, or a velocity where there was none, two rows.
  const std::string head = "0,0,1,0,0\n", tail = "0.1,0,0.950951,0,-0.981234\n";
  for (const auto& [repeat, rows] : {std::pair{"0,0,0.999999,0,0\n", 2u}, std::pair{"0,0,1,0,-0\n", 2u},
                                     std::pair{"0,0,0.99998,0,0\n", 3u}, std::pair{"0,0,1,0,-1e-06\n", 3u}}) {
    const std::string file = ::testing::TempDir() + "rbhd_compare_digits.csv";
    std::ofstream(file) << "t,q_x,q_y,qd_x,qd_y\n" << head << repeat << tail;
    EXPECT_EQ(read_candidate_csv(spec, file).size(), rows) << repeat;
  }
  // With a j column, the same state at one t under two j is an event's two rows (a non-impulsive one); under one j, a repeat.
  for (const auto& [j, rows] : {std::pair{"0", 2u}, std::pair{"1", 3u}}) {
    const std::string file = ::testing::TempDir() + "rbhd_compare_j.csv";
    std::ofstream(file) << "t,j,q_x,q_y,qd_x,qd_y\n0,0,0,1,0,0\n0," << j << ",0,1,0,0\n0.1,1,0,0.95095,0,-0.981\n";
    EXPECT_EQ(read_candidate_csv(spec, file).size(), rows) << j;
  }
  // Two rows that are one leave one: not a trajectory.
  const std::string file = ::testing::TempDir() + "rbhd_compare_one.csv";
  std::ofstream(file) << "t,q_x,q_y,qd_x,qd_y\n0,0,1,0,0\n0,0,1,0,0\n";
  const json e = compare_csv(o, file);
  EXPECT_EQ(e["error"]["code"], "dimension_mismatch") << e.dump();
  EXPECT_NE(e["error"]["message"].get<std::string>().find("it has 1 once the 1 that repeat"), std::string::npos) << e.dump();
}

TEST(CompareCsv, Rfc4180QuotedFieldsHoldCommasQuotesAndLineBreaks) {
  std::istringstream in("a,\"b,c\",\"say \"\"hi\"\"\"\r\n1,\"two\nlines\",3\n\n4,5,6");
  std::vector<std::size_t> lines;
  const auto r = read_csv_records(in, "text", &lines);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], (std::vector<std::string>{"a", "b,c", "say \"hi\""}));
  EXPECT_EQ(r[1], (std::vector<std::string>{"1", "two\nlines", "3"}));
  EXPECT_EQ(r[2], (std::vector<std::string>{"4", "5", "6"}));
  EXPECT_EQ(lines, (std::vector<std::size_t>{1, 2, 5}));
  for (const std::string s : {"plain", "L,Lt", "a \"q\"", "x\ny"}) {
    std::istringstream back(csv_field(s) + "," + csv_field(s) + "\n");
    EXPECT_EQ(read_csv_records(back, "field"), (std::vector<std::vector<std::string>>{{s, s}}));
  }
}

}  // namespace
}  // namespace rbhd::testing
