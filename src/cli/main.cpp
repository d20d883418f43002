// rbhd — the command line (docs/protocol.md §3): `rbhd <command> MODEL.json [options]`.
// Every command builds one oracle request (docs/protocol.md §4) and prints its answer, as text for
// people (the chapter's notation: modes as "12", Γ as pairs) or, with --json, the JSON line.
#include "rbhd/io/oracle.hpp"
#include "rbhd/io/plot.hpp"

#include <CLI/CLI.hpp>

#include <fstream>
#include <unistd.h>
#include <iostream>
#include <sstream>

using json = nlohmann::json;

namespace rbhd {
void print_compare(std::ostream& o, const json& answer, const ConstraintSet& K);  // src/cli/compare_text.cpp
void print_explanation(std::ostream& o, const std::string& op, const json& answer, const ConstraintSet& K);  // src/cli/explain_text.cpp
int run_scenarios(const std::string& action, const std::vector<std::string>& args, bool as_json);  // src/cli/scenarios.cpp
}

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> r;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) r.push_back(item);
  return r;
}

json mode_names(const std::string& s) {
  json a = json::array();
  if (s == "{}" || s.empty()) return a;
  for (const auto& n : split(s)) a.push_back(n);
  return a;
}

json numbers(const std::string& s) {
  json a = json::array();
  for (const auto& n : split(s)) a.push_back(n);  // strings: exact in rational
  return a;
}

std::string label(const rbhd::ConstraintSet& K, const json& names) {
  std::vector<std::string> n = names.get<std::vector<std::string>>();
  return K.label(K.mode(n));
}

std::string vec_text(const json& a) {
  std::string s = "(";
  for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + (a[i].is_string() ? a[i].get<std::string>() : a[i].dump());
  return s + ")";
}

std::string map_text(const json& o) {
  std::string s;
  for (const auto& [k, v] : o.items()) s += (s.empty() ? "" : ", ") + k + " = " + (v.is_string() ? v.get<std::string>() : v.dump());
  return s.empty() ? "—" : s;
}

