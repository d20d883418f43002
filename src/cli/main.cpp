// rbhd — the command line (docs/protocol.md §3): `rbhd <command> MODEL.json [options]`.
// Every command builds one oracle request (docs/protocol.md §4) and prints its answer, as text for
// people (the chapter's notation, src/cli/text.cpp) or, with --json, the JSON line.
#include "cli/text.hpp"
#include "rbhd/io/figure.hpp"
#include "rbhd/io/operations.hpp"
#include "rbhd/io/oracle.hpp"
#include "rbhd/io/plot.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <unistd.h>
#include <iostream>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

using json = nlohmann::json;

namespace rbhd {
int run_scenarios(const std::string& action, const std::vector<std::string>& args, bool as_json);  // src/cli/scenarios.cpp
}

namespace {

using rbhd::Op;

// The commands of the command line that are not ops (those are the registry's,
// rbhd/io/operations.hpp), each listed by --help after the op named.
constexpr std::string_view query = "query", figure = "figure", scenarios = "scenarios";
struct Command {
  std::string_view name;
  const char* description;
  Op after;
};
const Command own_commands[] = {
    {query, "answers JSON-lines requests from stdin, one answer line per request line (docs/protocol.md §4).\n"
            "  e.g. echo '{\"op\":\"modes\"}' | rbhd query examples/models/chapter.json", Op::check},
    {figure, "for a planar polyhedral model: the plane of velocities qd⁻ (velocity) or of inputs u at rest (input) cut into "
             "the cones where the guard (5) of mode I at q has one answer, which qd⁻ (u) go to which mode; exact, in "
             "rational.\n  e.g. rbhd figure examples/models/chapter.json velocity --mode 0 --q -1,1 --svg corner.svg", Op::compare},
    {scenarios, "the reference scenario suite (no model): list [--json], export DIR, check [NAME…]; check re-runs each and "
                "exits 1 if one is not reproduced.\n  e.g. rbhd scenarios list", Op::compare}};

/// "modes, transitions and achievable": the set-valued ops, for which "auto" may mean rational.
std::string set_valued_ops() {
  std::vector<std::string_view> names;
  for (const rbhd::Operation& o : rbhd::operations())
    if (o.set_valued) names.push_back(o.name);
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + std::string(names[i]);
  return s;
}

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
  const std::string scalar_help =
      "auto (default: rational for " + set_valued_ops() + " of a polyhedral model, double otherwise), double, mp50, mp100 or rational";
  const auto common = [&](CLI::App* c) {
    c->add_option("model", model_path, "model file (JSON)")->required();
    c->add_option("--scalar", scalar, scalar_help)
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
  // The commands are the registry's ops (rbhd/io/operations.hpp), each followed by the commands of
  // the command line alone that are listed after it.
  const std::string first = argc > 1 ? argv[1] : "";
  bool known = false;
  for (const rbhd::Operation& o : rbhd::operations()) known = known || first == o.name;
  for (const Command& c : own_commands) known = known || first == c.name;
  const auto want = [&](std::string_view name) {
    return known ? first == name : std::find(argv + 1, argv + argc, name) != argv + argc;
  };
  std::vector<std::pair<std::string_view, CLI::App*>> set_up;  // the commands set up in full
  const auto add = [&](std::string_view name, const std::string& what) {
    if (known && first != name) return;
    CLI::App* c = app.add_subcommand(std::string(name), what);
    if (want(name)) set_up.emplace_back(name, c);
  };
  for (const rbhd::Operation& o : rbhd::operations()) {
    add(o.name, o.description());  // what it answers, with an example (docs/protocol.md §3)
    for (const Command& c : own_commands)
      if (c.after == o.op) add(c.name, c.description);
  }
  // The subcommand to set up, or nullptr: not asked for, or only listed.
  const auto command = [&](std::string_view name) -> CLI::App* {
    for (const auto& [n, c] : set_up)
      if (n == name) return c;
    return nullptr;
  };
  const auto op_command = [&](Op op) { return command(rbhd::operation(op).name); };
  for (Op op : {Op::modes, Op::transitions, Op::check})
    if (auto* c = op_command(op)) common(c);
  if (auto* c = command(query)) common(c);
  if (auto* c = op_command(Op::modes)) c->add_flag("--explain", explain, "read each excluded set's Farkas certificate as a sentence");
  if (auto* ach = op_command(Op::achievable)) {
    common(ach), input(ach);
    ach->add_flag("--why", why, "for each pair of Γ outside Γ̃: the conditions no state meets, with their Farkas certificate");
  }
  const char* mode_help = "the mode: constraint names comma-separated (BL,BLt, or {BL,BLt}, which the shell passes as BL BLt), "
                          "{} for the empty mode; in the chapter's notation (one-character names) also 12 and 0";
  for (Op op : {Op::domain, Op::flow, Op::guard}) {
    auto* c = op_command(op);
    if (!c) continue;
    common(c), state(c), c->add_option("--mode", mode, mode_help)->required();
    if (op != Op::domain) input(c);
    if (op != Op::flow)
      c->add_flag("--explain", explain, "every condition with its value and equation (guard: every candidate of the scope)");
  }
  if (auto* rst = op_command(Op::reset)) {
    common(rst), state(rst);
    rst->add_option("--from", from, std::string("the mode before the impact; ") + mode_help)->required();
    rst->add_option("--to", to, "the mode after it, as --from")->required();
    rst->add_flag("--explain", explain, "the preconditions, and whether the state is in G_{I,J} (then --u, --t: the guard's input)");
    input(rst);
  }
  std::string until, tol, max_step, output_step, csv, svg, zeno;
  std::size_t max_events = 0;
  bool progress = false, no_refine = false;
  if (auto* sim = op_command(Op::simulate)) {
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
  if (auto* cmp = op_command(Op::compare)) {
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
  if (auto* fig = command(figure)) {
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
  if (auto* scen = command(scenarios)) {
    scen->add_option("action", scenario_action, "list, export or check")->required()->check(CLI::IsMember({"list", "export", "check"}));
    scen->add_option("args", scenario_args, "export: the directory; check: scenario names (default all)");
    scen->add_flag("--json", as_json, "list as JSON");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help succeeds; every usage error is exit code 2
  }
  const std::string name = app.get_subcommands().front()->get_name();
  if (name == scenarios) return rbhd::run_scenarios(scenario_action, scenario_args, as_json);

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
  if (name == query) {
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
  // The op (none for figure, which asks the guard many times).
  std::optional<Op> op;
  if (const rbhd::Operation* o = rbhd::find_operation(name)) op = o->op;
  json req{{"op", name}, {"scalar", scalar}};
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
  if (op == Op::simulate) {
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
  if (op == Op::compare) {
    req["csv"] = candidate;
    for (const auto& [key, value] : {std::pair{"gap_tol", gap_tol}, std::pair{"vel_tol", vel_tol}, std::pair{"tol", compare_tol}})
      if (!value.empty()) req[key] = value;
    if (!svg.empty()) req["trajectory"] = true;
  }
  if (name == figure) {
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
    else rbhd::cli::print_figure(fig, oracle->spec().K);
    return 0;
  }
  if (op == Op::simulate && (progress || isatty(STDERR_FILENO))) {
    oracle->on_progress([](const std::string& t, std::size_t events) {
      std::cerr << "rbhd simulate: t = " << t << ", " << events << " events so far\n";
    });
  }
  json a = oracle->answer(req);
  if (op == Op::simulate && a["ok"].get<bool>()) {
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
  if (op == Op::compare && a["ok"].get<bool>() && !svg.empty()) {
    std::ofstream file(svg);
    if (file) rbhd::write_compare_svg(file, a, oracle->spec());
    if (!file) {
      std::cerr << "rbhd: cannot write " << svg << "\n";
      return 2;
    }
    if (!as_json) a.erase("trajectory");
  }
  if (op == Op::compare && a["ok"].get<bool>() && !as_json) {
    rbhd::print_compare(std::cout, a, oracle->spec().K);
    return a["verdict"] == "agrees" ? 0 : 1;
  }
  if (as_json) {
    std::cout << a.dump() << "\n";
  } else if (a["ok"].get<bool>()) {
    rbhd::cli::print_text(*op, a, oracle->spec().K, oracle->spec().polyhedral());
    if (explain || why) rbhd::print_explanation(std::cout, *op, a, oracle->spec().K);
  } else {
    std::cerr << "rbhd: " << a["error"]["code"].get<std::string>() << ": " << a["error"]["message"].get<std::string>() << "\n";
  }
  return rbhd::cli::exit_code(*op, a);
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
