// The fast subset of the battery of ordinary scenes (tests/battery.hpp; the whole battery is the
// benchmark `rbhd_battery`): every run ends with a status that means something and passes the
// energy, gap and prefix checks. Also: the new model files are valid, and the generator is
// deterministic and covers every family, scalar and tolerance it promises.
#include "battery.hpp"
#include "model_files.hpp"

#include "rbhd/io/oracle.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace rbhd::battery {

/// A scene in gtest's messages: its name, not its bytes.
void PrintTo(const Scene& s, std::ostream* os) { *os << s.name(); }

namespace {

/// Every fifth double scene (every family, every tolerance) and, of each family, the mp50 scene with
/// the loosest tolerance (the tight ones take seconds each: they are the benchmark's).
std::vector<Scene> subset() {
  std::vector<Scene> s;
  std::map<std::string, Scene> mp50;
  const auto tol = [](const Scene& x) { return x.tol == "0" ? 1e-40 : std::stod(x.tol); };
  std::size_t doubles = 0;
  for (const Scene& x : generate()) {
    if (x.scalar == "double" && doubles++ % 5 == 0) s.push_back(x);
    if (x.scalar == "mp50" && (!mp50.count(x.family) || tol(x) > tol(mp50.at(x.family)))) mp50[x.family] = x;
  }
  for (const auto& [family, x] : mp50) s.push_back(x);
  return s;
}

class Battery : public ::testing::TestWithParam<Scene> {};

TEST_P(Battery, EndsMeaningfullyWithoutEnergyGainPenetrationOrDependenceOnUntil) {
  const Scene& s = GetParam();
  const Outcome o = run(s, RBHD_MODELS);
  for (const auto& f : o.failures)
    ADD_FAILURE() << s.name() << ": " << f.check << ": " << f.reason << "\n  " << s.command("examples/models")
                  << (f.check == "prefix" ? "\n  " + s.command("examples/models", o.prefix_until) : "");
}

INSTANTIATE_TEST_SUITE_P(Scenes, Battery, ::testing::ValuesIn(subset()), [](const ::testing::TestParamInfo<Scene>& i) {
  return i.param.family + "_" + std::to_string(i.param.index) + "_" + i.param.scalar;
});

// The recheck of check 1 at work: the rod sliding on A towards −x at tan θ = 2 with μ = 2 > 4/3 is
// Painlevé's inconsistent case — no mode of the guard at the start — and the guard in mp100 at that
// state, asked again, agrees; the stop passes every check.
TEST(BatteryChecker, ConfirmsAPainleveStopWithTheGuardInMp100) {
  Scene s;
  s.family = "rod";
  s.model = "rod.json";
  s.params = {{"mu", "2"}};
  s.mode = {"A"};
  s.q = {"0", "0.4472135954999579", "1.1071487177940904"};  // y = l sin θ, θ = atan 2
  s.qd = {"-1", "0", "0"};
  s.until = "0.5";
  s.scalar = "double";
  const Outcome o = run(s, RBHD_MODELS);
  EXPECT_EQ(o.status, "no_admissible_mode") << o.message;
  for (const auto& f : o.failures) ADD_FAILURE() << f.check << ": " << f.reason;
}

// The energy check can fail: a point pushed along the floor by a constant force gains ½·(2t)² of
// kinetic energy, which a model without inputs may not; the checker says so and passes the rest.
TEST(BatteryChecker, FlagsEnergyGainedFromAForce) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rbhd_battery_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "pushed.json") << R"({"name": "pushed", "coordinates": ["x", "y"], "parameters": {"m": "1"},
    "mass_matrix": [["m", "0"], ["0", "m"]], "potential": "9.81*m*y", "forces": ["2", "0"],
    "constraints": [{"name": "floor", "gap": "y"}]})";
  Scene s;
  s.family = "pushed";
  s.model = "pushed.json";
  s.mode = {"floor"};
  s.q = {"0", "0"};
  s.qd = {"0", "0"};
  s.until = "1";
  s.scalar = "double";
  const Outcome o = run(s, dir.string());
  EXPECT_EQ(o.status, "reached_time") << o.message;
  ASSERT_EQ(o.failures.size(), 1u);
  EXPECT_EQ(o.failures[0].check, "energy") << o.failures[0].reason;
}

TEST(BatteryModels, EveryNewModelFileChecksValid) {
  for (const char* file : {"box.json", "rod.json", "double_pendulum_wall.json", "disk.json", "vgroove.json"}) {
    Oracle oracle(load_model(testing::model_path(file)));
    const nlohmann::json a = oracle.answer_line(R"({"op":"check"})");
    EXPECT_TRUE(a.value("ok", false) && a.value("valid", false)) << file << ": " << a.dump();
  }
}

TEST(BatteryModels, FrictionlessScenesUseTangentialRowsWithMuZero) {
  // μ = 0 on a tangential row is a model the format accepts: the box with μ = 0 keeps its rows.
  const ModelSpec spec = load_model(testing::model_path("box.json"), {{"mu", "0"}});
  EXPECT_EQ(spec.K.size(), 8u);
  EXPECT_EQ(parse_scalar<double>(spec.parameter_values[static_cast<std::size_t>(
                std::find(spec.parameter_names.begin(), spec.parameter_names.end(), "mu") - spec.parameter_names.begin())]),
            0.0);
}

TEST(BatteryGenerator, IsDeterministicAndCoversItsPromise) {
  const std::vector<Scene> a = generate(), b = generate();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].command("m"), b[i].command("m")) << i;
  EXPECT_NE(generate(default_seed() + 1).front().command("m"), a.front().command("m"));
  std::map<std::string, std::set<std::string>> scalars_of;
  std::map<std::string, std::set<std::string>> tols_of;
  std::size_t doubles = 0;
  for (const Scene& s : a) {
    scalars_of[s.family].insert(s.scalar);
    tols_of[s.scalar].insert(s.tol);
    doubles += s.scalar == "double";
  }
  EXPECT_GE(doubles, 200u);
  EXPECT_EQ(scalars_of.size(), families().size());
  for (const auto& [family, scalars] : scalars_of) EXPECT_EQ(scalars.size(), 3u) << family;
  EXPECT_EQ(tols_of["double"], (std::set<std::string>{"1e-6", "1e-8", "1e-10", "1e-12", "1e-13", "1e-14", "0"}));
  EXPECT_EQ(tols_of["mp50"], (std::set<std::string>{"1e-20", "1e-30", "1e-40", "1e-45", "0"}));
  EXPECT_EQ(tols_of["mp100"], (std::set<std::string>{"1e-40", "1e-60", "1e-80", "1e-90", "0"}));
}

}  // namespace
}  // namespace rbhd::battery
