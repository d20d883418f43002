// The command line's text (docs/protocol.md §3): modes as people write them, read and printed, and
// every answer printed in the chapter's notation.
#include "cli/text.hpp"
#include "rbhd/io/oracle.hpp"

#include <iostream>
#include <sstream>

namespace rbhd::cli {

using json = nlohmann::json;

int error_exit_code(const std::string& code) {
  if (code == "internal_error") return 3;
  return is_query_error(code) ? 1 : 2;
}

int exit_code(Op op, const json& a) {
  if (!a["ok"].get<bool>()) return error_exit_code(a["error"]["code"].get<std::string>());
  switch (op) {
    case Op::simulate: {
      const std::string status = a["status"].get<std::string>();
      return status == "step_failure" || status == "instantaneous_cycle" ? 1 : 0;  // a stop on a failure is not an answer
    }
    case Op::compare: return a["verdict"] == "agrees" ? 0 : 1;  // like diff(1)
    case Op::check: return a["valid"].get<bool>() ? 0 : 2;      // an invalid model is a model error
    case Op::modes:
    case Op::transitions:
    case Op::achievable:
    case Op::domain:
    case Op::flow:
    case Op::guard:
    case Op::reset: return 0;
  }
  return 0;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> r;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) r.push_back(item);
  return r;
}

/// A mode as people write it: names comma-separated, optionally in braces ("BL,BLt", "{BL,BLt}"),
/// "{}" for the empty mode; in the chapter's notation (every name one character, none "0") also
/// concatenated ("12") and "0" for the empty mode. Returns the constraint names (usage error otherwise).
json mode_names(const ConstraintSet& K, const std::string& option, std::string s) {
  if (s.size() >= 2 && s.front() == '{' && s.back() == '}') s = s.substr(1, s.size() - 2);
  bool chapter = true;
  for (std::size_t i = 0; i < K.size(); ++i) chapter = chapter && K[i].name.size() == 1 && K[i].name != "0";
  json a = json::array();
  if (s.empty() || (chapter && s == "0")) return a;
  const auto known = [&](const std::string& n) {
    for (std::size_t i = 0; i < K.size(); ++i)
      if (K[i].name == n) return true;
    return false;
  };
  for (const auto& n : split(s)) {
    if (known(n)) {
      a.push_back(n);
      continue;
    }
    bool letters = chapter && !n.empty();
    for (char c : n) letters = letters && known(std::string(1, c));
    if (!letters) {
      std::string names;
      for (std::size_t i = 0; i < K.size(); ++i) names += (i ? ", " : "") + K[i].name;
      throw Error("usage", option + " " + s + ": '" + n + "' is not a constraint (" + names +
                                     "); write a mode as names comma-separated, e.g. " + K[0].name + (K.size() > 1 ? "," + K[1].name : "") +
                                     ", and {} for the empty mode" + (chapter ? " (or, as the chapter does, concatenated, and 0)" : ""));
    }
    for (char c : n) a.push_back(std::string(1, c));
  }
  return a;
}

std::string number_text(const json& x) {
  if (x.is_null()) return "—";
  std::string s = x.is_string() ? x.get<std::string>() : x.dump();
  const std::size_t e = s.find_first_of("eE");
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("0.", 1) >= std::min(e, s.size())) s.erase(0, 1);  // −0, −0.0, −0e+00
  return s;
}

namespace {

std::string label(const ConstraintSet& K, const json& names) {
  std::vector<std::string> n = names.get<std::vector<std::string>>();
  return K.label(K.mode(n));
}

/// A set of constraints (a scope) in braces: "{12}", "{BL,BLt}", "{}".
std::string set_label(const ConstraintSet& K, const json& names) {
  if (names.empty()) return "{}";
  const std::string l = label(K, names);
  return l.front() == '{' ? l : "{" + l + "}";
}

std::string vec_text(const json& a) {
  std::string s = "(";
  for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + number_text(a[i]);
  return s + ")";
}

std::string map_text(const json& o) {
  std::string s;
  for (const auto& [k, v] : o.items()) s += (s.empty() ? "" : ", ") + k + " = " + number_text(v);
  return s.empty() ? "—" : s;
}

/// ", margin m" where the answer has one (not null).
std::string margin_text(const json& x) {
  if (!x.contains("margin") || x["margin"].is_null()) return "";
  return ", margin " + number_text(x["margin"]);
}

}  // namespace

