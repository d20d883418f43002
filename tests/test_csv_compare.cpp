// Every CSV `rbhd simulate --csv` writes is a candidate `rbhd compare` agrees with (issue 24): scenes of the
// battery of ordinary scenes (tests/battery.hpp) in double, each run through the oracle as the command line
// runs it (src/cli/main.cpp: the simulate request with "trajectory": true, then write_csv to a file) under
// output options drawn from a fixed seed — an output step of 0.25, 0.1, 0.0625, a random one, a tiny one,
// one longer than the run, or none; "zeno" stop or continue; refined roots or not — and the file handed
// back to the compare op against the same model. The trajectory has one row per (t, j), so two rows at one
// t only at an event, and spans the run; the file reads back row for row (no row repeats another); and
// compare finds no difference for the boxes, the bars and the rocking blocks.
//
// Not for the other families: there compare differs from rbhd's own CSV whatever the output step, the
// default included, where it reads the contact set from a row's state — a sliding contact sampled at its
// velocity's zero (the rod's or the V-groove's slip reversing) reads as stuck; a stick-to-slip from rest
// at the start cannot be dated from the rows after it; vel_tol, gap_tol over the median row spacing, reads a
// slow slip as stuck at 1e-3 spacing (the disk), and the row after a touch (impact and liftoff at one
// instant, the double pendulum) as touching. Their scenes are checked for the rows and the read-back only.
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

/// Whether compare reads the family's contact sets from its rows (the head of this file).
bool compared(const std::string& family) { return family == "box" || family == "bar" || family == "rocking"; }

/// Double scenes, at the default tolerance (the reference's): first the compared families' — 2 boxes, 2 bars
/// and 3 rocking blocks, 7 scenes for the 7 output choices —, then 2 of each other family. 15 in all.
std::vector<Scene> scenes() {
  const std::map<std::string, int> wanted{{"box", 2}, {"bar", 2}, {"rocking", 3}};
  std::vector<Scene> first, then;
  std::map<std::string, int> taken;
  for (Scene x : generate()) {
    if (x.scalar != "double") continue;
    const int n = wanted.count(x.family) ? wanted.at(x.family) : 2;
    x.tol = "0";
    if (taken[x.family]++ < n) (compared(x.family) ? first : then).push_back(x);
  }
  first.insert(first.end(), then.begin(), then.end());
  return first;
}

struct Options {
  std::optional<double> output_step;  ///< nothing: the default, the end of each step
  bool zeno_continue = false, refine = true;
  std::string text() const {
    return "output_step " + (output_step ? std::to_string(*output_step) : std::string("default")) + ", zeno " +
           (zeno_continue ? "continue" : "stop") + (refine ? "" : ", no refine");
  }
};

/// Options for scene i: the output steps in turn (each of them on a compared scene), zeno and refine drawn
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
  ASSERT_EQ(all.size(), 2 * families().size() + 1);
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
    if (!compared(s.family)) continue;
    const json c = oracle.answer(json{{"op", "compare"}, {"csv", path}});
    ASSERT_TRUE(c["ok"].get<bool>()) << c.dump();
    EXPECT_TRUE(c["differences"].empty()) << c["differences"].dump();
    EXPECT_EQ(c["verdict"], "agrees");
    EXPECT_TRUE(c["extra_events"].empty()) << c["extra_events"].dump();
  }
}

}  // namespace
}  // namespace rbhd::battery
