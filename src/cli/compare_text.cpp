// The report of `rbhd compare` for people (docs/protocol.md §3 compare): one line per field of the
// JSON answer, in the chapter's notation (modes by label, qd⁻ / qd⁺, the reset (9)).
#include "cli/text.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <ostream>
#include <string>

namespace rbhd {

namespace {

using json = nlohmann::json;

std::string num(const json& x) {
  if (x.is_null()) return "—";
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", x.get<double>());
  return b;
}

std::string vec(const json& a) {
  std::string s = "(";
  for (std::size_t i = 0; i < a.size(); ++i) s += (i ? ", " : "") + num(a[i]);
  return s + ")";
}

std::string mode(const ConstraintSet& K, const json& names) { return K.label(K.mode(names.get<std::vector<std::string>>())); }

}  // namespace

void print_compare(std::ostream& o, const json& a, const ConstraintSet& K) {
  o << "verdict: " << a["verdict"].get<std::string>();
  if (!a["difference"].is_null()) o << " — " << a["difference"].get<std::string>();
  o << "\nstart: mode " << mode(K, a["start"]["mode"]) << " (first state moved " << num(a["start"]["projection"])
    << " onto its manifold; contact sets "
    << (a["start"]["contact_sets"] == "candidate" ? "from its mode column" : "inferred from its rows") << "); reference: " << a["reference"]["status"].get<std::string>() << " at t = " << num(a["reference"]["t"]) << ", "
    << a["reference"]["events"] << " events, under "
    << (a["reference"]["input"] == "candidate" ? "the candidate's input (its u_ columns)" : "the constant input") << "\n";
  o << "events (reference → candidate):" << (a["events"].empty() ? " none" : "") << "\n";
  for (const auto& e : a["events"]) {
    o << "  t = " << num(e["t_reference"]) << "  " << mode(K, e["from"]) << " → " << mode(K, e["to"]) << " (" << e["cause"].get<std::string>()
      << (e["constraint"].is_null() ? "" : " of " + e["constraint"].get<std::string>()) << "): ";
    if (e["missing"].get<bool>()) o << "missing in the candidate\n";
    else if (e["unresolved"].get<bool>()) o << "unresolved: one candidate event at t = " << num(e["t_candidate"]) << " spans it and its neighbours\n";
    else o << "candidate t = " << num(e["t_candidate"]) << ", dt = " << num(e["dt"]) << "\n";
  }
  o << "extra events in the candidate:" << (a["extra_events"].empty() ? " none" : "") << "\n";
  for (const auto& e : a["extra_events"])
    o << "  t = " << num(e["t"]) << " (row " << e["row"] << ")  " << mode(K, e["from"]) << " → " << mode(K, e["to"])
      << (e["bounce"].get<bool>() ? " (a bounce)" : "") << "\n";
  const json& s = a["max_state_error"];
  for (const char* part : {"total", "before_first_difference"}) {
    const json& e = s[part];
    o << "max state error" << (std::string(part) == "total" ? "" : " up to the first difference")
      << (std::string(part) == "total" || s["first_difference_t"].is_null() ? "" : " (t = " + num(s["first_difference_t"]) + ")") << ": "
      << num(e["relative"]) << " relative, in " << e["component"].get<std::string>() << " at t = " << num(e["t"]) << "\n  absolute per coordinate:";
    for (const auto& [k, v] : e["per_coordinate"].items()) o << " " << k << " " << num(v);
    o << "\n";
  }
  const json& p = a["max_penetration"];
  o << "max penetration: " << num(p["depth"]);
  if (!p["constraint"].is_null()) o << " of " << p["constraint"].get<std::string>() << " at t = " << num(p["t"]) << " (row " << p["row"] << ")";
  o << "\n";
  const json& en = a["energy"];
  if (en["available"].get<bool>()) {
    o << "energy: largest gain between rows " << num(en["max_gain"]) << (en["max_gain"].get<double>() > 0 ? " at t = " + num(en["t"]) : "")
      << "; across the candidate's events:";
    for (const auto& g : en["at_events"]) o << " " << num(g["gain"]) << " (t = " << num(g["t"]) << ")";
    o << (en["at_events"].empty() ? " none" : "") << "\n";
  } else {
    o << "energy: not checked (the model has inputs or forces)\n";
  }
  o << "plastic reset (9) at the candidate's impacts: " << a["impacts_checked"] << " checked, " << a["reset_violations"].size()
    << " violated\n";
  for (const auto& r : a["reset_violations"])
    o << "  t = " << num(r["t"]) << " (row " << r["row"] << "): qd⁻ = " << vec(r["qd_minus"]) << ", R(qd⁻) = " << vec(r["expected_qd_plus"])
      << ", candidate qd⁺ = " << vec(r["candidate_qd_plus"]) << ", error " << num(r["error"]) << "\n";
  o << "force violations: " << (a["force_violations"].empty() ? "none" : std::to_string(a["force_violations"].size())) << "\n";
  std::size_t shown = 0;
  for (const auto& f : a["force_violations"]) {
    if (++shown > 10) {
      o << "  …\n";
      break;
    }
    o << "  t = " << num(f["t"]) << " (row " << f["row"] << "): " << f["constraint"].get<std::string>() << " " << f["kind"].get<std::string>()
      << " by " << num(f["value"]) << "\n";
  }
  const json& t = a["tolerances"];
  o << "tolerances: gap " << num(t["gap_tol"]) << ", velocity " << num(t["vel_tol"]) << ", agreement " << num(t["tol"]) << "\n";
}

}  // namespace rbhd