namespace {

void modes_text(std::ostream& o, const json& a, const ConstraintSet& K) {
  const json& modes = a[std::string(operation(Op::modes).name)];  // the set under the op's name
  o << "𝒥 = {";
  for (std::size_t i = 0; i < modes.size(); ++i) o << (i ? ", " : "") << modes[i]["label"].get<std::string>();
  o << "}  (" << a["count"] << " modes" << (a["exact"].get<bool>() ? ", exact" : "") << ", in " << a["scalar"].get<std::string>() << ")\n";
  for (const auto& m : modes) o << "  " << m["label"].get<std::string>() << ": witness q = " << vec_text(m["witness"]["q"]) << "\n";
  for (const auto& e : a["excluded"])
    o << "  excluded: " << label(K, e["normals"])
      << (e.contains("farkas") ? " (Farkas y = " + vec_text(e["farkas"]) + ")" : " (" + e["reason"].get<std::string>() + ")") << "\n";
}

/// Γ (transitions) or Γ̃ (achievable).
void transitions_text(std::ostream& o, Op op, const json& a, const ConstraintSet& K, bool polyhedral) {
  const bool all = op == Op::transitions;
  const json& list = a[std::string(operation(op).name)];  // the set under the op's name
  o << (all ? "Γ" : "Γ̃") << " (" << a["count"] << " transitions"
    << (polyhedral ? "" : all ? ", from the modes' witness search" : ", a lower bound from a witness search")
    << ", in " << a["scalar"].get<std::string>() << "):\n";
  for (const auto& t : list) {
    o << "  " << label(K, t["from"]) << " → " << label(K, t["to"]);
    if (t.contains("case"))
      o << "  " << t["case"].get<std::string>() << ", witness q = " << vec_text(t["witness"]["q"])
        << ", qd = " << vec_text(t["witness"]["qd"]) << margin_text(t);
    o << "\n";
  }
}

void domain_text(std::ostream& o, const json& a) {
  o << (a["in_domain"].get<bool>() ? "in the domain\n" : "not in the domain:\n");
  for (const auto& v : a["violations"])
    o << "  " << v["kind"].get<std::string>() << " of " << v["constraint"].get<std::string>() << " = "
      << number_text(v["value"]) << "\n";
}

void flow_text(std::ostream& o, const json& a) {
  o << "q̈ = " << vec_text(a["qdd"]) << "\nλ: " << map_text(a["lambda"]) << "\nU(λ): " << map_text(a["U"])
    << "\nslip: " << map_text(a["slip"]) << "\nmotion unique: " << a["motion_unique"] << ", force unique: " << a["force_unique"] << "\n";
}

void reset_text(std::ostream& o, const json& a) {
  o << "q = " << vec_text(a["q"]) << "\nqd⁺ = " << vec_text(a["qd"]) << "\nP̂: " << map_text(a["impulse"])
    << "\nmotion unique: " << a["motion_unique"] << ", force unique: " << a["force_unique"] << "\n";
}

void guard_text(std::ostream& o, const json& a, const ConstraintSet& K) {
  const bool iv = a["case"] == "impulsive";
  o << a["case"].get<std::string>() << ", scope " << set_label(K, a["scope"]) << "\nadmissible ("
    << a["admissible"].size() << "):\n";
  for (const auto& c : a["admissible"])
    o << "  " << label(K, c["mode"]) << (c["slip"].empty() ? "" : " slip " + map_text(c["slip"])) << ": "
      << (iv ? "P̂: " : "λ: ") << map_text(c[iv ? "impulse" : "lambda"]) << (iv ? ", qd⁺ = " : ", q̈ = ")
      << vec_text(c[iv ? "qd_plus" : "qdd"]) << (c["force_unique"].get<bool>() ? "" : " (force not unique)")
      << margin_text(c) << "\n";
  if (a["admissible"].empty()) o << "  none: no admissible mode (inconsistent)\n";
  o << "stays: " << (a["stays"].get<bool>() ? "yes" : "no") << ", outlet: " << (a["outlet"].get<bool>() ? "yes" : "no") << "\n";
  const int order = a["trend_order"].get<int>();
  if (order > 0 || !a["trend_decided"].get<bool>())
    o << "trends read to order " << order
      << (a["trend_decided"].get<bool>() ? "" : "; still zero there, so the answer is provisional") << "\n";
}

void simulate_text(std::ostream& o, const json& a, const ConstraintSet& K) {
  const auto text = [](const json& x) { return number_text(x); };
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
}

void check_text(std::ostream& o, const json& a) {
  o << (a["valid"].get<bool>() ? "valid" : "invalid") << (a["polyhedral"].get<bool>() ? " (polyhedral: exact answers)" : "") << "\n";
  for (const auto& p : a["problems"]) o << "  " << p["code"].get<std::string>() << ": " << p["message"].get<std::string>() << "\n";
  for (const auto& p : a["warnings"]) o << "  warning: " << p["message"].get<std::string>() << "\n";
}

}  // namespace

