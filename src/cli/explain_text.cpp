// The explanations of `--explain` (guard, domain, reset, modes) and `achievable --why` for people
// (docs/protocol.md §3; docs/learn.md): the JSON answer's explanation fields, one line each, in the
// chapter's notation (modes by label, each condition with its value and the equation it comes from).
#include "cli/text.hpp"
#include "rbhd/core/constraints.hpp"
#include "rbhd/io/operations.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace rbhd {

namespace {

using json = nlohmann::json;

std::string text(const json& x) { return cli::number_text(x); }

std::string mode(const ConstraintSet& K, const json& names) { return K.label(K.mode(names.get<std::vector<std::string>>())); }

/// "holds  U_4(P̂_4) ≥ 0: 2  (5)", with the trending order when one was read.
void condition(std::ostream& o, const json& c, const char* indent) {
  o << indent << (c["holds"].get<bool>() ? "holds  " : "fails  ") << c["what"].get<std::string>();
  if (!c["value"].is_null()) o << ": " << text(c["value"]);
  if (c["order"].get<int>() > 0) o << ", decided by its trend at order " << c["order"];
  o << "  " << c["equation"].get<std::string>() << "\n";
}

void guard(std::ostream& o, const json& a, const ConstraintSet& K) {
  const bool iv = a["case"] == "impulsive";
  o << "\nwhy " << a["case"].get<std::string>() << " (5):" << (a["why_case"].empty() ? " no normal touches\n" : "\n");
  for (const auto& c : a["why_case"]) condition(o, c, "  ");
  o << "scope {" << mode(K, a["scope"]) << "} by " << (iv ? "(6): the rows whose normal touches" : "(7): the rows whose normal touches, at zero velocity") << "\n";
  for (const auto& r : a["why_scope"])
    o << "  " << r["constraint"].get<std::string>() << (r["in_scope"].get<bool>() ? " in:  " : " out: ") << r["reason"].get<std::string>() << "\n";
  o << "candidates (" << a["candidates"].size() << ", every (J, s) of the scope, each tried; the conditions of (5)):\n";
  for (const auto& c : a["candidates"]) {
    std::string slip;
    for (const auto& [k, v] : c["slip"].items()) slip += (slip.empty() ? " slip " : ", ") + k + " = " + v.dump();
    o << "  " << mode(K, c["mode"]) << slip << ": " << (c["admissible"].get<bool>() ? "admissible" : "rejected") << "\n";
    for (const auto& d : c["conditions"]) condition(o, d, "    ");
    if (!c["note"].get<std::string>().empty()) o << "    (" << c["note"].get<std::string>() << ")\n";
  }
  const int order = a["trend_order"].get<int>();
  if (iv) o << "impulsive: the inequalities of (5) are read as they are (an impact has no trends)\n";
  else if (order == 0) o << "decided at trending order 0: by the quantities themselves (there ⪰ is ≥ and ≻ is >)\n";
  else o << "decided by trends read up to order " << order << "\n";
}

}  // namespace

/// Prints the explanation fields of an answer of `op` (called after the answer's own text).
void print_explanation(std::ostream& o, Op op, const json& a, const ConstraintSet& K) {
  switch (op) {
    case Op::guard: guard(o, a, K); break;
    case Op::domain:
      o << "the conditions of (3):\n";
      for (const auto& c : a["conditions"]) condition(o, c, "  ");
      break;
    case Op::reset:
      o << "preconditions:\n";
      for (const auto& c : a["preconditions"]) condition(o, c, "  ");
      if (a["in_guard"].get<bool>()) o << "the state is in the guard of this transition\n";
      else o << "warning: " << a["warning"].get<std::string>() << "\n";
      break;
    case Op::modes:
      for (const auto& e : a["excluded"])
        if (e.contains("sentence")) o << "  " << mode(K, e["normals"]) << " ∉ 𝒥: " << e["sentence"].get<std::string>() << "\n";
      break;
    case Op::achievable:
      if (!a.contains("not_achievable")) break;
      o << "not achievable (" << a["not_achievable"].size() << "):\n";
      for (const auto& n : a["not_achievable"])
        o << "  (" << mode(K, n["from"]) << "," << mode(K, n["to"]) << "): " << n["reason"].get<std::string>() << "\n";
      break;
    case Op::transitions:
    case Op::flow:
    case Op::simulate:
    case Op::check:
    case Op::compare: break;  // no explanation fields
  }
}

}  // namespace rbhd
