// rbhd — the command line (docs/protocol.md §3): `rbhd <command> MODEL.json [options]`.
// Every command builds one oracle request (docs/protocol.md §4) and prints its answer, as text for
// people (the chapter's notation, src/cli/text.cpp) or, with --json, the JSON line.
#include "cli/text.hpp"
#include "rbhd/io/figure.hpp"
#include "rbhd/io/oracle.hpp"
#include "rbhd/io/plot.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <unistd.h>
#include <iostream>
#include <sstream>
#include <string_view>

using json = nlohmann::json;

namespace rbhd {
int run_scenarios(const std::string& action, const std::vector<std::string>& args, bool as_json);  // src/cli/scenarios.cpp
}

namespace {

json numbers(const std::string& s) {
  json a = json::array();
  for (const auto& n : rbhd::cli::split(s)) a.push_back(n);  // strings: exact in rational
  return a;
}

int run(int argc, char** argv) {
  CLI::App app{"rbhd — rigid-body hybrid dynamics with plastic impact: the oracle"};
  app.require_subcommand(1);
  std::string model_path, scalar = "auto", q, qd, u, t;
  // A mode may come as several words: the shell expands --mode {L,Lt} to --mode L Lt.
  std::vector<std::string> mode, from, to;
  std::vector<std::string> params;
  bool as_json = false, explain = false, why = false;
  const auto common = [&](CLI::App* c) {
    c->add_option("model", model_path, "model file (JSON)")->required();
    c->add_option("--scalar", scalar, "auto (default: rational for modes, transitions and achievable of a polyhedral model, "
                                      "double otherwise), double, mp50, mp100 or rational")
        ->check(CLI::IsMember({"auto", "double", "mp50", "mp100", "rational"}));
    c->add_option("--param", params, "override a parameter: name=value");
    c->add_flag("--json", as_json, "print the JSON-lines answer");
  };
  std::string snap_distance;
  bool snap = false;
  const auto state = [&](CLI::App* c) {
    c->add_option("--q", q, "configuration, comma-separated")->required();
    c->add_option("--qd", qd, "velocity, comma-separated")->required();
    c->add_flag("--snap", snap, "move the state into the mode's domain if it is within --snap-distance: gaps and normal "
                                "velocities within it made zero (a state typed in double, asked in a wider scalar)");
    c->add_option("--snap-distance", snap_distance, "with --snap: the largest move of each component, relative "
                                                    "(default 8·2⁻⁵², 8 ulps of double; docs/protocol.md §4.13)");
  };
  const auto input = [&](CLI::App* c) {
    c->add_option("--u", u, "input, comma-separated");
    c->add_option("--t", t, "time");
  };
  // Only the command asked for is set up (most of a short run's start-up would otherwise be CLI11
  // building all thirteen). Without one first (--help, a misspelt command or none), every command is
  // listed by name and description, which is all the top-level help shows, and set up in full only if
  // the line names it, since CLI11 may then select it (`rbhd --help check` prints check's help).
  const std::string first = argc > 1 ? argv[1] : "";
  static const char* const commands[] = {"modes", "transitions", "check", "query", "achievable", "domain", "flow", "guard",
                                         "reset", "simulate", "compare", "scenarios", "figure"};
  const bool known = std::find(std::begin(commands), std::end(commands), first) != std::end(commands);
  const auto want = [&](const char* name) {
    return known ? first == name : std::find(argv + 1, argv + argc, std::string_view(name)) != argv + argc;
  };
  // The subcommand to set up, or nullptr: not asked for, or only listed.
  const auto command = [&](const char* name, const std::string& what) -> CLI::App* {
    if (known && first != name) return nullptr;
    CLI::App* c = app.add_subcommand(name, what);
    return want(name) ? c : nullptr;
  };
  // What each command answers, with an example (docs/protocol.md §3).
  const std::pair<const char*, const char*> whole[] = {
      {"modes", "the modes 𝒥 (1): the sets of constraints that can be active at once, each with a witness q, and a "
                "Farkas certificate for each excluded one.\n  e.g. rbhd modes examples/models/chapter.json"},
      {"transitions", "Γ (2): the pairs of modes (I, J) with J ⊂ I or I ⊂ J.\n  e.g. rbhd transitions examples/models/chapter.json"},
      {"check", "validates a model: M(q) symmetric positive definite at sample points, derived Jacobians; exit 2 if "
                "invalid.\n  e.g. rbhd check examples/models/bar.json"},
      {"query", "answers JSON-lines requests from stdin, one answer line per request line (docs/protocol.md §4).\n"
                "  e.g. echo '{\"op\":\"modes\"}' | rbhd query examples/models/chapter.json"}};
  for (const auto& [name, what] : whole)
    if (auto* c = command(name, what)) common(c);
  if (want("modes")) app.get_subcommand("modes")->add_flag("--explain", explain, "read each excluded set's Farkas certificate as a sentence");
  if (auto* ach = command("achievable", "Γ̃: the transitions of Γ some state takes under the input u, each with a "
                                     "witness state.\n  e.g. rbhd achievable examples/models/chapter.json --u 0,-10")) {
    common(ach), input(ach);
    ach->add_flag("--why", why, "for each pair of Γ outside Γ̃: the conditions no state meets, with their Farkas certificate");
  }
  const char* mode_help = "the mode: constraint names comma-separated (BL,BLt, or {BL,BLt}, which the shell passes as BL BLt), "
                          "{} for the empty mode; in the chapter's notation (one-character names) also 12 and 0";
  const std::pair<const char*, const char*> at_state[] = {
      {"domain", "whether (q, qd) is in the domain D_I (3), and each condition that fails.\n"
                 "  e.g. rbhd domain examples/models/chapter.json --mode 1 --q 0,0 --qd 0,1"},
      {"flow", "the flow F_I (4): q̈ and the contact forces λ of mode I at (q, qd) under u.\n"
               "  e.g. rbhd flow examples/models/chapter.json --mode 1 --q 0,1 --qd 1,0 --u 0,10"},
      {"guard", "the guard (5)-(8): the modes the state goes to from mode I, impulsive or not, with P̂ or λ.\n"
                "  e.g. rbhd guard examples/models/chapter.json --mode 1 --q -1,1 --qd -5,0"}};
  for (const auto& [name, what] : at_state) {
    auto* c = command(name, what);
    if (!c) continue;
    common(c), state(c), c->add_option("--mode", mode, mode_help)->required();
    if (std::string(name) != "domain") input(c);
    if (std::string(name) != "flow")
      c->add_flag("--explain", explain, "every condition with its value and equation (guard: every candidate of the scope)");
  }
  if (auto* rst = command("reset", "the reset R_{I,J} (9): the post-impact velocity qd⁺ and the impulse P̂ into mode "
                                   "J.\n  e.g. rbhd reset examples/models/chapter.json --from 1 --to 4 --q -1,1 --qd -5,0")) {
    common(rst), state(rst);
    rst->add_option("--from", from, std::string("the mode before the impact; ") + mode_help)->required();
    rst->add_option("--to", to, "the mode after it, as --from")->required();
    rst->add_flag("--explain", explain, "the preconditions, and whether the state is in G_{I,J} (then --u, --t: the guard's input)");
    input(rst);
  }
  std::string until, tol, max_step, output_step, csv, svg, zeno;
  std::size_t max_events = 0;
  bool progress = false, no_refine = false;
  if (auto* sim = command("simulate", "the hybrid execution from (mode, q, qd) until --until: its events, arcs and final "
                                      "state.\n  e.g. rbhd simulate examples/models/chapter.json --mode {} --q 0,0 --qd 1,0 "
                                      "--u 0,-10 --until 20")) {
    common(sim), state(sim), input(sim);
    sim->add_option("--mode", mode, std::string("the initial mode: ") + mode_help)->required();
    sim->add_option("--until", until, "final time")->required();
    sim->add_option("--tol", tol, "integration tolerance (default 1e-15 double, 1e-47 mp50, 1e-97 mp100)");
    sim->add_option("--zeno", zeno, "at accumulating impacts: stop (default) or continue past t∞ from the limit")
        ->check(CLI::IsMember({"stop", "continue"}));
    sim->add_flag("--no-refine", no_refine, "double: keep ill-conditioned event roots as located, without asking them again in mp50");
    sim->add_flag("--progress", progress, "print the time reached and the events so far to stderr (default when stderr is a terminal)");
    sim->add_option("--max-step", max_step, "largest integration step");
    sim->add_option("--max-events", max_events, "stop with step_failure after this many events (default 100000)");
    sim->add_option("--output-step", output_step, "spacing of the dense output points (--csv, --svg; with --svg alone the run's span / 240)");
    sim->add_option("--csv", csv, "write the trajectory (t, j, mode, q, qd, λ, gaps) to this file");
    sim->add_option("--svg", svg, "draw the execution to this SVG file");
  }
  std::string candidate, gap_tol, vel_tol, compare_tol;
  if (auto* cmp = command("compare", "another simulator's trajectory (CSV) against rbhd's execution from its first state: "
                                     "events matched, state error, penetration, energy; exit 1 if they differ.\n"
                                     "  e.g. rbhd compare examples/models/ball.json ball.csv")) {
    common(cmp);
    cmp->add_option("candidate", candidate, "the candidate trajectory: CSV with columns t, q_<coordinate>…, qd_<coordinate>…")->required();
    cmp->add_option("--mode", mode, "the candidate's first mode (default: read from its first row); one word: BL,BLt")
        ->expected(1);  // not more: the candidate file follows
    cmp->add_option("--u", u, "input, comma-separated");
    cmp->add_option("--gap-tol", gap_tol, "a gap within this is touching (default 1e-6)");
    cmp->add_option("--vel-tol", vel_tol, "a velocity within this is zero (default gap-tol / median row spacing)");
    cmp->add_option("--tol", compare_tol, "agreement tolerance, relative (default 1e-9)");
    cmp->add_option("--svg", svg, "draw the reference and the candidate overlaid to this SVG file");
  }
  std::string figure_kind;
  if (auto* fig = command("figure", "for a planar polyhedral model: the plane of velocities qd⁻ (velocity) or of inputs u at "
                                    "rest (input) cut into the cones where the guard (5) of mode I at q has one answer, which "
                                    "qd⁻ (u) go to which mode; exact, in rational.\n  e.g. rbhd figure examples/models/chapter.json "
                                    "velocity --mode 0 --q -1,1 --svg corner.svg")) {
    fig->add_option("model", model_path, "model file (JSON)")->required();
    fig->add_option("kind", figure_kind, "velocity (the plane of qd⁻) or input (the plane of u, with qd = 0)")
        ->required()->check(CLI::IsMember({"velocity", "input"}));
    fig->add_option("--mode", mode, mode_help)->required();
    fig->add_option("--q", q, "configuration, comma-separated (a corner: where two walls touch)")->required();
    fig->add_option("--u", u, "velocity: the input, comma-separated (default 0)");
    fig->add_option("--t", t, "time");
    fig->add_option("--param", params, "override a parameter: name=value");
    fig->add_option("--svg", svg, "draw the figure to this SVG file");
    fig->add_flag("--json", as_json, "print the figure's regions as JSON");
  }
  std::string scenario_action;
  std::vector<std::string> scenario_args;
  if (auto* scen = command("scenarios", "the reference scenario suite (no model): list [--json], export DIR, check [NAME…]; "
                                       "check re-runs each and exits 1 if one is not reproduced.\n  e.g. rbhd scenarios list")) {
    scen->add_option("action", scenario_action, "list, export or check")->required()->check(CLI::IsMember({"list", "export", "check"}));
    scen->add_option("args", scenario_args, "export: the directory; check: scenario names (default all)");
    scen->add_flag("--json", as_json, "list as JSON");
  }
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
  try {
    const rbhd::ConstraintSet& K = oracle->spec().K;
    const auto words = [](const std::vector<std::string>& w) {
      std::string s;
      for (const auto& x : w) s += (s.empty() ? "" : ",") + x;
      return s;
    };
    if (!mode.empty()) req["mode"] = rbhd::cli::mode_names(K, "--mode", words(mode));
    if (!from.empty()) req["from"] = rbhd::cli::mode_names(K, "--from", words(from));
    if (!to.empty()) req["to"] = rbhd::cli::mode_names(K, "--to", words(to));
  } catch (const rbhd::Error& e) {
    std::cerr << "rbhd: " << e.code() << ": " << e.what() << "\n";
    return 2;
  }
  if (!q.empty()) req["q"] = numbers(q);
  if (!qd.empty()) req["qd"] = numbers(qd);
  if (!u.empty()) req["u"] = numbers(u);
  if (!t.empty()) req["t"] = t;
  if (explain) req["explain"] = true;
  if (why) req["why"] = true;
  if (snap) req["snap"] = true;
  if (!snap_distance.empty()) req["snap_distance"] = snap_distance;
  if (op == "simulate") {
    req["until"] = until;
    if (!tol.empty()) req["tol"] = tol;
    if (!max_step.empty()) req["max_step"] = max_step;
    if (!output_step.empty()) {
      req["output_step"] = output_step;
    } else if (!svg.empty() && csv.empty()) {  // a picture: evenly spaced instants for the strobe, 240 over the run
      char* end = nullptr;
      const double span = std::strtod(until.c_str(), &end) - (t.empty() ? 0.0 : std::strtod(t.c_str(), nullptr));
      if (end && *end == '\0' && span > 0) req["output_step"] = span / 240;
    }
    if (!zeno.empty()) req["zeno"] = zeno;
    if (no_refine) req["refine"] = false;
    if (max_events > 0) req["max_events"] = max_events;
    if (!csv.empty() || !svg.empty()) req["trajectory"] = true;
  }
  if (op == "compare") {
    req["csv"] = candidate;
    for (const auto& [key, value] : {std::pair{"gap_tol", gap_tol}, std::pair{"vel_tol", vel_tol}, std::pair{"tol", compare_tol}})
      if (!value.empty()) req[key] = value;
    if (!svg.empty()) req["trajectory"] = true;
  }
  if (op == "figure") {
    req["kind"] = figure_kind;
    json fig;
    try {
      fig = rbhd::figure(*oracle, req);
    } catch (const rbhd::Error& e) {
      std::cerr << "rbhd: " << e.code() << ": " << e.what() << "\n";
      return rbhd::cli::error_exit_code(e.code());
    }
    if (!svg.empty()) {
      std::ofstream file(svg);
      if (file) rbhd::write_figure_svg(file, fig, oracle->spec());
      if (!file) {
        std::cerr << "rbhd: cannot write " << svg << "\n";
        return 2;
      }
    }
    fig["ok"] = true;
    if (as_json) std::cout << fig.dump() << "\n";
    else rbhd::cli::print_text(op, fig, oracle->spec().K, true);
    return 0;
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
    rbhd::cli::print_text(op, a, oracle->spec().K, oracle->spec().polyhedral());
    if (explain || why) rbhd::print_explanation(std::cout, op, a, oracle->spec().K);
  } else {
    std::cerr << "rbhd: " << a["error"]["code"].get<std::string>() << ": " << a["error"]["message"].get<std::string>() << "\n";
  }
  return rbhd::cli::exit_code(op, a);
}

}  // namespace

/// Every command (run). An rbhd::Error that escapes a command's own handling exits with its code's
/// exit code; any other exception is a failed internal invariant (std::logic_error from RBHD_DEMAND,
/// rbhd/core/error.hpp): internal_error, exit code 3 (docs/protocol.md §6), never an answer.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const rbhd::Error& e) {
    std::cerr << "rbhd: " << e.code() << ": " << e.what() << "\n";
    return rbhd::cli::error_exit_code(e.code());
  } catch (const std::exception& e) {
    std::cerr << "rbhd: internal_error: " << e.what() << "\n";
    return 3;
  }
}
