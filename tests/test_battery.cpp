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
#include <map>
#include <set>

namespace rbhd::battery {
namespace {

/// Every fifth double scene (every family, every tolerance) and the first mp50 scene of each family.
std::vector<Scene> subset() {
  std::vector<Scene> s;
  std::set<std::string> mp50;
  std::size_t doubles = 0;
  for (const Scene& x : generate()) {
    if (x.scalar == "double" && doubles++ % 5 == 0) s.push_back(x);
    if (x.scalar == "mp50" && mp50.insert(x.family).second) s.push_back(x);
  }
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
