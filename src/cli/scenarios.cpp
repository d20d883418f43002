// `rbhd scenarios list [--json] | export DIR | check [NAME…]` (docs/protocol.md §3 scenarios): the
// reference scenario suite compiled into the command line (scenarios/*.json, made by
// tools/make_scenarios.py, with the model files they use). `check` re-runs each scenario in double and
// compares it with its stored answer (mp100) at the scenario's double tolerance.
#include "rbhd/io/operations.hpp"
#include "rbhd/io/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace rbhd {

const std::vector<std::pair<std::string_view, std::string_view>>& embedded_files();  // scenarios_embedded.cpp

namespace {

using json = nlohmann::json;

std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1e", x);
  return b;
}

std::vector<json> scenarios() {
  std::vector<json> r;
  for (const auto& [name, text] : embedded_files())
    if (name.rfind("scenarios/", 0) == 0) r.push_back(json::parse(text));
  return r;
}

std::string_view model_text(const std::string& file) {
  for (const auto& [name, text] : embedded_files())
    if (name == "models/" + file) return text;
  throw Error("model_invalid", "scenario model '" + file + "' is not compiled in");
}

double num(const json& x) { return x.is_string() ? std::stod(x.get<std::string>()) : x.get<double>(); }

/// The largest relative difference |a − b| / (1 + |b|) over two arrays of numbers (infinite on a size mismatch).
double diff(const json& a, const json& b) {
  if (a.size() != b.size()) return INFINITY;
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(num(a[i]) - num(b[i])) / (1 + std::abs(num(b[i]))));
  return d;
}

/// The scenario re-run in double against its answer: "" if it agrees, else what differs; `worst` the largest error.
std::string check(const json& s, double& worst) {
  std::map<std::string, std::string> params;
  for (const auto& [k, v] : s["params"].items()) params[k] = v.get<std::string>();
  Oracle oracle(parse_model(std::string(model_text(s["model"].get<std::string>())), s["model"].get<std::string>(), params));
  json req{{"op", operation(Op::simulate).name}, {"mode", s["mode"]}, {"q", s["q"]}, {"qd", s["qd"]}, {"until", s["until"]}};
  if (!s["u"].empty()) req["u"] = s["u"];
  const json a = oracle.answer(req);
  if (!a["ok"].get<bool>()) return "error " + a["error"]["code"].get<std::string>() + ": " + a["error"]["message"].get<std::string>();
  const json& ref = s["answer"];
  const double tol = std::stod(s["double_tolerance"].get<std::string>());
  worst = 0;
  if (a["status"] != ref["status"]) return "status " + a["status"].get<std::string>() + ", the answer says " + ref["status"].get<std::string>();
  if (ref.contains("admissible")) {
    json modes = json::array();
    for (const auto& c : a["admissible"]) modes.push_back(c["mode"]);
    if (modes != ref["admissible"]) return "admissible set " + modes.dump() + ", the answer says " + ref["admissible"].dump();
  }
  const std::size_t n = s["check_events"].is_null() ? ref["events"].size() : s["check_events"].get<std::size_t>();
  if (s["check_events"].is_null() ? a["events"].size() != n : a["events"].size() < n)
    return std::to_string(a["events"].size()) + " events, the answer has " + std::to_string(ref["events"].size());
  for (std::size_t i = 0; i < n; ++i) {
    const json &e = a["events"][i], &r = ref["events"][i];
    if (e["from"] != r["from"] || e["to"] != r["to"])
      return "event " + std::to_string(i + 1) + " is " + e["from"].dump() + " → " + e["to"].dump() + ", the answer's " + r["from"].dump() + " → " + r["to"].dump();
    worst = std::max({worst, std::abs(num(e["t"]) - num(r["t"])) / (1 + std::abs(num(r["t"]))), diff(e["qd_plus"], r["qd_plus"])});
  }
  if (s["check_events"].is_null()) {  // a Zeno answer's final state is the bracket's, checked below
    if (a["final"]["mode"] != ref["final"]["mode"]) return "final mode " + a["final"]["mode"].dump() + ", the answer's " + ref["final"]["mode"].dump();
    worst = std::max({worst, diff(a["final"]["q"], ref["final"]["q"]), diff(a["final"]["qd"], ref["final"]["qd"])});
  }
  if (ref.contains("accumulation")) {
    const double lo = num(ref["accumulation"]["lower"]), hi = num(ref["accumulation"]["upper"]);
    if (a["accumulation"].is_null() || num(a["accumulation"]["upper"]) < lo * (1 - tol) || num(a["accumulation"]["lower"]) > hi * (1 + tol))
      return "the accumulation bracket does not meet the answer's [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  }
  if (worst > tol) return "largest error " + sci(worst) + " > " + s["double_tolerance"].get<std::string>();
  return "";
}

}  // namespace

int run_scenarios(const std::string& action, const std::vector<std::string>& args, bool as_json) {
  const std::vector<json> all = scenarios();
  if (action == "list") {
    json list = json::array();
    for (const auto& s : all) {
      const json& a = s["answer"];
      list.push_back({{"name", s["name"]}, {"version", s["version"]}, {"model", s["model"]}, {"status", a["status"]},
                      {"events", a["events"].size()}, {"until", s["until"]}, {"hard", s["hard"]}, {"cross_check", s["cross_check"]["method"]}});
      if (!as_json)
        std::cout << s["name"].get<std::string>() << " (v" << s["version"] << ", " << s["model"].get<std::string>() << ", t ≤ " << s["until"].get<std::string>()
                  << "): " << a["status"].get<std::string>() << ", " << a["events"].size() << " events\n    " << s["hard"].get<std::string>()
                  << "\n    checked against: " << s["cross_check"]["method"].get<std::string>() << "\n";
    }
    if (as_json) std::cout << list.dump() << "\n";
    return 0;
  }
  if (action == "export") {
    if (args.size() != 1) {
      std::cerr << "rbhd: usage: rbhd scenarios export DIR\n";
      return 2;
    }
    const std::filesystem::path dir(args[0]);
    std::error_code ec;
    std::filesystem::create_directories(dir / "models", ec);
    for (const auto& [name, text] : embedded_files()) {
      const bool model = name.rfind("models/", 0) == 0;
      std::ofstream f(model ? dir / name : dir / std::filesystem::path(name).filename(), std::ios::binary);
      f << text;
      if (!f) {
        std::cerr << "rbhd: cannot write " << (dir / name).string() << "\n";
        return 2;
      }
    }
    std::cout << all.size() << " scenarios written to " << dir.string() << " (their models in " << (dir / "models").string() << ")\n";
    return 0;
  }
  if (action == "check") {
    std::size_t failed = 0, run = 0;
    for (const auto& s : all) {
      const std::string name = s["name"].get<std::string>();
      if (!args.empty() && std::find(args.begin(), args.end(), name) == args.end()) continue;
      ++run;
      double worst = 0;
      std::string why;
      try {
        why = check(s, worst);
      } catch (const Error& e) {  // a coded error is a scenario not reproduced; a failed invariant is internal_error (main)
        why = e.what();
      }
      failed += !why.empty();
      std::cout << (why.empty() ? "ok    " : "FAIL  ") << name << ": " << (why.empty() ? "largest relative error " + sci(worst) : why) << "\n";
    }
    std::cout << run - failed << " of " << run << " scenarios reproduced in double\n";
    return failed == 0 && run > 0 ? 0 : 1;
  }
  std::cerr << "rbhd: usage: rbhd scenarios list [--json] | export DIR | check [NAME…]\n";
  return 2;
}

}  // namespace rbhd