/// The answer for people, in the chapter's notation (compare's report is print_compare).
void print_text(Op op, const json& a, const ConstraintSet& K, bool polyhedral) {
  std::ostream& o = std::cout;
  if (a.contains("snapped"))  // --snap: the state the answer is about, first
    o << "snapped to q = " << vec_text(a["snapped"]["q"]) << ", qd = " << vec_text(a["snapped"]["qd"])
      << " (moved " << number_text(a["snapped"]["distance"]) << " relative)\n";
  switch (op) {
    case Op::modes: modes_text(o, a, K); break;
    case Op::transitions:
    case Op::achievable: transitions_text(o, op, a, K, polyhedral); break;
    case Op::domain: domain_text(o, a); break;
    case Op::flow: flow_text(o, a); break;
    case Op::reset: reset_text(o, a); break;
    case Op::guard: guard_text(o, a, K); break;
    case Op::simulate: simulate_text(o, a, K); break;
    case Op::check: check_text(o, a); break;
    case Op::compare: break;  // its report is print_compare (src/cli/compare_text.cpp)
  }
}

void print_figure(const json& a, const ConstraintSet& K) {
  std::ostream& o = std::cout;
  const auto answer = [&](const json& it) {
    const json& r = a["answers"][it["answer"].get<std::size_t>()];
    std::string m;
    for (const auto& c : r["admissible"]) m += (m.empty() ? "" : " | ") + label(K, c["mode"]) + (c["slip"].empty() ? "" : " slip " + map_text(c["slip"]));
    const bool stays = r["stays"].get<bool>(), outlet = r["outlet"].get<bool>();
    return (m.empty() ? "none (no admissible mode)" : m) + "  (" + r["case"].get<std::string>() + ", scope " + set_label(K, r["scope"]) +
           (outlet ? ", outlet" : stays ? "" : ", not staying yet not in the outlet (8)") + ")";
  };
  const bool input = a["kind"] == "input";
  o << "the guard of mode " << label(K, a["mode"]) << " at q = " << vec_text(a["q"]) << (input ? ", at rest" : a["u"].empty() ? "" : ", u = " + vec_text(a["u"]))
    << ", touching " << set_label(K, a["touching"]) << ": " << (input ? "the plane of u" : "the plane of qd⁻") << "\n";
  if (a["domain"] == "line") o << "in D_I (3) only along A_I qd⁻ = 0: its two rays\n";
  if (a["domain"] == "point") o << "in D_I (3) only at qd⁻ = 0\n";
  o << (input ? "cones about u₀ = " + vec_text(a["apex"]) + " (no force), " : std::string("")) << "counter-clockwise, exact (rational):\n";
  for (const auto& it : a["items"])
    o << "  " << (it["type"] == "ray"          ? "ray " + vec_text(it["direction"])
           : it["from"] == it["to"] ? std::string("every direction")
                                    : "cone " + vec_text(it["from"]) + " to " + vec_text(it["to"])) << ": "
      << answer(it) << (it.value("constant", true) ? "" : "  (not constant: its samples disagree)") << "\n";
  o << "  " << (input ? "u = u₀" : "qd⁻ = 0") << ": " << answer(a["origin"]) << "\n";
}

}  // namespace rbhd::cli
