// rbhd — hybrid executions (docs/conventions.md §6): follow the flow F_I of the current mode until an event,
// let the guard (5) decide the next mode, apply the reset (9), and go on, in hybrid time (t, j).
//
// The method, one file each under rbhd/hybrid/simulate/:
//  - execution.hpp   the loop: integrate an arc, stop at its first event, settle the transitions there;
//  - run.hpp         the run so far (its point and record) and how it stops;
//  - mode_flow.hpp   the flow F_I of an arc's mode and slip: q̈, λ, the watches at a state;
//  - arc.hpp         one arc: steps, pieces, the first crossing, the drift projection;
//  - watch.hpp       the watched functions of an arc (impact, liftoff, stick_to_slip, slip_to_stick);
//  - locate.hpp      their crossings on a step's dense output, grazing dips included;
//  - refine.hpp      ill-conditioned roots asked again, and the root of one query (arc_root);
//  - event.hpp       the state at an event: simultaneous gaps snapped, a force event's look-ahead;
//  - chain.hpp       the transitions at one instant: guard G, reset R, until the mode stays;
//  - impacts.hpp     the impact instants read for Zeno;
//  - zeno.hpp        accumulating impacts: a bracket of t∞, and the limit to continue from;
//  - projection.hpp  the state kept on the manifold of the current mode (a_I = 0, A_I qd = 0);
//  - output.hpp      the trajectory's samples and the progress reports;
//  - rbhd/core/odeint.hpp  the steppers (Dormand–Prince 5(4) in double, extrapolation in mp50/mp100).
//
// Tolerance policy (docs/conventions.md §6): the start state is a user's input and is checked strictly (D_I0 with
// the scale-relative tolerance of docs/conventions.md §7). Every later state is the simulator's own: it is
// projected onto the current mode's manifold to the scalar's precision before each guard, event and
// domain test, and every zero test reads the run's scales as a floor (Snapshot::floor: the initial
// |q| and gaps; the initial |qd|, |q̈₀|·(until − t0) and √(|q̈₀|·L)), never only the size of the
// quantity itself, which is zero for a velocity at rest.
#pragma once

#include "rbhd/hybrid/guard.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rbhd {

enum class SimulationStatus { reached_time, no_admissible_mode, ambiguous, zeno, instantaneous_cycle, step_failure };
const char* to_string(SimulationStatus s);

enum class EventCause { start, impact, liftoff, stick_to_slip, slip_to_stick, chain, zeno_limit };
const char* to_string(EventCause c);

/// At accumulating impacts: stop with status zeno, or record a zeno_limit event at t∞, move to the
/// limit state and mode, and go on.
enum class ZenoPolicy { stop, continue_past };

/// An interval that contains the accumulation time t∞ of Zeno impacts (rbhd/hybrid/simulate/zeno.hpp).
template <class S> struct AccumulationBracket {
  S lower, upper;
};

/// An input u(t); an empty function means u = 0.
template <class S> using InputFunction = std::function<Vec<S>(const S& t)>;

/// An event's root asked again of the same arc (proofs/simulate_method.md (j)): the arc's mode, slip
/// and start, the watch that crossed, and the root found.
template <class S> struct RootQuery {
  Mode mode;
  Slip slip;
  S t0;                    ///< the arc's start
  State<S> x0;             ///< the state there
  EventCause cause;        ///< impact or slip_to_stick (the watches with a derivative)
  std::size_t constraint;
  S t;                     ///< the root found
};

/// A root and the state on the arc there.
template <class S> struct Root {
  S t;
  State<S> x;
};

/// Asks a root again, e.g. of the same model in a wider scalar; nothing keeps the root found.
template <class S> using RootRefinement = std::function<std::optional<Root<S>>(const RootQuery<S>&)>;

