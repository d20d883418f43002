// The whole battery of ordinary scenes (issue 10, item 2; tests/battery.hpp) as a benchmark: every
// scene run and checked, then a table per family and scalar — runs, the count of each status, the
// failures of each check, the total time — and every failing scene with its reproducing command.
// Run: ./build/rbhd_battery [examples/models] [--seed N] [--count N] [--family NAME] [--scalar NAME]
//        [--index N...] [--timeout SECONDS] [--list] [--verbose]
//   --count N: at most the first N scenes of each family and scalar (0: all); --index: only these
//   scenes; --list: print the command lines only. Each scene runs in a child process: one that takes
//   longer than --timeout (default 60 s) is killed and counted as "timeout".
// Exit code 0 when every scene passed every check, 1 otherwise.
#include "battery.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace rbhd::battery;

const std::vector<std::string> statuses{"reached_time", "zeno", "ambiguous", "no_admissible_mode", "instantaneous_cycle", "step_failure",
                                        "timeout", "crash", "error"};

/// Runs the scene in a child process and waits at most `timeout` seconds for its outcome, so a run
/// that never ends is reported (status "timeout", killed) and the battery goes on; a run that
/// crashes is reported as "crash" with its signal.
Outcome run_bounded(const Scene& s, const std::string& models, double timeout) {
  int fd[2];
  if (pipe(fd) != 0) return run(s, models);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const Outcome o = run(s, models);
    nlohmann::json j{{"status", o.status}, {"message", o.message}, {"events", o.events}, {"t_final", o.t_final},
                     {"seconds", o.seconds}, {"prefix_until", o.prefix_until}, {"failures", nlohmann::json::array()}};
    for (const auto& f : o.failures) j["failures"].push_back({{"check", f.check}, {"reason", f.reason}});
    const std::string text = j.dump();
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = write(fd[1], text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(fd[1]);
  const auto start = std::chrono::steady_clock::now();
  std::string data;
  bool killed = false;
  for (char buffer[4096];;) {
    const double left = timeout - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    pollfd p{fd[0], POLLIN, 0};
    if (left <= 0 || poll(&p, 1, static_cast<int>(left * 1000) + 1) == 0) {
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
    const ssize_t n = read(fd[0], buffer, sizeof buffer);
    if (n <= 0) break;
    data.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  Outcome o;
  if (killed) {
    o.status = "timeout";
    o.seconds = timeout;
    o.failures.push_back({"status", "no outcome within " + std::to_string(timeout) + " s of wall time (killed)"});
  } else if (data.empty()) {
    o.status = "crash";
    o.failures.push_back({"status", "the run ended without an outcome (" +
                                        (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) : "exit " + std::to_string(WEXITSTATUS(status))) + ")"});
  } else {
    const nlohmann::json j = nlohmann::json::parse(data);
    o.status = j["status"], o.message = j["message"], o.events = j["events"], o.t_final = j["t_final"];
    o.seconds = j["seconds"], o.prefix_until = j["prefix_until"];
    for (const auto& f : j["failures"]) o.failures.push_back({f["check"], f["reason"]});
  }
  return o;
}
const std::vector<std::string> checks{"status", "recheck", "event_energy", "energy", "gap", "prefix", "start"};

struct Row {
  std::size_t runs = 0, passed = 0;
  std::map<std::string, std::size_t> status, failed;
  double seconds = 0;
};

void print_table(const std::map<std::pair<std::string, std::string>, Row>& rows, const std::vector<std::string>& order) {
  std::printf("| family | scalar | runs | passed |");
  for (const auto& s : statuses) std::printf(" %s |", s.c_str());
  for (const auto& c : checks) std::printf(" ✗%s |", c.c_str());
  std::printf(" time (s) |\n|---|---|---|---|");
  for (std::size_t i = 0; i < statuses.size() + checks.size() + 1; ++i) std::printf("---|");
  std::printf("\n");
  Row total;
  const auto line = [](const std::string& family, const std::string& scalar, const Row& r) {
    std::printf("| %s | %s | %zu | %zu |", family.c_str(), scalar.c_str(), r.runs, r.passed);
    for (const auto& s : statuses) std::printf(" %zu |", r.status.count(s) ? r.status.at(s) : 0);
    for (const auto& c : checks) std::printf(" %zu |", r.failed.count(c) ? r.failed.at(c) : 0);
    std::printf(" %.2f |\n", r.seconds);
  };
  for (const auto& scalar : {"double", "mp50", "mp100"})
    for (const auto& family : order) {
      const auto it = rows.find({family, scalar});
      if (it == rows.end()) continue;
      line(family, scalar, it->second);
      total.runs += it->second.runs, total.passed += it->second.passed, total.seconds += it->second.seconds;
      for (const auto& [k, n] : it->second.status) total.status[k] += n;
      for (const auto& [k, n] : it->second.failed) total.failed[k] += n;
    }
  line("all", "all", total);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rbhd_battery — the battery of ordinary scenes, run and checked"};
  std::string models = "examples/models", family, scalar;
  std::uint64_t seed = default_seed();
  std::size_t count = 0;
  bool verbose = false, list = false;
  double timeout = 60;
  std::vector<std::size_t> only;
  app.add_option("models", models, "the examples/models directory");
  app.add_option("--seed", seed, "seed of the scene generator");
  app.add_option("--count", count, "at most this many scenes of each family and scalar (0: all)");
  app.add_option("--family", family, "only this family")->check(CLI::IsMember(families()));
  app.add_option("--scalar", scalar, "only this scalar")->check(CLI::IsMember({"double", "mp50", "mp100"}));
  app.add_option("--index", only, "only the scenes of these indices (the # in a scene's name)");
  app.add_option("--timeout", timeout, "seconds of wall time a scene may take (run and checks) before it is killed and reported");
  app.add_flag("--list", list, "print each selected scene's command line instead of running it");
  app.add_flag("--verbose", verbose, "one line per scene on stderr as it starts and as it finishes");
  CLI11_PARSE(app, argc, argv);

  std::map<std::pair<std::string, std::string>, Row> rows;
  std::map<std::pair<std::string, std::string>, std::size_t> taken;
  std::vector<std::pair<Scene, Outcome>> failing;
  for (const Scene& s : generate(seed)) {
    if ((!family.empty() && s.family != family) || (!scalar.empty() && s.scalar != scalar)) continue;
    if (!only.empty() && std::find(only.begin(), only.end(), s.index) == only.end()) continue;
    if (count && taken[{s.family, s.scalar}]++ >= count) continue;
    if (list) {
      std::printf("%s: %s\n", s.name().c_str(), s.command(models).c_str());
      continue;
    }
    if (verbose) std::cerr << s.name() << " ..." << std::endl;
    const Outcome o = run_bounded(s, models, timeout);
    Row& r = rows[{s.family, s.scalar}];
    ++r.runs;
    r.passed += o.passed();
    ++r.status[o.status];
    r.seconds += o.seconds;
    for (const auto& f : o.failures) ++r.failed[f.check];
    if (verbose)
      std::cerr << s.name() << ": " << o.status << ", " << o.events << " events, t = " << o.t_final << ", " << o.seconds << " s"
                << (o.passed() ? "" : ", FAILS " + o.failures.front().check) << "\n";
    if (!o.passed()) failing.emplace_back(s, o);
  }
  if (list) return 0;
  std::printf("seed %llu\n\n", static_cast<unsigned long long>(seed));
  print_table(rows, families());
  std::printf("\n%zu failing scene(s)\n", failing.size());
  for (const auto& [s, o] : failing) {
    std::printf("\n%s: %s, %zu events, t = %s, %.3f s\n", s.name().c_str(), o.status.c_str(), o.events, o.t_final.c_str(), o.seconds);
    for (const auto& f : o.failures) std::printf("  ✗ %s: %s\n", f.check.c_str(), f.reason.c_str());
    std::printf("  %s\n", s.command(models).c_str());
    for (const auto& f : o.failures)
      if (f.check == "prefix") std::printf("  %s\n", s.command(models, o.prefix_until).c_str());
  }
  return failing.empty() ? 0 : 1;
}
