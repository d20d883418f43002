// The simulate op (rbhd/hybrid/simulate.hpp): its request options and its answer, in one place.
// A new request option: read it in `options` with the reader's accessors (has, scalar, to_int,
// to_size, flag, text; src/oracle/codec.hpp), e.g. `r.text("zeno", "stop")`. A new answer field:
// write it in `write_simulation` at its place in key order, e.g. "accumulation" just before
// "accumulation_time" (the text writer checks the order in RBHD_CHECKED builds, and test
// Oracle.AnswerTextIsTheAnswerLineDumped compares the text with the tree).
#include "oracle/context.hpp"

namespace rbhd::oracle {

namespace {

/// The request's options: until (required), tol, max_step, output_step, samples, max_events and
/// "trajectory": true for the dense output points.
template <class S, class R> SimulationOptions<S> options(const Context& c, const R& r, S& until) {
  const auto scalar = [&](const char* key, const S& otherwise) { return r.has(key) ? r.template scalar<S>(key) : otherwise; };
  RBHD_THROW_UNLESS(r.has("until"), "dimension_mismatch", "simulate needs \"until\", the final time");
  until = scalar("until", S(0));
  SimulationOptions<S> o;
  o.tol = scalar("tol", S(0));
  o.max_step = scalar("max_step", S(0));
  o.output_step = scalar("output_step", S(0));
  if (r.has("samples")) o.samples = r.to_int("samples");
  if (r.has("max_events")) o.max_events = r.to_size("max_events");
  o.record = r.flag("trajectory", false);
  if (r.has("drift")) o.drift = scalar("drift", S(0));
  if (r.has("zeno_width")) o.zeno_width = scalar("zeno_width", S(0));
  const std::string zeno = r.text("zeno", "stop");
  RBHD_THROW_UNLESS(zeno == "stop" || zeno == "continue", "usage", "simulate: \"zeno\" is \"stop\" or \"continue\", not \"" << zeno << "\"");
  o.zeno = zeno == "stop" ? ZenoPolicy::stop : ZenoPolicy::continue_past;
  RBHD_THROW_UNLESS(!(o.drift < S(0)) && o.zeno_width > S(0), "usage", "simulate: drift must be ≥ 0 and zeno_width > 0");
  if (c.progress) o.progress = [&c](const S& t, std::size_t events) { c.progress(to_string(t), events); };
  RBHD_THROW_UNLESS(!(o.tol < S(0)) && !(o.max_step < S(0)) && !(o.output_step < S(0)) && o.samples >= 1, "usage",
                    "simulate: tol, max_step and output_step must be ≥ 0 and samples ≥ 1");
  return o;
}

template <class W> void mode_and_slip(W& w, const Names& n, Mode I, const Slip& s) {
  w.key("mode"), names(w, I);
  w.key("slip"), slips(w, n, s);
}

/// The answer: events, arcs, status, message, final state, stats, the estimated accumulation time
/// (zeno), the admissible set (ambiguous, no_admissible_mode) and, if recorded, the trajectory.
template <class S, class W>
void write_simulation(W& w, const Names& n, const Simulation<S>& run, bool record, const std::optional<Snapped<S>>& snapped) {
  w.begin_object();
  w.key("accumulation");
  if (run.accumulation) {
    w.begin_object();
    w.key("lower"), w.number(run.accumulation->lower);
    w.key("upper"), w.number(run.accumulation->upper);
    w.end_object();
  } else {
    w.null();
  }
  w.key("accumulation_time");
  if (run.accumulation_time) w.number(*run.accumulation_time);
  else w.null();
  if (run.status == SimulationStatus::ambiguous || run.status == SimulationStatus::no_admissible_mode) {
    w.key("admissible"), w.begin_array();
    for (const auto& c : run.admissible) w.begin_object(), mode_and_slip(w, n, c.mode, c.slip), w.end_object();
    w.end_array();
  }
  w.key("arcs"), w.begin_array();
  for (const auto& a : run.arcs) {
    w.begin_object();
    w.key("j"), w.unsigned_integer(a.j);
    mode_and_slip(w, n, a.mode, a.slip);
    w.key("t0"), w.number(a.t0);
    w.key("t1"), w.number(a.t1);
    w.end_object();
  }
  w.end_array();
  w.key("events"), w.begin_array();
  for (const auto& e : run.events) {
    w.begin_object();
    w.key("case"), w.string(e.kind == Case::impulsive ? "impulsive" : "non-impulsive");
    w.key("cause"), w.string(to_string(e.cause));
    w.key("constraint");
    if (e.constraint) w.constraint(*e.constraint);
    else w.null();
    w.key("from"), names(w, e.from);
    w.key("impulse");
    if (e.impulse.size()) by_name(w, n, e.to, e.impulse);
    else w.begin_object(), w.end_object();
    w.key("j"), w.unsigned_integer(e.j);
    w.key("q"), numbers(w, e.q);
    w.key("qd_minus"), numbers(w, e.qd_minus);
    w.key("qd_plus"), numbers(w, e.qd_plus);
    w.key("slip"), slips(w, n, e.slip);
    w.key("t"), w.number(e.t);
    w.key("to"), names(w, e.to);
    w.end_object();
  }
  w.end_array();
  w.key("final"), w.begin_object();
  w.key("mode"), names(w, run.mode);
  w.key("q"), numbers(w, run.x.q);
  w.key("qd"), numbers(w, run.x.qd);
  w.key("t"), w.number(run.t);
  w.end_object();
  w.key("message"), w.string(run.message);
  write_snapped(w, snapped);
  w.key("stats"), w.begin_object();
  w.key("evaluations"), w.unsigned_integer(run.stats.evaluations);
  w.key("events"), w.unsigned_integer(run.events.size());
  w.key("projections"), w.unsigned_integer(run.stats.projections);
  w.key("refinements"), w.unsigned_integer(run.stats.refinements);
  w.key("steps"), w.unsigned_integer(run.stats.steps);
  w.end_object();
  w.key("status"), w.string(to_string(run.status));
  if (record) {
    w.key("trajectory"), w.begin_array();
    for (const auto& p : run.trajectory) {
      w.begin_object();
      w.key("gaps"), numbers(w, p.gaps);
      w.key("j"), w.unsigned_integer(p.j);
      w.key("lambda"), by_name(w, n, p.mode, p.lambda);
      w.key("mode"), names(w, p.mode);
      w.key("q"), numbers(w, p.q);
      w.key("qd"), numbers(w, p.qd);
      w.key("t"), w.number(p.t);
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
}

}  // namespace

RootRefinement<double> refinement_in_mp50(Context& c, const InputFunction<double>& u) {
  // The mp50 model is built at the first root asked, not before (start-up).
  return [&c, u](const RootQuery<double>& q) { return c.with_model<mp50>([&](const auto& m) { return refinement(m, u)(q); }); };
}

/// The execution from (mode, q, qd) at t with the constant input u, until `until`.
template <class S, class R, class W> void simulate_op(Context& c, const R& r, W& w) {
  if constexpr (ScalarTraits<S>::is_exact) {
    throw Error("not_supported", "simulate integrates flows and locates events in floating point: use scalar double, mp50 or mp100");
  } else {
    const Mode I = r.mode(c.spec.K, "mode");
    c.with_model<S>([&](const auto& model) {
      const Input<S> in = c.input<S>(r);  // t and u, then q and qd, then the options
      std::optional<Snapped<S>> snapped;
      const State<S> x0 = c.state<S>(r, model, I, in, snapped);
      S until;
      SimulationOptions<S> o = options<S>(c, r, until);
      const Vec<S> u = in.u;
      const InputFunction<S> input = [u](const S&) { return u; };
      if constexpr (std::is_same_v<S, double>) {
        if (r.flag("refine", true)) o.refine = refinement_in_mp50(c, input);
      }
      write_simulation(w, c.names, simulate(model, I, x0, input, until, o, in.t), o.record, snapped);
    });
  }
}

RBHD_ORACLE_OPS(simulate_op)

}  // namespace rbhd::oracle
