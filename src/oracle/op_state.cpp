// The ops at one state: domain (3), flow (4), reset (9) and guard (5)–(8). Each reads its request
// fields (docs/protocol.md §4) and writes its answer's fields in key order (src/oracle/codec.hpp).
// A request with several bad fields is answered with the first error in the order each op reads
// them: the mode(s) and slip, then t and u, then q and qd.
#include "oracle/context.hpp"
#include "rbhd/hybrid/answer_cast.hpp"
#include "rbhd/solve/conditioning.hpp"

namespace rbhd::oracle {

/// Conditions of an explanation (rbhd/hybrid/explain.hpp): [{equation, holds, order, strict, value, what}].
template <class S, class W> void write_conditions(W& w, const std::vector<Condition<S>>& conditions) {
  w.begin_array();
  for (const Condition<S>& c : conditions) {
    w.begin_object();
    w.key("equation"), w.string(c.equation);
    w.key("holds"), w.boolean(c.holds);
    w.key("order"), w.integer(c.order);
    w.key("strict"), w.boolean(c.strict);
    w.key("value");
    if (c.value) w.number(*c.value);
    else w.null();
    w.key("what"), w.string(c.what);
    w.end_object();
  }
  w.end_array();
}

template <class S, class R, class W> void domain_op(Context& c, const R& r, W& w) {
  const Mode I = r.mode(c.spec.K, "mode");
  const bool explain = r.flag("explain", false);
  std::vector<Condition<S>> conditions;
  std::optional<Snapped<S>> snapped;
  const auto d = c.with_model<S>([&](const auto& model) {
    const Snapshot<S> x = snapshot(model, c.state<S>(r, model, I, Input<S>{}, snapped));
    if (explain) conditions = explain_domain(x, I);
    return domain(x, I);
  });
  w.begin_object();
  if (explain) w.key("conditions"), write_conditions(w, conditions);
  w.key("in_domain"), w.boolean(d.in_domain);
  write_snapped(w, snapped);
  w.key("violations"), w.begin_array();
  for (const auto& v : d.violations) {
    w.begin_object();
    w.key("constraint"), w.constraint(v.constraint);
    w.key("kind"), w.string(v.kind == DomainViolation<S>::Kind::gap ? "gap" : "velocity");
    w.key("value"), w.number(v.value);
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

template <class S, class R, class W> void flow_op(Context& c, const R& r, W& w) {
  const Mode I = r.mode(c.spec.K, "mode");
  const Slip s = r.slip(c.spec.K);
  std::optional<Snapped<S>> snapped;
  const auto f = c.with_model<S>([&](const auto& model) {
    const Input<S> in = c.input<S>(r);  // before the state: errors are reported in this order
    return flow(model, I, c.state<S>(r, model, I, in, snapped), in, s);
  });
  w.begin_object();
  w.key("U"), by_name(w, c.names, I, f.U);
  w.key("force_unique"), w.boolean(f.force_unique);
  w.key("lambda"), by_name(w, c.names, I, f.lambda);
  w.key("motion_unique"), w.boolean(f.motion_unique);
  w.key("qdd"), numbers(w, f.qdd);
  w.key("slip"), slips(w, c.names, f.slip);
  write_snapped(w, snapped);
  w.end_object();
}

template <class S, class R, class W> void reset_op(Context& c, const R& r, W& w) {
  const Mode I = r.mode(c.spec.K, "from"), J = r.mode(c.spec.K, "to");
  const Slip s = r.slip(c.spec.K);
  const bool explain = r.flag("explain", false);
  ResetExplanation<S> e;
  std::optional<Snapped<S>> snapped;
  const auto R_ = c.with_model<S>([&](const auto& model) {
    // With "explain", the input (t, u) too: the guard of I decides whether the state is in G_{I,J}.
    const Input<S> in = explain ? c.input<S>(r) : Input<S>{};
    const Snapshot<S> x = snapshot(model, c.state<S>(r, model, I, in, snapped), in);
    const ResetResult<S> result = reset(x, I, J, s);
    if (explain) e = explain_reset(x, I, J);
    return result;
  });
  w.begin_object();
  w.key("force_unique"), w.boolean(R_.force_unique);
  w.key("impulse"), by_name(w, c.names, J, R_.impulse);
  if (explain) w.key("in_guard"), w.boolean(e.in_guard);
  w.key("motion_unique"), w.boolean(R_.motion_unique);
  if (explain) w.key("preconditions"), write_conditions(w, e.preconditions);
  w.key("q"), numbers(w, R_.q);
  w.key("qd"), numbers(w, R_.qd);
  w.key("slip"), slips(w, c.names, R_.slip);
  write_snapped(w, snapped);
  if (explain) w.key("warning"), w.string(e.warning);
  w.end_object();
}

/// The guard's answer; "impulse"/"qd_plus" in the impulsive case, "lambda"/"qdd" otherwise.
template <class S, class W>
void write_guard(W& w, const Names& n, const GuardResult<S>& g, const GuardExplanation<S>* e = nullptr,
                 const std::optional<Snapped<S>>& snapped = std::nullopt, std::string_view escalated = {}) {
  const bool iv = g.kind == Case::impulsive;
  w.begin_object();
  w.key("admissible"), w.begin_array();
  for (const Candidate<S>& c : g.admissible) {
    w.begin_object();
    w.key("force_unique"), w.boolean(c.force_unique);
    w.key(iv ? "impulse" : "lambda"), by_name(w, n, c.mode, c.force);
    w.key("margin");
    if (c.margin) w.number(*c.margin);
    else w.null();
    w.key("mode"), names(w, c.mode);
    w.key("motion_unique"), w.boolean(c.motion_unique);
    w.key(iv ? "qd_plus" : "qdd"), numbers(w, c.motion);
    w.key("slip"), slips(w, n, c.slip);
    w.end_object();
  }
  w.end_array();
  if (e) {  // every candidate of the scope with its conditions (rbhd/hybrid/explain.hpp)
    w.key("candidates"), w.begin_array();
    for (const CandidateExplanation<S>& c : e->candidates) {
      w.begin_object();
      w.key("admissible"), w.boolean(c.admissible);
      w.key("conditions"), write_conditions(w, c.conditions);
      w.key("force_unique"), w.boolean(c.force_unique);
      w.key("mode"), names(w, c.mode);
      w.key("note"), w.string(c.note);
      w.key("slip"), slips(w, n, c.slip);
      w.end_object();
    }
    w.end_array();
  }
  w.key("case"), w.string(iv ? "impulsive" : "non-impulsive");
  if (!escalated.empty()) w.key("escalated"), w.string(escalated);
  w.key("in_domain"), w.boolean(true);
  w.key("next"), w.begin_array();
  for (Mode J : g.next) names(w, J);
  w.end_array();
  w.key("outlet"), w.boolean(g.outlet);
  w.key("scope"), names(w, g.scope);
  write_snapped(w, snapped);
  w.key("stays"), w.boolean(g.stays);
  w.key("touching"), names(w, g.touching);
  w.key("trend_decided"), w.boolean(g.decided);
  w.key("trend_order"), w.integer(g.trend_order);
  if (e) {
    w.key("why_case"), write_conditions(w, e->why_case);
    w.key("why_scope"), w.begin_array();
    for (const ScopeRow& row : e->why_scope) {
      w.begin_object();
      w.key("constraint"), w.constraint(row.constraint);
      w.key("equation"), w.string(row.equation);
      w.key("in_scope"), w.boolean(row.in_scope);
      w.key("reason"), w.string(row.reason);
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
}

/// The guard at the request's state in scalar S, explained when asked (rbhd/hybrid/explain.hpp; the
/// answer is then the enumeration's, which is the guard's: tests/properties_guard.cpp).
template <class S, class R>
std::pair<GuardResult<S>, std::optional<GuardExplanation<S>>> guard_at(Context& c, const R& r, Mode I, int order, bool snap,
                                                                        std::optional<Snapped<S>>& snapped) {
  return c.with_model<S>([&](const auto& model) -> std::pair<GuardResult<S>, std::optional<GuardExplanation<S>>> {
    const Input<S> in = c.input<S>(r);
    const Snapshot<S> x = snapshot(model, snap ? c.snapped_state<S>(r, model, I, in, snapped) : c.state<S>(r, model, I, in, snapped), in);
    if (!r.flag("explain", false)) return {guard(x, I, order), std::nullopt};
    GuardExplanation<S> e = explain_guard(x, I, order);
    return {e.result, std::move(e)};
  });
}

template <class S, class R, class W> void guard_op(Context& c, const R& r, W& w) {
  const Mode I = r.mode(c.spec.K, "mode");
  // "max_trend_order": 0 … 64 (default 6, rbhd/hybrid/trend.hpp); errors are reported in the order
  // the fields are read here: max_trend_order, t, u, q, qd.
  const int order = r.has("max_trend_order") ? r.integer_in("max_trend_order", 0, 64) : default_trend_order;
  std::optional<Snapped<S>> snapped;
  ConditioningRecord record;
  auto [g, e] = guard_at<S>(c, r, I, order, false, snapped);
  if constexpr (std::is_same_v<S, double>) {
    // Decided through an elimination whose growth made double's margin coarse: asked again in mp50
    // at the request's own decimals, snapped into D_I as a state typed in double needs
    // (docs/protocol.md §4.14); where mp50 cannot take that state either, no scalar decided it.
    if (record.worst() > coarse_growth) {
      std::optional<Snapped<mp50>> moved;
      std::pair<GuardResult<mp50>, std::optional<GuardExplanation<mp50>>> wide;
      try {
        wide = guard_at<mp50>(c, r, I, order, true, moved);
      } catch (const Error& error) {
        if (error.code() != "state_not_in_domain") throw;
        throw Error("undecided", "guard: double decided it through an elimination that grew by " + rbhd::to_string<double>(record.worst()) +
                                     " (its margin that many times 2^10 eps), and mp50 cannot take the state: " + error.what());
      }
      g = cast_answer<double>(wide.first);
      if (wide.second) e = cast_answer<double>(*wide.second);
      if (moved) snapped = Snapped<double>{{vec_cast<double>(moved->x.q), vec_cast<double>(moved->x.qd)}, static_cast<double>(moved->distance)};
      return write_guard(w, c.names, g, e ? &*e : nullptr, snapped, "mp50");
    }
  }
  write_guard(w, c.names, g, e ? &*e : nullptr, snapped);
}

RBHD_ORACLE_OPS(domain_op)
RBHD_ORACLE_OPS(flow_op)
RBHD_ORACLE_OPS(reset_op)
RBHD_ORACLE_OPS(guard_op)

}  // namespace rbhd::oracle
