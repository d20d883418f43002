// rbhd — executions: one arc of flow (docs/conventions.md §6). F_I is integrated step by step from the
// run's point; each step is cut into pieces and the first crossing of a watched function in a piece
// (locate.hpp) ends the arc at that event (event.hpp), its root asked again if ill-conditioned
// (refine.hpp); otherwise the drift off D_I is corrected (proofs/simulate_method.md (b)) and the arc
// goes on, until `until`.
#pragma once

#include "rbhd/hybrid/simulate/event.hpp"
#include "rbhd/hybrid/simulate/output.hpp"
#include "rbhd/hybrid/simulate/refine.hpp"
#include "rbhd/hybrid/simulate/run.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

namespace rbhd::detail {

template <Model Mdl> class ArcStepping {
 public:
  using S = typename Mdl::Scalar;
  using Vector = std::vector<S>;

  /// The arcs of a run of model m under input u with options o (tol set) until `until`; states are
  /// projected by `project`, trajectory points kept by `output`, progress reported to `progress`.
  ArcStepping(const Mdl& m, const InputFunction<S>& u, const SimulationOptions<S>& o, const S& until, const Projector<Mdl>& project,
              Output<S> output, Progress<S>& progress)
      : m_(m), K_(m.constraints()), u_(u), o_(o), until_(until), project_(project), output_(output), progress_(progress) {}

  /// One arc of the run from its point, with a fresh copy of `prototype`; after a drift projection
  /// the stepper restarts from a fresh copy too, so no step-size or order history crosses a jump of
  /// the state. The run records the arc, its samples and step counts, and the point reached after
  /// each step (kept if a later step fails). Its value: the event that ends it, or nothing at
  /// `until` or when `unresolved()` (asked after an arc ends at its own start twice at the last
  /// impact's instant) has taken the run to the limit of accumulating impacts.
  template <class Stepper, class Unresolved>
  std::optional<ArcEvent<S>> operator()(const Stepper& prototype, Run<S>& run, Unresolved&& unresolved) {
    Simulation<S>& r = run.result;
    std::optional<Stepper> stepper(prototype);
    const ModeFlow<Mdl> f{m_, u_, project_, r.mode, run.slip, r.stats.evaluations};
    const std::vector<Watch> w = watches(K_, f.I, m_.sliding_friction(), f.slip);
    r.arcs.push_back(Arc<S>{r.t, r.t, r.events.size(), f.I, f.slip});  // its end moves with each step
    const std::size_t j = r.events.size();
    const auto rhs = f.rhs();
    const S t0 = r.t;
    const State<S> x_start = r.x;
    S dt = until_ - r.t;
    if (o_.max_step > S(0) && o_.max_step < dt) dt = o_.max_step;
    stepper->initialize(join(r.x), r.t, S(dt / S(16)));
    Probe<S> start = f.probe_at(r.t, r.x, w);
    std::vector<bool> unarmed = released_rows(r, w, start);  // read against the wider tolerance until they leave zero
    const S widen = widening();
    const auto read = [&](Probe<S> p) {
      for (std::size_t i = 0; i < w.size(); ++i)
        if (unarmed[i]) p.zero[i] *= widen;
      return p;
    };
    start = read(std::move(start));
    std::size_t next_output = 0;  // the arc's output points are t0 + k·output_step, k from 0
    while (true) {
      RBHD_THROW_UNLESS(r.stats.steps < o_.max_steps, "step_failure",
                        "more than " << o_.max_steps << " integration steps (options.max_steps) before t = " << to_string(r.t));
      const auto [ta, tb_raw] = stepper->do_step(rhs);
      ++r.stats.steps;
      const S tb = tb_raw < until_ ? S(tb_raw) : until_;
      const auto dense = [&](const S& t) {
        Vector y(2 * static_cast<std::size_t>(m_.n()));
        stepper->calc_state(t, y);
        return split(y);
      };
      const auto at = [&](const S& t) { return read(f.probe_at(t, dense(t), w)); };
      // The pieces of [ta, tb]: a sign change or a hidden minimum in the earliest piece is the event.
      std::optional<Found<S>> found;
      Probe<S> a = start, b = start;
      for (int piece = 1; piece <= o_.samples && !found; ++piece) {
        b = at(piece == o_.samples ? tb : S(ta + (tb - ta) * S(piece) / S(o_.samples)));
        found = scan(at, w, a, b);
        if (!found) a = b;
      }
      if (found) {
        // An arc that ends where it began, again and again: the guard keeps the mode while its flow
        // crosses a watch at once. Bounded like a chain, so a run never spins at one instant.
        // "Where it began": within the rounding of t, 2¹⁰ε (1 + |t|).
        stalls_ = !(found->t - t0 > Tolerance<S>::absolute(S(S(1) + abs_value(t0)))) ? stalls_ + 1 : 0;
        if (stalls_ > 1 && unresolved(found->t)) return std::nullopt;
        RBHD_THROW_UNLESS(stalls_ <= 2 * K_.size() + 2, "step_failure",
                          "at t = " << to_string(found->t) << " the guard keeps mode " << K_.label(f.I) << " while its flow's "
                                    << to_string(w[found->watch].cause) << " of '" << K_[w[found->watch].constraint].name
                                    << "' crosses zero at once");
        State<S> x = dense(found->t);
        const Refined<S> root = refined(o_.refine, f, *found, w, t0, x_start, x, ta, tb);
        if (root.asked) ++r.stats.refinements;
        if (root.root) {
          found->t = root.root->t;
          x = root.root->x;
        }
        // The output up to the event ends with the event's own state (the refined one, if asked again),
        // an output point or not: the event's rows are this one and settle's after it.
        output_.until(r.trajectory, j, f, t0, next_output, found->t, [&](const S& t) { return t == found->t ? x : dense(t); });
        output_.sample(r.trajectory, j, f, found->t, x);
        r.arcs.back().t1 = found->t;
        return event_at(f, *found, std::move(x), w, b, dense);
      }
      for (std::size_t i = 0; i < w.size(); ++i) unarmed[i] = unarmed[i] && !(b.g[i] > b.zero[i]);
      output_.until(r.trajectory, j, f, t0, next_output, tb, dense);
      r.arcs.back().t1 = tb;
      if (!(tb < until_)) {
        r.t = until_;
        r.x = dense(until_);
        project_.onto(r.t, f.input(r.t), r.x, f.I);  // the final state is the simulator's own too
        output_.sample(r.trajectory, j, f, r.t, r.x);  // the output ends at `until`, an output point or not
        return std::nullopt;
      }
      // Drift of a_I(q) = 0 and A_I qd = 0 within the tolerance is the integration error itself and
      // is left (restarting costs the extrapolation its order); beyond it the state is projected and
      // the stepper restarts from the projected state.
      State<S> x = split(stepper->current_state());
      const S allowed_q = o_.drift * o_.tol * (S(1) + Projector<Mdl>::size_of(x.q));
      const S allowed_qd = o_.drift * o_.tol * (S(1) + Projector<Mdl>::size_of(x.qd));
      const bool moved_q = project_.position(tb, f.input(tb), x, f.I, allowed_q);
      const bool moved_qd = project_.velocity(tb, f.input(tb), x, f.I, allowed_qd);
      if (moved_q || moved_qd) {
        ++r.stats.projections;
        const S dt_next = stepper->current_time_step();
        stepper.emplace(prototype);
        stepper->initialize(join(x), tb, dt_next);
      }
      r.t = tb;  // the state reached so far survives a later stop
      r.x = x;
      start = read(f.probe_at(tb, x, w));
      progress_(r.t, r.events.size());
    }
  }

 private:
  const Mdl& m_;
  const ConstraintSet& K_;
  const InputFunction<S>& u_;
  const SimulationOptions<S>& o_;
  S until_;
  const Projector<Mdl>& project_;
  Output<S> output_;
  Progress<S>& progress_;
  std::size_t stalls_ = 0;  // consecutive arcs that ended at their own start

  /// How much wider the zero tolerance of a watch that starts at zero is read: 16·tol against the
  /// scalar's own, never narrower.
  S widening() const { return std::max(S(1), S(S(16) * o_.tol / Tolerance<S>::relative())); }

  /// The watches that start the arc unarmed (proofs/simulate_method.md (i); tests
  /// SimulateStart.ASlipThatBeginsWithATiedRateIsNotACrossingAtOnce, SimulateStart.ACornerLiftedInAChainIsNotAnImpactAtOnce):
  /// a row released at this instant by a non-impulsive transition (a stick-to-slip, a liftoff in a
  /// chain) starts the arc at zero, its value and rate the residuals of a tie. Its watch is read
  /// against the run's wider tolerance until it has clearly left zero: the dense output's own error
  /// must not read as a crossing at once.
  std::vector<bool> released_rows(const Simulation<S>& r, const std::vector<Watch>& w, const Probe<S>& start) const {
    Mode released;
    for (auto e = r.events.rbegin(); e != r.events.rend() && !(e->t < r.t); ++e)
      if (e->kind == Case::non_impulsive) released = released | e->from.minus(e->to);
    const S widen = widening();
    std::vector<bool> unarmed(w.size(), false);
    for (std::size_t i = 0; i < w.size(); ++i)
      unarmed[i] = has_derivative(w[i]) && released.contains(w[i].constraint) && abs_value(start.g[i]) <= start.zero[i] * widen;
    return unarmed;
  }
};

}  // namespace rbhd::detail