template <class S> struct SimulationOptions {
  S tol = S(0);                ///< relative and absolute tolerance; 0 → 1e-15 (double), 1e-47 (mp50), 1e-97 (mp100)
  S max_step = S(0);           ///< largest integration step; 0 → no limit
  int samples = 8;             ///< pieces of each step examined for sign changes and minima
  std::size_t max_steps = 2'000'000;
  std::size_t max_events = 100'000;
  int zeno_window = 8;         ///< geometric intervals needed to declare zeno
  /// Drift of a_I = 0, A_I qd = 0 allowed after a step, in units of tol; 0: project whenever it is
  /// beyond rounding. Default 0 in double (a restart costs Dormand–Prince one evaluation, and a drift
  /// of the size of tol would cost event times their last digits), 1 in mp50/mp100 (a restart costs
  /// the extrapolation its order; their tolerances are far below the digits asked of them).
  S drift = std::is_same_v<S, double> ? S(0) : S(1);
  S output_step = S(0);        ///< dense output on each arc at its start and every output_step after it (0: the end of each step)
  /// Keep the trajectory: the output points, each event's instant and `until`, one Sample per (t, j) — two
  /// at an event's t (before it, at its j, and after it), one at every other instant (docs/protocol.md §4.10).
  bool record = true;
  S zeno_width = S(1e-6);      ///< follow accumulating impacts until t∞'s bracket is this narrow (relative)
  ZenoPolicy zeno = ZenoPolicy::stop;
  /// Called at most twice a second of wall-clock time with the time reached and the events so far.
  std::function<void(const S& t, std::size_t events)> progress;
  /// Ill-conditioned roots (a gap or slip velocity whose rate at the root is small against its scale,
  /// so that rounding moves the root by more than ε/4 of t) are asked again here, if set: the
  /// command line asks its model in mp50 (proofs/simulate_method.md (j)).
  RootRefinement<S> refine;
};

/// One transition (t, j) → (t, j + 1).
template <class S> struct Event {
  S t;
  std::size_t j;               ///< the transition count after it
  Mode from, to;
  EventCause cause;
  std::optional<std::size_t> constraint;  ///< the watched constraint that triggered it
  Case kind;
  Vec<S> q, qd_minus, qd_plus;
  Vec<S> impulse;              ///< P̂ in `to`'s order (impulsive), empty otherwise
  Slip slip;                   ///< slip of `to`'s sliding rows
};

/// One arc of flow in a mode, [t0, t1] at transition count j.
template <class S> struct Arc {
  S t0, t1;
  std::size_t j;
  Mode mode;
  Slip slip;
};

/// A dense output point.
template <class S> struct Sample {
  S t;
  std::size_t j;
  Mode mode;
  Vec<S> q, qd, lambda, gaps;  ///< λ in the mode's order
};

struct SimulationStats {
  std::size_t steps = 0, evaluations = 0, projections = 0;  ///< evaluations: flow solves
  std::size_t refinements = 0;                              ///< roots asked again (SimulationOptions::refine)
};

template <class S> struct Simulation {
  SimulationStatus status = SimulationStatus::reached_time;
  std::string message;                    ///< what stopped it, for every status but reached_time
  std::vector<Event<S>> events;           ///< every event up to the stop
  std::vector<Arc<S>> arcs;
  std::vector<Sample<S>> trajectory;
  S t = S(0);                             ///< final time
  Mode mode;                              ///< final mode
  State<S> x;                             ///< final state
  std::vector<Candidate<S>> admissible;   ///< the admissible set at an ambiguous stop
  std::optional<S> accumulation_time;     ///< zeno: the estimate of t∞, the middle of `accumulation`
  std::optional<AccumulationBracket<S>> accumulation;  ///< zeno: an interval that contains t∞
  SimulationStats stats;
};

/// The execution from (I0, x0) at t0 until `until` (or a stop). An error inside that means a step
/// failed (singular constraints, a state leaving the domain, … : detail::is_step_failure) stops with
/// step_failure and its message, keeping everything computed; a failed internal invariant
/// (std::logic_error) is not a status and propagates. Errors before starting: not_a_mode,
/// state_not_in_domain, dimension_mismatch, not_a_number, usage (until before t0, a negative tol, samples < 1).
template <Model Mdl>
Simulation<typename Mdl::Scalar> simulate(const Mdl& m, Mode I0, const State<typename Mdl::Scalar>& x0,
                                          const InputFunction<typename Mdl::Scalar>& u,
                                          const typename Mdl::Scalar& until,
                                          const SimulationOptions<typename Mdl::Scalar>& options = {},
                                          const typename Mdl::Scalar& t0 = typename Mdl::Scalar(0));

