// Every CSV `rbhd simulate --csv` writes is a candidate `rbhd compare` agrees with (issue 24): scenes of the
// battery of ordinary scenes (tests/battery.hpp) in double, each run through the oracle as the command line
// runs it (src/cli/main.cpp: the simulate request with "trajectory": true, then write_csv to a file) under
// output options drawn from a fixed seed — an output step of 0.25, 0.1, 0.0625, a random one, a tiny one,
// one longer than the run, or none; "zeno" stop or continue; refined roots or not — and the file handed
// back to the compare op against the same model. The trajectory has one row per (t, j), so two rows at one
// t only at an event, and spans the run; the file reads back row for row (no row repeats another); and
// compare finds no difference, for every family: it reads the candidate's contact sets from its mode and
// j columns (a slip sampled at its reversal, a touch's row after it), its vel_tol does not depend on the
// row spacing, and its reference follows a slip's reversal within an arc (src/compare/dense.cpp).
#include "battery.hpp"

#include "rbhd/compare/candidate.hpp"
#include "rbhd/io/oracle.hpp"
#include "rbhd/io/plot.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <optional>
#include <random>

namespace rbhd::battery {
namespace {

using json = nlohmann::json;

/// Double scenes, at the default tolerance (the reference's): the first 4 of each family, 28 in all
/// (about 15 s here; 40 of each family under another seed, 280, all agree too, in 2 minutes).
std::vector<Scene> scenes() {
  std::map<std::string, std::vector<Scene>> by_family;
  for (Scene x : generate()) {
    if (x.scalar != "double" || by_family[x.family].size() == 4) continue;
    x.tol = "0";
    by_family[x.family].push_back(x);
  }
  std::vector<Scene> all;
  for (const auto& f : families())
    for (const auto& x : by_family[f]) all.push_back(x);
  return all;
}

struct Options {
  std::optional<double> output_step;  ///< nothing: the default, the end of each step
  bool zeno_continue = false, refine = true;
  std::string text() const {
    return "output_step " + (output_step ? std::to_string(*output_step) : std::string("default")) + ", zeno " +
           (zeno_continue ? "continue" : "stop") + (refine ? "" : ", no refine");
  }
};

/// Options for scene i: the output steps in turn (so each family meets 4 of the 7), zeno and refine drawn
/// from a fixed seed.
Options options(std::size_t i, double until, std::mt19937_64& rng) {
  Options o;
  std::uniform_real_distribution<double> spacing(0.005, 0.5);
  switch (i % 7) {
    case 0: o.output_step = 0.25; break;
    case 1: o.output_step = 0.1; break;
    case 2: o.output_step = 0.0625; break;
    case 3: o.output_step = spacing(rng); break;
    case 4: o.output_step = 1e-3; break;       // tiny: thousands of rows
    case 5: o.output_step = 2 * until; break;  // longer than the run: its start, events and end only
    default: break;
  }
  o.zeno_continue = rng() % 2 == 0;
  o.refine = rng() % 2 == 0;
  return o;
}

TEST(CsvCompare, EveryOwnCsvIsACandidateThatAgrees) {
  std::mt19937_64 rng(20261224);
  const std::vector<Scene> all = scenes();
  ASSERT_EQ(all.size(), 4 * families().size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Scene& s = all[i];
    const Options opt = options(i, std::stod(s.until), rng);
    SCOPED_TRACE(s.name() + ", " + opt.text() + "\n  " + s.command("examples/models"));
    Oracle oracle(load_model(std::string(RBHD_MODELS) + "/" + s.model, s.params));
    // The request the command line builds.
    json req{{"op", "simulate"}, {"scalar", "double"}, {"mode", s.mode}, {"q", s.q}, {"qd", s.qd}, {"until", s.until}, {"trajectory", true}};
    if (opt.output_step) req["output_step"] = *opt.output_step;
    if (opt.zeno_continue) req["zeno"] = "continue";
    if (!opt.refine) req["refine"] = false;
    const json a = oracle.answer(req);
    ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
    const std::string status = a["status"].get<std::string>();
    EXPECT_TRUE(status == "reached_time" || status == "zeno") << status << ": " << a["message"];
    const json& rows = a["trajectory"];
    ASSERT_GE(rows.size(), 2u);
    EXPECT_EQ(rows.front()["t"], a["arcs"].front()["t0"]);
    EXPECT_EQ(rows.back()["t"], a["final"]["t"]);
    // One row per (t, j): at one t, the rows before and after its event, j increasing.
    for (std::size_t k = 1; k < rows.size(); ++k) {
      const double t0 = rows[k - 1]["t"].get<double>(), t1 = rows[k]["t"].get<double>();
      ASSERT_LE(t0, t1) << "row " << k;
      if (t0 == t1) {
        EXPECT_LT(rows[k - 1]["j"].get<std::size_t>(), rows[k]["j"].get<std::size_t>()) << "rows " << k << ", " << k + 1 << " at t = " << t1;
        EXPECT_TRUE(k + 1 == rows.size() || rows[k + 1]["t"].get<double>() > t1) << "three rows at t = " << t1;
      }
    }
    const std::string path = ::testing::TempDir() + "rbhd_csv_compare_" + std::to_string(i) + ".csv";
    {
      std::ofstream file(path);
      write_csv(file, a, oracle.spec());
      ASSERT_TRUE(file.good());
    }
    EXPECT_EQ(read_candidate_csv(oracle.spec(), path).size(), rows.size()) << "a row of the file repeats the one before it";
    const json c = oracle.answer(json{{"op", "compare"}, {"csv", path}});
    ASSERT_TRUE(c["ok"].get<bool>()) << c.dump();
    EXPECT_TRUE(c["differences"].empty()) << c["differences"].dump();
    EXPECT_EQ(c["verdict"], "agrees");
    EXPECT_EQ(c["start"]["contact_sets"], "candidate");
    EXPECT_TRUE(c["extra_events"].empty()) << c["extra_events"].dump();
  }
}

}  // namespace
}  // namespace rbhd::battery
