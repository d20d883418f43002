// rbhd — executions: the transitions at one instant (docs/conventions.md §6; proofs/simulate_method.md (d)).
//
//   settle:  the guard G (5) decides at the (projected) state; one admissible element → the reset R (9)
//            and the guard again, until the mode stays (a chain, at most 2|K| + 2 steps); none →
//            no_admissible_mode; several → ambiguous;
//   record:  each transition (t, j) → (t, j + 1) is an event; after an impact at a new instant the
//            impact instants are read for Zeno (impacts.hpp), and accumulating impacts stop the run
//            with zeno or take it to their limit, itself a transition of the chain.
#pragma once

#include "rbhd/hybrid/guard.hpp"
#include "rbhd/hybrid/reset.hpp"
#include "rbhd/hybrid/simulate/impacts.hpp"
#include "rbhd/hybrid/simulate/output.hpp"
#include "rbhd/hybrid/simulate/run.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rbhd::detail {

template <Model Mdl> class Chain {
 public:
  using S = typename Mdl::Scalar;

  /// The chains of a run of model m under input u with options o from t0 until `until`; states are
  /// projected by `project`, trajectory points kept by `output`, impact instants read in `impacts`.
  Chain(const Mdl& m, const InputFunction<S>& u, const SimulationOptions<S>& o, const S& t0, const S& until,
        const Projector<Mdl>& project, Output<S> output, ImpactInstants<S>& impacts)
      : m_(m), K_(m.constraints()), u_(u), o_(o), t0_(t0), until_(until), project_(project), output_(output), impacts_(impacts) {}

  /// The guard decides at the run's point in its mode, and chains follow until the mode stays. A force
  /// event brings `ahead`, its look-ahead state (event.hpp): the guard reads the trend there.
  void settle(Run<S>& run, EventCause cause, std::optional<std::size_t> constraint, std::optional<std::pair<S, State<S>>> ahead) {
    Simulation<S>& r = run.result;
    const std::size_t bound = 2 * K_.size() + 2;
    bool by_trend = false;
    project_.onto(r.t, input(r.t), r.x, r.mode);  // the guard reads the simulator's own state
    for (std::size_t chain = 0;; ++chain) {
      if (chain > bound) {
        run.stop(SimulationStatus::instantaneous_cycle,
                 "more than 2|K| + 2 = " + std::to_string(bound) + " transitions at t = " + to_string(r.t));
        return;
      }
      const Snapshot<S> s = project_.snap(r.t, input(r.t), r.x);
      // Trends at order 0 only: the guard's jets hold u constant, while an execution's u(t) moves.
      GuardResult<S> g = guard(s, r.mode, 0);
      // A force event is an order-0 tie (λ_k = 0 and the gap's acceleration 0): the first-order trend
      // decides, read by the guard at the look-ahead state on I's flow (proofs/simulate_method.md (c)).
      // A chain at such an instant has no impact, so its resets are identities and every step of it
      // is decided there too.
      if (chain == 0 && ahead && g.kind == Case::non_impulsive) by_trend = true;
      if (by_trend) {
        GuardResult<S> later = guard(project_.snap(ahead->first, input(ahead->first), ahead->second), r.mode, 0);
        RBHD_THROW_UNLESS(chain > 0 || !later.stays, "step_failure",
                          "at t = " << to_string(r.t) << " a " << to_string(cause) << " of '" << K_[*constraint].name
                                    << "' crosses zero, yet mode " << K_.label(r.mode) << " stays admissible after it");
        g.admissible = std::move(later.admissible);
      }
      if (g.admissible.empty()) {
        run.stop(SimulationStatus::no_admissible_mode, "no admissible mode at t = " + to_string(r.t) + " from mode " + K_.label(r.mode));
        return;
      }
      if (g.admissible.size() > 1) {
        r.admissible = g.admissible;
        std::string list;
        for (const auto& c : g.admissible) list += (list.empty() ? "" : ", ") + K_.label(c.mode);
        run.stop(SimulationStatus::ambiguous, "several admissible modes at t = " + to_string(r.t) + ": " + list);
        return;
      }
      const Candidate<S>& c = g.admissible.front();
      if (c.mode == r.mode) {
        run.slip = c.slip;
        output_.sample(r.trajectory, r.events.size(), flow(run), r.t, r.x);
        return;
      }
      const ResetResult<S> R = reset(s, r.mode, c.mode, c.slip);
      record(run, chain == 0 ? cause : EventCause::chain, chain == 0 ? constraint : std::nullopt, g.kind, c, R);
      if (run.stopped) return;
    }
  }

  /// t∞ ∈ a.bracket: stop with zeno, or go on from the limit.
  void accumulate(Run<S>& run, const Accumulation<S>& a) {
    Simulation<S>& r = run.result;
    const AccumulationBracket<S>& z = a.bracket;
    r.accumulation = z;
    r.accumulation_time = S((z.lower + z.upper) / S(2));
    if (o_.zeno == ZenoPolicy::stop || until_ < z.upper) {
      run.stop(SimulationStatus::zeno, "impacts accumulate at t∞ ∈ [" + to_string(z.lower) + ", " + to_string(z.upper) + "]");
      return;
    }
    to_limit(run, *r.accumulation_time, a.speed_ratio);
  }

 private:
  const Mdl& m_;
  const ConstraintSet& K_;
  const InputFunction<S>& u_;
  const SimulationOptions<S>& o_;
  S t0_, until_;
  const Projector<Mdl>& project_;
  Output<S> output_;
  ImpactInstants<S>& impacts_;

  Vec<S> input(const S& t) const { return input_at(m_, u_, t); }
  /// The flow of the run's current mode and slip, its solves counted in the run's stats.
  ModeFlow<Mdl> flow(Run<S>& run) const { return {m_, u_, project_, run.result.mode, run.slip, run.result.stats.evaluations}; }

  /// The transition to candidate c with reset R: the event, the new mode and state, and the limits.
  void record(Run<S>& run, EventCause cause, std::optional<std::size_t> constraint, Case kind, const Candidate<S>& c,
              const ResetResult<S>& R) {
    Simulation<S>& r = run.result;
    Event<S> e;
    e.t = r.t;
    e.j = r.events.size() + 1;
    e.from = r.mode;
    e.to = c.mode;
    e.cause = cause;
    e.constraint = constraint;
    e.kind = kind;
    e.q = r.x.q;
    e.qd_minus = r.x.qd;
    e.qd_plus = R.qd;
    if (kind == Case::impulsive) e.impulse = R.impulse;
    e.slip = c.slip;
    r.events.push_back(e);
    r.x.qd = R.qd;
    r.mode = c.mode;
    run.slip = c.slip;
    // qd⁺ carries rounding of the size of qd⁻: the projection again (idempotent in exact arithmetic)
    // brings A_J qd⁺ to the rounding of qd⁺ itself, which is what D_J's test measures.
    project_.velocity(r.t, input(r.t), r.x, r.mode);
    if (r.events.size() >= o_.max_events) {
      run.stop(SimulationStatus::step_failure, "more than " + std::to_string(o_.max_events) + " events (options.max_events)");
      return;
    }
    if (kind == Case::impulsive && impacts_.is_new(e.t)) {
      const S kinetic = S(e.qd_plus.dot(m_.mass(e.q) * e.qd_plus) / S(2));  // ½ qdᵀ M(q) qd
      if (const auto a = impacts_.impact(e.t, kinetic, t0_, until_, o_.zeno_window, o_.zeno_width)) accumulate(run, *a);
    }
  }

  /// The limit of accumulating impacts at t∞ (zeno.hpp, limit_mode): q projected onto the limit
  /// mode's gaps and qd M-orthogonally onto its rows; then settle's loop decides there.
  void to_limit(Run<S>& run, const S& t_inf, const S& speed_ratio) {
    Simulation<S>& r = run.result;
    std::vector<State<S>> after;
    for (std::size_t back = 0; back < 3 && back < r.events.size(); ++back) {
      const Event<S>& e = r.events[r.events.size() - 1 - back];
      after.push_back(State<S>{e.q, e.qd_plus});
    }
    const auto snap = [&](const State<S>& x) { return project_.snap(r.t, input(r.t), x); };
    const Mode Z = limit_mode(snap(r.x), after, speed_ratio, snap);
    State<S> x = r.x;
    project_.onto(t_inf, input(t_inf), x, Z);
    Candidate<S> c;
    c.mode = Z;
    ResetResult<S> R;
    R.qd = x.qd;
    r.x.q = x.q;
    r.t = t_inf;  // the tail [t_n, t∞] holds the infinitely many impacts: no arc is recorded for it
    impacts_.clear();
    record(run, EventCause::zeno_limit, std::nullopt, Case::non_impulsive, c, R);
  }
};

}  // namespace rbhd::detail