/// The root of q's watch on F_{q.mode} from q.x0 at q.t0 (the refinement of SimulationOptions::refine,
/// in the wider scalar): q.x0 projected onto q.mode's manifold, this scalar's stepper at options.tol to
/// 1e-9 (1 + |q.t|) before q.t, then Newton's method from q.t on one Runge–Kutta 4 step from there to
/// each iterate. Nothing if the stepper takes more than options.max_steps, or Newton's steps leave
/// that window or do not settle within 16.
template <Model Mdl>
std::optional<Root<typename Mdl::Scalar>> arc_root(const Mdl& m, const InputFunction<typename Mdl::Scalar>& u,
                                                   const RootQuery<typename Mdl::Scalar>& q,
                                                   const SimulationOptions<typename Mdl::Scalar>& options = {});

/// A refinement for double executions that asks each root again in the wider scalar W: `ask` answers
/// the query in W (e.g. arc_root with the same model in W). The query is the double one exactly; the
/// root and its state are rounded to double.
template <class W>
RootRefinement<double> widened(std::function<std::optional<Root<W>>(const RootQuery<W>&)> ask) {
  return [ask = std::move(ask)](const RootQuery<double>& q) -> std::optional<Root<double>> {
    const auto wide = [](const Vec<double>& v) { return Vec<W>(v.template cast<W>()); };
    const auto root = ask(RootQuery<W>{q.mode, q.slip, W(q.t0), State<W>{wide(q.x0.q), wide(q.x0.qd)}, q.cause, q.constraint, W(q.t)});
    if (!root) return std::nullopt;
    return Root<double>{static_cast<double>(root->t),
                        State<double>{root->x.q.template cast<double>(), root->x.qd.template cast<double>()}};
  };
}

/// A double input read in W (t rounded to double); empty stays empty (u = 0).
template <class W> InputFunction<W> widened(const InputFunction<double>& u) {
  if (!u) return {};
  return [u](const W& t) { return Vec<W>(u(static_cast<double>(t)).template cast<W>()); };
}

/// The refinement's tolerance in W: 1e-24, eight digits beyond a double's. A tighter one costs time and
/// rounds to the same doubles; a looser one moves the last digits of late impacts (proofs/simulate_method.md
/// (j), "Cost").
template <class W> W refinement_tolerance() { return W(1e-24); }
/// Steps a refinement may take before it gives up and the root found stays (a few dozen are usual).
inline constexpr std::size_t refinement_max_steps = 20'000;

/// Ill-conditioned roots of a double execution asked again of `wide`, the same model in a wider scalar
/// (mp50), with input u, at refinement_tolerance: what `rbhd simulate` does in double.
template <Model Wide> RootRefinement<double> refinement(const Wide& wide, const InputFunction<double>& u = {}) {
  using W = typename Wide::Scalar;
  return widened<W>([&wide, uw = widened<W>(u)](const RootQuery<W>& q) {
    SimulationOptions<W> o;
    o.tol = refinement_tolerance<W>();
    o.max_steps = refinement_max_steps;
    return arc_root(wide, uw, q, o);
  });
}

/// The accumulation time of event instants t_1 < t_2 < … if their last `window` intervals shrink
/// geometrically (each ratio Δ_{k+1}/Δ_k in (0, 0.99]), else nothing: the point estimate
/// t_n + Δ_n r/(1 − r) with r the geometric mean of the window's ratios.
template <class S> std::optional<S> zeno_accumulation(const std::vector<S>& instants, int window);

/// A bracket of the accumulation time when the instants shrink geometrically and their ratios are
/// monotone over the window: non-decreasing and at most `speed_ratio` (the ratio of the speeds after
/// the last two impacts, the ratios' limit for rocking), or non-increasing. Else nothing.
template <class S>
std::optional<AccumulationBracket<S>> zeno_bracket(const std::vector<S>& instants, const S& speed_ratio, int window);

}  // namespace rbhd

// The definitions, for any model type (a user's own included); the built-in ones are instantiated
// once in the library (src/simulate*.cpp).
#include "rbhd/hybrid/simulate/execution.hpp"
