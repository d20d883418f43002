// The compare op (rbhd/compare/compare.hpp, docs/protocol.md §4 compare): a candidate trajectory, from
// "csv" (a file) or "rows" (with optional "columns"), against rbhd's execution from its first state.
// Its request has arrays of arrays, so it is read from the JSON tree only (the fast reader passes it on).
#include "oracle/context.hpp"

#include "rbhd/compare/compare.hpp"

namespace rbhd::oracle {

namespace {

json mode_json(const ConstraintSet& K, Mode I) {
  json a = json::array();
  for (auto k : I.indices()) a.push_back(K[k].name);
  return a;
}

json vec_json(const Vec<double>& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json error_json(const StateError& e, const std::vector<std::string>& coordinates) {
  json per = json::object();
  const std::size_t n = coordinates.size();
  for (std::size_t j = 0; j < 2 * n; ++j) per[(j < n ? "q_" : "qd_") + coordinates[j % n]] = e.per_component[j];
  return json{{"relative", e.max}, {"t", e.t}, {"component", e.component}, {"per_coordinate", per}};
}

/// The candidate of a request: "csv": path, or "rows": [[…]] with "columns" (default t, q_…, qd_…).
CandidateTrajectory candidate(const ModelSpec& spec, const JsonRequest& r) {
  const json* csv = r.field("csv");
  const json* rows = r.field("rows");
  RBHD_THROW_UNLESS((csv == nullptr) != (rows == nullptr), "usage", "compare needs \"csv\" (a file) or \"rows\", one of them");
  if (csv) {
    RBHD_THROW_UNLESS(csv->is_string(), "parse_error", "compare: \"csv\" is the path of a CSV file");
    return read_candidate_csv(spec, csv->get<std::string>());
  }
  std::vector<std::string> header;
  if (const json* columns = r.field("columns")) {
    RBHD_THROW_UNLESS(columns->is_array(), "parse_error", "compare: \"columns\" is an array of column names");
    for (const auto& c : *columns) {
      RBHD_THROW_UNLESS(c.is_string(), "parse_error", "compare: \"columns\" holds names (strings)");
      header.push_back(c.get<std::string>());
    }
  } else {
    header.push_back("t");
    for (const auto& c : spec.coordinates) header.push_back("q_" + c);
    for (const auto& c : spec.coordinates) header.push_back("qd_" + c);
  }
  RBHD_THROW_UNLESS(rows->is_array(), "parse_error", "compare: \"rows\" is an array of rows (arrays of numbers)");
  std::vector<std::vector<std::string>> cells_of_rows;
  std::vector<std::string> where;
  for (std::size_t i = 0; i < rows->size(); ++i) {
    const json& row = (*rows)[i];
    RBHD_THROW_UNLESS(row.is_array(), "parse_error", "compare: rows[" << i << "] is not an array");
    std::vector<std::string> cells;
    for (const auto& x : row) cells.push_back(x.is_null() ? std::string() : x.is_string() ? x.get<std::string>() : x.dump());
    cells_of_rows.push_back(std::move(cells));
    where.push_back("rows[" + std::to_string(i) + "]");
  }
  return candidate_from_cells(spec, header, cells_of_rows, "rows", where);
}

double number_or(const JsonRequest& r, const char* key, double otherwise) { return r.has(key) ? r.scalar<double>(key) : otherwise; }

json answer(const Comparison& a, const ModelSpec& spec, const CompareOptions& o, bool trajectory_input, const CandidateTrajectory* trajectory) {
  const ConstraintSet& K = spec.K;
  json events = json::array(), extra = json::array(), resets = json::array(), forces = json::array();
  for (const auto& e : a.events) {
    json x{{"t_reference", e.t_reference}, {"from", mode_json(K, e.from)}, {"to", mode_json(K, e.to)}, {"cause", e.cause},
           {"missing", !e.t_candidate.has_value()}, {"unresolved", e.unresolved}, {"t_candidate", nullptr}, {"dt", nullptr},
           {"constraint", e.constraint ? json(K[*e.constraint].name) : json()}};
    if (e.t_candidate) x["t_candidate"] = *e.t_candidate, x["dt"] = *e.t_candidate - e.t_reference;
    events.push_back(std::move(x));
  }
  for (const auto& e : a.extra_events)
    extra.push_back({{"t", e.t}, {"row", e.row + 1}, {"from", mode_json(K, e.from)}, {"to", mode_json(K, e.to)}, {"bounce", e.bounce}});
  std::size_t violations = 0;
  for (const auto& rc : a.resets) {
    if (!rc.violation) continue;
    ++violations;
    resets.push_back({{"t", rc.t}, {"row", rc.row + 1}, {"qd_minus", vec_json(rc.qd_minus)}, {"expected_qd_plus", vec_json(rc.expected)},
                      {"candidate_qd_plus", vec_json(rc.candidate)}, {"error", rc.error}});
  }
  for (const auto& f : a.force_violations)
    forces.push_back({{"t", f.t}, {"row", f.row + 1}, {"constraint", K[f.constraint].name}, {"kind", f.kind}, {"value", f.value}});
  json pen{{"depth", a.penetration.depth < 0 ? -a.penetration.depth : 0.0}, {"t", a.penetration.t}, {"row", a.penetration.row + 1},
           {"constraint", a.penetration.constraint ? json(K[*a.penetration.constraint].name) : json()}};
  json gains = json::array();
  for (const auto& [t, g] : a.energy.at_events) gains.push_back({{"t", t}, {"gain", g}});
  json energy{{"available", a.energy.available}, {"max_gain", a.energy.max_gain}, {"t", a.energy.t}, {"at_events", gains}};
  json out{{"verdict", a.agrees ? "agrees" : "differs"},
           {"difference", a.agrees ? json() : json(a.verdict)},
           {"differences", a.differences},
           {"events", events},
           {"extra_events", extra},
           {"max_state_error", {{"total", error_json(a.error_total, spec.coordinates)},
                                {"before_first_difference", error_json(a.error_before, spec.coordinates)},
                                {"first_difference_t", a.first_discrepancy ? json(*a.first_discrepancy) : json()}}},
           {"max_penetration", pen},
           {"energy", energy},
           {"impacts_checked", a.resets.size()},
           {"reset_violations", resets},
           {"force_violations", forces},
           {"start", {{"mode", mode_json(K, a.start_mode)}, {"projection", a.start_projection},
                      {"contact_sets", a.candidate_modes ? "candidate" : "inferred"}}},
           {"reference", {{"status", to_string(a.reference.status)}, {"t", a.reference.t}, {"events", a.reference.events.size()},
                          {"input", trajectory_input ? "candidate" : "constant"}}},
           {"tolerances", {{"gap_tol", o.gap_tol}, {"vel_tol", a.vel_tol}, {"tol", o.tol}}}};
  if (trajectory) {
    json rows = json::array();
    for (std::size_t i = 0; i < a.reference_at_rows.size(); ++i) {
      const auto& x = a.reference_at_rows[i];
      rows.push_back({{"t", trajectory->t[i]}, {"q_candidate", vec_json(trajectory->x[i].q)},
                      {"q_reference", x.q.size() ? vec_json(x.q) : json()},
                      {"gaps_reference", x.q.size() ? vec_json(a.reference_gaps[i]) : json()},
                      {"gaps_candidate", vec_json(a.candidate_gaps[i])}});
    }
    out["trajectory"] = rows;
  }
  return out;
}

/// A JSON tree to a writer, value by value (object keys are already in increasing byte order).
void write_tree(const json& v, AnswerWriter& w) {
  switch (v.type()) {
    case json::value_t::object:
      w.begin_object();
      for (const auto& [k, x] : v.items()) {
        w.key(std::string_view(k));
        write_tree(x, w);
      }
      w.end_object();
      break;
    case json::value_t::array:
      w.begin_array();
      for (const auto& x : v) write_tree(x, w);
      w.end_array();
      break;
    case json::value_t::string: w.string(v.get_ref<const std::string&>()); break;
    case json::value_t::boolean: w.boolean(v.get<bool>()); break;
    case json::value_t::number_integer: w.integer(v.get<std::int64_t>()); break;
    case json::value_t::number_unsigned: w.unsigned_integer(v.get<std::uint64_t>()); break;
    case json::value_t::number_float: w.real(v.get<double>()); break;
    default: w.null();
  }
}

}  // namespace

template <class S> void compare_op(Context& c, const JsonRequest& r, AnswerWriter& w) {
  if constexpr (!std::is_same_v<S, double>) {
    throw Error("not_supported", "compare runs its reference in double (the candidate's digits are doubles): use scalar double");
  } else {
    const CandidateTrajectory cand = candidate(c.spec, r);
    CompareOptions o;
    if (r.has("mode")) o.mode = r.mode(c.spec.K, "mode");
    o.gap_tol = number_or(r, "gap_tol", o.gap_tol);
    o.vel_tol = number_or(r, "vel_tol", o.vel_tol);
    o.tol = number_or(r, "tol", o.tol);
    RBHD_THROW_UNLESS(o.gap_tol >= 0 && o.vel_tol >= 0 && o.tol > 0, "usage", "compare: gap_tol and vel_tol must be ≥ 0, tol > 0");
    // The input u(t): the candidate's own (its u_ columns), else the request's constant u.
    RBHD_THROW_UNLESS(cand.u.empty() || !r.has("u"), "usage",
                      "compare: the candidate gives its input per row (u_ columns); \"u\" (--u) is not used with it");
    const Vec<double> u0 = r.vector<double>("u", c.spec.p(), true);  // constant; compare reads no "t"
    const std::shared_ptr<const CandidateTrajectory> given =
        cand.u.empty() ? nullptr : std::make_shared<const CandidateTrajectory>(cand);
    const InputFunction<double> u_of = [u0, given](const double& t) { return given ? candidate_input(*given, t) : u0; };
    bool conservative = c.spec.p() == 0;
    for (const auto& f : c.spec.forces) conservative = conservative && (f.text().empty() || f.text() == "0");
    c.with_model<double>([&](const auto& model) {
      CompareModel m;
      m.K = &c.spec.K;
      m.coordinates = c.spec.coordinates;
      m.snapshot = [&model, u_of](double t, const State<double>& x) { return snapshot(model, x, Input<double>{t, u_of(t)}); };
      if (conservative) {
        auto e = std::make_shared<ExpressionModel<double>>(c.spec);
        m.potential = [e](const Vec<double>& q) { return e->potential(q); };
      }
      m.simulate = [&model, &c, u_of, given](Mode I, const State<double>& x0, double t0, double until) {
        SimulationOptions<double> so;
        so.zeno = ZenoPolicy::continue_past;
        // Ground truth: ill-conditioned roots to the last digit, under a constant input. A per-row input
        // is piecewise linear, and Bulirsch–Stoer in mp50 crawls over each kink of it (a minute for the
        // test's 400 rows): its roots are the dense output's.
        if (!given) so.refine = refinement_in_mp50(c, u_of);
        return simulate(model, I, x0, u_of, until, so, t0);
      };
      write_tree(answer(compare(m, cand, o), c.spec, o, !cand.u.empty(), r.flag("trajectory", false) ? &cand : nullptr), w);
    });
  }
}

template void compare_op<double>(Context&, const JsonRequest&, AnswerWriter&);
template void compare_op<mp50>(Context&, const JsonRequest&, AnswerWriter&);
template void compare_op<mp100>(Context&, const JsonRequest&, AnswerWriter&);
template void compare_op<rational>(Context&, const JsonRequest&, AnswerWriter&);

}  // namespace rbhd::oracle