/// The answer for people, in the chapter's notation.
void print_text(const std::string& op, const json& a, const rbhd::ConstraintSet& K, bool polyhedral) {
  std::ostream& o = std::cout;
  if (op == "modes") {
    o << "𝒥 = {";
    for (std::size_t i = 0; i < a["modes"].size(); ++i) o << (i ? ", " : "") << a["modes"][i]["label"].get<std::string>();
    o << "}  (" << a["count"] << " modes" << (a["exact"].get<bool>() ? ", exact" : "") << ")\n";
    for (const auto& m : a["modes"]) o << "  " << m["label"].get<std::string>() << ": witness q = " << vec_text(m["witness"]["q"]) << "\n";
    for (const auto& e : a["excluded"]) o << "  excluded: " << label(K, e["normals"]) << " (Farkas y = " << vec_text(e["farkas"]) << ")\n";
  } else if (op == "transitions" || op == "achievable") {
    const json& list = a[op == "transitions" ? "transitions" : "achievable"];
    o << (op == "transitions" ? "Γ" : "Γ̃") << " (" << a["count"] << " transitions"
      << (polyhedral ? "" : op == "transitions" ? ", from the modes' witness search" : ", a lower bound from a witness search")
      << "):\n";
    for (const auto& t : list) {
      o << "  (" << label(K, t["from"]) << "," << label(K, t["to"]) << ")";
      if (t.contains("case"))
        o << "  " << t["case"].get<std::string>() << ", witness q = " << vec_text(t["witness"]["q"])
          << ", qd = " << vec_text(t["witness"]["qd"]) << ", margin " << (t["margin"].is_string() ? t["margin"].get<std::string>() : t["margin"].dump());
      o << "\n";
    }
  } else if (op == "domain") {
    o << (a["in_domain"].get<bool>() ? "in the domain\n" : "not in the domain:\n");
    for (const auto& v : a["violations"])
      o << "  " << v["kind"].get<std::string>() << " of " << v["constraint"].get<std::string>() << " = "
        << (v["value"].is_string() ? v["value"].get<std::string>() : v["value"].dump()) << "\n";
  } else if (op == "flow") {
    o << "q̈ = " << vec_text(a["qdd"]) << "\nλ: " << map_text(a["lambda"]) << "\nU(λ): " << map_text(a["U"])
      << "\nslip: " << map_text(a["slip"]) << "\nmotion unique: " << a["motion_unique"] << ", force unique: " << a["force_unique"] << "\n";
  } else if (op == "reset") {
    o << "q = " << vec_text(a["q"]) << "\nqd⁺ = " << vec_text(a["qd"]) << "\nP̂: " << map_text(a["impulse"])
      << "\nmotion unique: " << a["motion_unique"] << ", force unique: " << a["force_unique"] << "\n";
  } else if (op == "guard") {
    const bool iv = a["case"] == "impulsive";
    o << a["case"].get<std::string>() << ", scope {" << label(K, a["scope"]) << "}\nadmissible ("
      << a["admissible"].size() << "):\n";
    for (const auto& c : a["admissible"])
      o << "  " << label(K, c["mode"]) << (c["slip"].empty() ? "" : " slip " + map_text(c["slip"])) << ": "
        << (iv ? "P̂: " : "λ: ") << map_text(c[iv ? "impulse" : "lambda"]) << (iv ? ", qd⁺ = " : ", q̈ = ")
        << vec_text(c[iv ? "qd_plus" : "qdd"]) << (c["force_unique"].get<bool>() ? "" : " (force not unique)")
        << ", margin " << (c["margin"].is_string() ? c["margin"].get<std::string>() : c["margin"].dump()) << "\n";
    if (a["admissible"].empty()) o << "  none: no admissible mode (inconsistent)\n";
    o << "stays: " << (a["stays"].get<bool>() ? "yes" : "no") << ", outlet: " << (a["outlet"].get<bool>() ? "yes" : "no") << "\n";
    const int order = a["trend_order"].get<int>();
    if (order > 0 || !a["trend_decided"].get<bool>())
      o << "trends read to order " << order
        << (a["trend_decided"].get<bool>() ? "" : "; still zero there, so the answer is provisional") << "\n";
  } else if (op == "simulate") {
    const auto text = [](const json& x) { return x.is_string() ? x.get<std::string>() : x.dump(); };
    for (const auto& e : a["events"]) {
      o << "t = " << text(e["t"]) << ", j = " << e["j"] << ": " << label(K, e["from"]) << " → " << label(K, e["to"]) << "  "
        << e["cause"].get<std::string>() << (e["constraint"].is_null() ? "" : " of " + e["constraint"].get<std::string>()) << " ("
        << e["case"].get<std::string>() << ")\n    q = " << vec_text(e["q"]) << ", qd⁻ = " << vec_text(e["qd_minus"])
        << ", qd⁺ = " << vec_text(e["qd_plus"]);
      if (!e["impulse"].empty()) o << ", P̂: " << map_text(e["impulse"]);
      o << "\n";
    }
    const json& f = a["final"];
    o << a["status"].get<std::string>() << " at t = " << text(f["t"]) << " in mode " << label(K, f["mode"]) << ": q = "
      << vec_text(f["q"]) << ", qd = " << vec_text(f["qd"]) << "\n";
    if (!a["message"].get<std::string>().empty()) o << "  " << a["message"].get<std::string>() << "\n";
    if (!a["accumulation_time"].is_null()) o << "  accumulation time ≈ " << text(a["accumulation_time"]) << "\n";
    if (a.contains("accumulation") && !a["accumulation"].is_null())
      o << "  t∞ ∈ [" << text(a["accumulation"]["lower"]) << ", " << text(a["accumulation"]["upper"]) << "]\n";
    o << "  " << a["stats"]["steps"] << " steps, " << a["stats"]["evaluations"] << " evaluations, " << a["events"].size() << " events\n";
  } else if (op == "check") {
    o << (a["valid"].get<bool>() ? "valid" : "invalid") << (a["polyhedral"].get<bool>() ? " (polyhedral: exact answers)" : "") << "\n";
    for (const auto& p : a["problems"]) o << "  " << p["code"].get<std::string>() << ": " << p["message"].get<std::string>() << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rbhd — rigid-body hybrid dynamics with plastic impact: the oracle"};
  app.require_subcommand(1);
  std::string model_path, scalar = "double", mode, from, to, q, qd, u, t;
  std::vector<std::string> params;
  bool as_json = false, explain = false, why = false;
  const auto common = [&](CLI::App* c) {
    c->add_option("model", model_path, "model file (JSON)")->required();
    c->add_option("--scalar", scalar, "double, mp50, mp100 or rational")->check(CLI::IsMember({"double", "mp50", "mp100", "rational"}));
    c->add_option("--param", params, "override a parameter: name=value");
    c->add_flag("--json", as_json, "print the JSON-lines answer");
  };
  const auto state = [&](CLI::App* c) {
    c->add_option("--q", q, "configuration, comma-separated")->required();
    c->add_option("--qd", qd, "velocity, comma-separated")->required();
  };
  const auto input = [&](CLI::App* c) {
    c->add_option("--u", u, "input, comma-separated");
    c->add_option("--t", t, "time");
  };
  for (const char* name : {"modes", "transitions", "check", "query"}) common(app.add_subcommand(name, name));
  app.get_subcommand("modes")->add_flag("--explain", explain, "read each excluded set's Farkas certificate as a sentence");
  auto* ach = app.add_subcommand("achievable", "achievable transitions Γ̃");
  common(ach), input(ach);
  ach->add_flag("--why", why, "for each pair of Γ outside Γ̃: the conditions no state meets, with their Farkas certificate");
  for (const char* name : {"domain", "flow", "guard"}) {
    auto* c = app.add_subcommand(name, name);
    common(c), state(c), c->add_option("--mode", mode, "mode: constraint names, comma-separated, {} for none")->required();
    if (std::string(name) != "domain") input(c);
    if (std::string(name) != "flow")
      c->add_flag("--explain", explain, "every condition with its value and equation (guard: every candidate of the scope)");
  }
  auto* rst = app.add_subcommand("reset", "reset R_{I,J}");
  common(rst), state(rst);
  rst->add_option("--from", from)->required();
  rst->add_option("--to", to)->required();
  rst->add_flag("--explain", explain, "the preconditions, and whether the state is in G_{I,J} (then --u, --t: the guard's input)");
  input(rst);
  std::string until, tol, max_step, output_step, csv, svg, zeno;
  std::size_t max_events = 0;
  bool progress = false;
  auto* sim = app.add_subcommand("simulate", "the hybrid execution from (mode, q, qd) until --until");
  common(sim), state(sim), input(sim);
  sim->add_option("--mode", mode, "initial mode: constraint names, comma-separated, {} for none")->required();
  sim->add_option("--until", until, "final time")->required();
  sim->add_option("--tol", tol, "integration tolerance (default 1e-14 double, 1e-47 mp50, 1e-97 mp100)");
  sim->add_option("--zeno", zeno, "at accumulating impacts: stop (default) or continue past t∞ from the limit")
      ->check(CLI::IsMember({"stop", "continue"}));
  sim->add_flag("--progress", progress, "print the time reached and the events so far to stderr (default when stderr is a terminal)");
  sim->add_option("--max-step", max_step, "largest integration step");
  sim->add_option("--max-events", max_events, "stop with step_failure after this many events (default 100000)");
  sim->add_option("--output-step", output_step, "spacing of the dense output points (--csv, --svg)");
  sim->add_option("--csv", csv, "write the trajectory (t, j, mode, q, qd, λ, gaps) to this file");
  sim->add_option("--svg", svg, "draw the execution to this SVG file");
  std::string candidate, gap_tol, vel_tol, compare_tol;
  auto* cmp = app.add_subcommand("compare", "another simulator's trajectory (CSV) against rbhd's execution from its first state");
  common(cmp);
  cmp->add_option("candidate", candidate, "the candidate trajectory: CSV with columns t, q_<coordinate>…, qd_<coordinate>…")->required();
  cmp->add_option("--mode", mode, "the candidate's first mode (default: read from its first row)");
  cmp->add_option("--u", u, "input, comma-separated");
  cmp->add_option("--gap-tol", gap_tol, "a gap within this is touching (default 1e-6)");
  cmp->add_option("--vel-tol", vel_tol, "a velocity within this is zero (default gap-tol / median row spacing)");
  cmp->add_option("--tol", compare_tol, "agreement tolerance, relative (default 1e-9)");
  cmp->add_option("--svg", svg, "draw the reference and the candidate overlaid to this SVG file");
  std::string scenario_action;
  std::vector<std::string> scenario_args;
  auto* scen = app.add_subcommand("scenarios", "the reference scenario suite: list [--json], export DIR, check [NAME…]");
  scen->add_option("action", scenario_action, "list, export or check")->required()->check(CLI::IsMember({"list", "export", "check"}));
  scen->add_option("args", scenario_args, "export: the directory; check: scenario names (default all)");
  scen->add_flag("--json", as_json, "list as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help succeeds; every usage error is exit code 2
  }
  const std::string op = app.get_subcommands().front()->get_name();
  if (op == "scenarios") return rbhd::run_scenarios(scenario_action, scenario_args, as_json);

  std::map<std::string, std::string> overrides;
  for (const auto& p : params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos) {
      std::cerr << "rbhd: --param needs name=value, got '" << p << "'\n";
      return 2;
    }
    overrides[p.substr(0, eq)] = p.substr(eq + 1);
  }
  std::optional<rbhd::Oracle> oracle;
  try {
    oracle.emplace(rbhd::load_model(model_path, overrides));
  } catch (const rbhd::Error& e) {
    std::cerr << "rbhd: " << e.code() << ": " << e.what() << "\n";
    return 2;
  }
  if (op == "query") {
    std::ios::sync_with_stdio(false);  // one answer line per request line, in order; a bad line never stops the stream
    std::cin.tie(nullptr);             // no flush before every read: answers are flushed when the input runs dry
    std::string line, answer;
    while (std::getline(std::cin, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      answer.clear();
      oracle->answer_text(line, answer);
      answer += '\n';
      std::cout.write(answer.data(), static_cast<std::streamsize>(answer.size()));
      if (std::cin.rdbuf()->in_avail() <= 0) std::cout.flush();  // answer at once when the caller waits
    }
    return 0;
  }
  json req{{"op", op}, {"scalar", scalar}};
  if (!mode.empty()) req["mode"] = mode_names(mode);
  if (!from.empty()) req["from"] = mode_names(from);
  if (!to.empty()) req["to"] = mode_names(to);
  if (!q.empty()) req["q"] = numbers(q);
  if (!qd.empty()) req["qd"] = numbers(qd);
  if (!u.empty()) req["u"] = numbers(u);
  if (!t.empty()) req["t"] = t;
  if (explain) req["explain"] = true;
  if (why) req["why"] = true;
  if (op == "simulate") {
    req["until"] = until;
    if (!tol.empty()) req["tol"] = tol;
    if (!max_step.empty()) req["max_step"] = max_step;
    if (!output_step.empty()) req["output_step"] = output_step;
    if (!zeno.empty()) req["zeno"] = zeno;
    if (max_events > 0) req["max_events"] = max_events;
    if (!csv.empty() || !svg.empty()) req["trajectory"] = true;
  }
  if (op == "compare") {
    req["csv"] = candidate;
    for (const auto& [key, value] : {std::pair{"gap_tol", gap_tol}, std::pair{"vel_tol", vel_tol}, std::pair{"tol", compare_tol}})
      if (!value.empty()) req[key] = value;
    if (!svg.empty()) req["trajectory"] = true;
  }
  if (op == "simulate" && (progress || isatty(STDERR_FILENO))) {
    oracle->on_progress([](const std::string& t, std::size_t events) {
      std::cerr << "rbhd simulate: t = " << t << ", " << events << " events so far\n";
    });
  }
  json a = oracle->answer(req);
  if (op == "simulate" && a["ok"].get<bool>()) {
    for (const auto& [path, write] : {std::pair{csv, &rbhd::write_csv}, std::pair{svg, &rbhd::write_svg}}) {
      if (path.empty()) continue;
      std::ofstream file(path);
      if (file) write(file, a, oracle->spec());
      if (!file) {
        std::cerr << "rbhd: cannot write " << path << "\n";
        return 2;
      }
    }
    if (!as_json) a.erase("trajectory");
  }
  if (op == "compare" && a["ok"].get<bool>() && !svg.empty()) {
    std::ofstream file(svg);
    if (file) rbhd::write_compare_svg(file, a, oracle->spec());
    if (!file) {
      std::cerr << "rbhd: cannot write " << svg << "\n";
      return 2;
    }
    if (!as_json) a.erase("trajectory");
  }
  if (op == "compare" && a["ok"].get<bool>() && !as_json) {
    rbhd::print_compare(std::cout, a, oracle->spec().K);
    return a["verdict"] == "agrees" ? 0 : 1;
  }
  if (as_json) {
    std::cout << a.dump() << "\n";
  } else if (a["ok"].get<bool>()) {
    print_text(op, a, oracle->spec().K, oracle->spec().polyhedral());
    if (explain || why) rbhd::print_explanation(std::cout, op, a, oracle->spec().K);
  } else {
    std::cerr << "rbhd: " << a["error"]["code"].get<std::string>() << ": " << a["error"]["message"].get<std::string>() << "\n";
  }
  // An execution that stopped on a failure (step_failure, instantaneous_cycle) is not an answer: exit 1.
  if (op == "simulate" && a["ok"].get<bool>()) {
    const std::string status = a["status"].get<std::string>();
    return status == "step_failure" || status == "instantaneous_cycle" ? 1 : 0;
  }
  if (op == "compare" && a["ok"].get<bool>()) return a["verdict"] == "agrees" ? 0 : 1;  // like diff(1)
  if (a["ok"].get<bool>()) return 0;
  return rbhd::is_query_error(a["error"]["code"].get<std::string>()) ? 1 : 2;
}
