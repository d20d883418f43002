// rbhd — executions: the loop (docs/conventions.md §6; the method in rbhd/hybrid/simulate.hpp).
//
//   run:     check the user's start state strictly, set the run's scales, settle at t0, then arcs
//            until `until` or a stop;
//   arc:     integrate F_I step by step; the first crossing of a watched function in a step ends the
//            arc at the event; otherwise correct the drift and go on;
//   event:   snap the state at the crossing, then settle;
//   settle:  the guard decides at the (projected) state; one admissible element → reset and repeat
//            until the mode stays (a chain, at most 2|K| + 2 steps); none → no_admissible_mode;
//            several → ambiguous; accumulating impacts → zeno (or its limit).
#pragma once

#include "rbhd/core/odeint.hpp"
#include "rbhd/hybrid/flow.hpp"
#include "rbhd/hybrid/guard.hpp"
#include "rbhd/hybrid/reset.hpp"
#include "rbhd/hybrid/scope.hpp"
#include "rbhd/hybrid/simulate.hpp"
#include "rbhd/hybrid/simulate/locate.hpp"
#include "rbhd/hybrid/simulate/projection.hpp"
#include "rbhd/hybrid/simulate/watch.hpp"
#include "rbhd/hybrid/simulate/zeno.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string_view>

namespace rbhd {

namespace detail {

/// Whether an error thrown inside a step means what the status step_failure says: the run reached a
/// state where the model or the method cannot go on — the step bound or an arc that cannot leave its
/// start (step_failure), contact equations without a solution (singular_constraints), a reset whose
/// preconditions the reached state misses (state_not_in_domain), a sliding row without its direction
/// (slip_required), a state, force or row that is no longer finite (not_a_number), a mass matrix
/// that is not positive definite there (model_invalid). Anything else — a failed internal invariant
/// (std::logic_error from RBHD_DEMAND / RBHD_ASSERT), an error of another code — is not an answer and
/// propagates to the caller (the oracle's internal_error, docs/protocol.md §5).
inline bool is_step_failure(const Error& e) {
  static constexpr std::string_view codes[] = {"step_failure", "singular_constraints", "state_not_in_domain",
                                               "slip_required", "not_a_number", "model_invalid"};
  return std::find(std::begin(codes), std::end(codes), e.code()) != std::end(codes);
}

template <Model Mdl> class Execution {
 public:
  using S = typename Mdl::Scalar;
  using Vector = std::vector<S>;

  Execution(const Mdl& m, const InputFunction<S>& u, const S& until, const SimulationOptions<S>& o)
      : m_(m), K_(m.constraints()), u_(u), until_(until), o_(o) {
    if (o_.tol == S(0)) o_.tol = default_simulation_tolerance<S>();
  }

  /// The root of q's watch on the flow of q.mode from q.x0 (arc_root in rbhd/hybrid/simulate.hpp).
  std::optional<Root<S>> root(const RootQuery<S>& q) {
    r_.mode = q.mode;
    slip_ = q.slip;
    const std::vector<Watch> w = watches(K_, r_.mode, m_.sliding_friction(), slip_);
    const auto i = static_cast<std::size_t>(std::find_if(w.begin(), w.end(), [&](const Watch& c) {
                                              return c.cause == q.cause && c.constraint == q.constraint;
                                            }) - w.begin());
    if (i == w.size() || !has_derivative(w[i]) || !(q.t0 < q.t)) return std::nullopt;
    // To t_lo, just before the root, with the stepper; from there one Runge–Kutta step of length
    // h ≤ 2·margin to each Newton iterate, its error O(h⁵) far below this scalar's tolerance.
    const auto rhs = flow();
    const S margin = S(S(1e-9) * (S(1) + abs_value(q.t)));
    const S t_lo = q.t0 < q.t - margin ? S(q.t - margin) : q.t0;
    // The start is another scalar's rounding of a state on the manifold: onto this model's first
    // (a pivot 1e-16 below the floor of a block whose fall is 0.036 high moves its energy by 3e-15).
    State<S> x0 = q.x0;
    project_.floor = run_scales(snapshot(m_, x0, Input<S>{q.t0, input(q.t0)}), S(q.t - q.t0));
    project_.onto(q.t0, input(q.t0), x0, r_.mode);
    Vector x_lo = join(x0);
    bool reached = !(q.t0 < t_lo);
    with_dense_stepper(o_.tol, o_.max_step, [&](const auto& prototype) {
      if (reached) return;
      auto stepper = prototype;
      stepper.initialize(x_lo, q.t0, S((t_lo - q.t0) / S(16)));
      while (!reached && r_.stats.steps < o_.max_steps) {
        const auto span = stepper.do_step(rhs);
        ++r_.stats.steps;
        if (!(span.second < t_lo)) {
          stepper.calc_state(t_lo, x_lo);
          reached = true;
        }
      }
    });
    if (!reached) return std::nullopt;
    boost::numeric::odeint::runge_kutta4<Vector, S, Vector, S> rk;
    const auto at = [&](const S& t) {
      Vector y = x_lo;
      rk.do_step(rhs, y, t_lo, S(t - t_lo));
      return split(y);
    };
    // Newton's steps on the watch: its derivative along the flow is known (watch.hpp).
    S t = q.t;
    for (int k = 0; k < 16; ++k) {
      const Probe<S> p = probe_at(t, at(t), w);
      if (!(abs_value(p.dg[i]) > S(0))) return std::nullopt;
      const S step = p.g[i] / p.dg[i];
      t -= step;
      if (!(t_lo <= t && t <= q.t + margin)) return std::nullopt;
      if (abs_value(step) <= o_.tol * (S(1) + abs_value(t))) return Root<S>{t, at(t)};
    }
    return std::nullopt;
  }

  Simulation<S> run(Mode I0, const State<S>& x0, const S& t0) {
    r_.t = t0_ = t0;
    r_.mode = I0;
    r_.x = x0;
    const Snapshot<S> s0 = snapshot(m_, x0, Input<S>{t0, input(t0)});
    require_in_domain(s0, I0);  // a user's input: the strict test; errors before starting are thrown
    project_.floor = run_scales(s0, S(until_ - t0));
    wall_ = std::chrono::steady_clock::now();
    try {
      settle(EventCause::start, std::nullopt, std::nullopt);
      while (!stopped_) {
        if (!(r_.t < until_)) {
          r_.status = SimulationStatus::reached_time;
          break;
        }
        with_dense_stepper(o_.tol, o_.max_step, [&](const auto& stepper) { arc(stepper); });
      }
    } catch (const Error& e) {
      if (!is_step_failure(e)) throw;
      stop(SimulationStatus::step_failure, std::string(e.code()) + ": " + e.what());
    }
    return std::move(r_);
  }

 private:
  const Mdl& m_;
  const ConstraintSet& K_;
  const InputFunction<S>& u_;
  S until_;
  SimulationOptions<S> o_;
  Simulation<S> r_;
  Projector<Mdl> project_{m_, {}};
  Slip slip_;                 // slip of the current arc
  bool stopped_ = false;
  std::size_t stalls_ = 0;    // consecutive arcs that ended at their own start
  std::vector<S> instants_;   // distinct impact instants, for Zeno
  std::vector<S> kinetics_;   // kinetic energy after the impact at each of them
  S speed_ratio_ = S(1);      // speed after the last impact over the one `stride` impacts before
  S t0_ = S(0);
  std::chrono::steady_clock::time_point wall_;

  Vec<S> input(const S& t) const { return u_ ? u_(t) : Vec<S>(Vec<S>::Zero(m_.inputs())); }
  Snapshot<S> snap(const S& t, const State<S>& x) const { return project_.snap(t, input(t), x); }

  void stop(SimulationStatus s, std::string message) {
    if (stopped_) return;
    stopped_ = true;
    r_.status = s;
    r_.message = std::move(message);
  }

  /// q̈ and λ of the current arc's mode at a snapshot (no domain check: stages may leave it slightly).
  std::pair<Vec<S>, Vec<S>> acceleration(const Snapshot<S>& s) {
    ++r_.stats.evaluations;
    const ContactSystem<S> sys = contact_system(s, r_.mode, slip_, Case::non_impulsive);
    RBHD_THROW_UNLESS(sys.force.consistent, "singular_constraints",
                      "the constraint equations of mode " << K_.label(r_.mode) << " have no solution at t = " << to_string(s.t));
    Vec<S> lambda = admissible_witness(s, sys).first;
    return {sys.motion(lambda), std::move(lambda)};
  }

  Probe<S> probe_at(const S& t, const State<S>& x, const std::vector<Watch>& w) {
    const Snapshot<S> s = snap(t, x);
    const auto [qdd, lambda] = acceleration(s);
    return probe(s, r_.mode, qdd, lambda, w);
  }

  static State<S> split(const Vector& v) {
    auto [q, qd] = odeint_split<S>(v);
    return {std::move(q), std::move(qd)};
  }
  static Vector join(const State<S>& x) { return odeint_join<S>(x.q, x.qd); }

  void report_progress() {
    if (!o_.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - wall_ < std::chrono::milliseconds(500)) return;
    wall_ = now;
    o_.progress(r_.t, r_.events.size());
  }

  // ---- one arc ---------------------------------------------------------------------------------

  /// F_I of the current arc's mode and slip as the steppers' right-hand side (q̇, q̈).
  auto flow() {
    return [this](const Vector& v, Vector& dv, const S& t) {
      const State<S> x = split(v);
      const Vec<S> qdd = acceleration(snap(t, x)).first;
      dv.resize(v.size());
      for (Eigen::Index i = 0; i < x.q.size(); ++i) {
        dv[static_cast<std::size_t>(i)] = x.qd[i];
        dv[static_cast<std::size_t>(i + x.q.size())] = qdd[i];
      }
    };
  }

  /// An ill-conditioned root asked again (options.refine; proofs/simulate_method.md (j)): a gap or
  /// slip velocity whose rate at the root is small against its scale. Rounding of the watched value,
  /// ε·scale, moves the root by ε·scale/|rate|; beyond ε/4 of t (the digits asked of an event time)
  /// the arc is asked again from its start, in the wider scalar of the refinement. Its root replaces
  /// the one found only within the step [ta, tb] that holds it.
  std::optional<Root<S>> refined(const Found<S>& found, const std::vector<Watch>& w, const State<S>& x_start,
                                 const State<S>& x, const S& ta, const S& tb) {
    const Watch& c = w[found.watch];
    if (!o_.refine || !has_derivative(c)) return std::nullopt;
    const Probe<S> p = probe_at(found.t, x, w);
    const S eps = S(std::numeric_limits<S>::epsilon());
    const S moved = p.zero[found.watch] / Tolerance<S>::relative() * eps / abs_value(p.dg[found.watch]);  // ε·scale/|rate|
    if (!(moved > eps / S(4) * abs_value(found.t))) return std::nullopt;
    ++r_.stats.refinements;
    std::optional<Root<S>> root;
    try {
      root = o_.refine(RootQuery<S>{r_.mode, slip_, r_.arcs.back().t0, x_start, c.cause, c.constraint, found.t});
    } catch (const Error& e) {
      if (!is_step_failure(e)) throw;
      root.reset();  // the wider model cannot follow the arc (e.g. singular there): the root found stays
    }
    if (root && !(ta <= root->t && root->t <= tb)) root.reset();
    return root;
  }

  /// One arc with a fresh copy of `prototype`. After a drift projection the stepper restarts from a
  /// fresh copy too, so no step-size or order history crosses a jump of the state.
  template <class Stepper> void arc(const Stepper& prototype) {
    std::optional<Stepper> stepper(prototype);
    const std::vector<Watch> w = watches(K_, r_.mode, m_.sliding_friction(), slip_);
    r_.arcs.push_back(Arc<S>{r_.t, r_.t, r_.events.size(), r_.mode, slip_});  // its end moves with each step
    const auto rhs = flow();
    const State<S> x_start = r_.x;
    S dt = until_ - r_.t;
    if (o_.max_step > S(0) && o_.max_step < dt) dt = o_.max_step;
    stepper->initialize(join(r_.x), r_.t, S(dt / S(16)));
    Probe<S> start = probe_at(r_.t, r_.x, w);
    // A row released at this instant by a non-impulsive transition (a stick-to-slip, a liftoff in a
    // chain) starts the arc at zero, its value and rate the residuals of a tie. Its watch is read
    // against the run's tolerance until it has clearly left zero: the dense output's own error must
    // not read as a crossing at once (proofs/simulate_method.md (i); tests
    // SimulateStart.ASlipThatBeginsWithATiedRateIsNotACrossingAtOnce, SimulateStart.ACornerLiftedInAChainIsNotAnImpactAtOnce).
    Mode released;
    for (auto e = r_.events.rbegin(); e != r_.events.rend() && !(e->t < r_.t); ++e)
      if (e->kind == Case::non_impulsive) released = released | e->from.minus(e->to);
    const S widen = std::max(S(1), S(S(16) * o_.tol / Tolerance<S>::relative()));
    std::vector<bool> unarmed(w.size(), false);
    for (std::size_t i = 0; i < w.size(); ++i) unarmed[i] = has_derivative(w[i]) && released.contains(w[i].constraint) && abs_value(start.g[i]) <= start.zero[i] * widen;
    const auto read = [&](Probe<S> p) {
      for (std::size_t i = 0; i < w.size(); ++i)
        if (unarmed[i]) p.zero[i] *= widen;
      return p;
    };
    start = read(std::move(start));
    std::size_t next_output = 0;  // the arc's output points are t0 + k·output_step, k from 0
    while (true) {
      RBHD_THROW_UNLESS(r_.stats.steps < o_.max_steps, "step_failure",
                        "more than " << o_.max_steps << " integration steps (options.max_steps) before t = " << to_string(r_.t));
      const auto [ta, tb_raw] = stepper->do_step(rhs);
      ++r_.stats.steps;
      const S tb = tb_raw < until_ ? S(tb_raw) : until_;
      const auto dense = [&](const S& t) {
        Vector y(2 * static_cast<std::size_t>(m_.n()));
        stepper->calc_state(t, y);
        return split(y);
      };
      const auto at = [&](const S& t) { return read(probe_at(t, dense(t), w)); };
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
        const S t0 = r_.arcs.back().t0;
        stalls_ = !(found->t - t0 > Tolerance<S>::absolute(S(S(1) + abs_value(t0)))) ? stalls_ + 1 : 0;
        if (stalls_ > 1 && !instants_.empty() && !(instants_.back() < found->t) && unresolved_impacts()) return;
        RBHD_THROW_UNLESS(stalls_ <= 2 * K_.size() + 2, "step_failure",
                          "at t = " << to_string(found->t) << " the guard keeps mode " << K_.label(r_.mode) << " while its flow's "
                                    << to_string(w[found->watch].cause) << " of '" << K_[w[found->watch].constraint].name
                                    << "' crosses zero at once");
        State<S> x = dense(found->t);
        if (auto root = refined(*found, w, x_start, x, ta, tb)) {
          found->t = root->t;
          x = std::move(root->x);
        }
        // The output up to the event ends with the event's own state (the refined one, if asked again),
        // an output point or not: the event's rows are this one and settle's after it.
        record_until(next_output, found->t, [&](const S& t) { return t == found->t ? x : dense(t); });
        sample(found->t, x);
        event(*found, std::move(x), w, b, dense);
        return;
      }
      for (std::size_t i = 0; i < w.size(); ++i) unarmed[i] = unarmed[i] && !(b.g[i] > b.zero[i]);
      record_until(next_output, tb, dense);
      r_.arcs.back().t1 = tb;
      if (!(tb < until_)) {
        r_.t = until_;
        r_.x = dense(until_);
        project_.onto(r_.t, input(r_.t), r_.x, r_.mode);  // the final state is the simulator's own too
        sample(r_.t, r_.x);  // the output ends at `until`, an output point or not
        return;
      }
      // Drift of a_I(q) = 0 and A_I qd = 0 within the tolerance is the integration error itself and
      // is left (restarting costs the extrapolation its order); beyond it the state is projected and
      // the stepper restarts from the projected state.
      State<S> x = split(stepper->current_state());
      const S allowed_q = o_.drift * o_.tol * (S(1) + Projector<Mdl>::size_of(x.q));
      const S allowed_qd = o_.drift * o_.tol * (S(1) + Projector<Mdl>::size_of(x.qd));
      const bool moved_q = project_.position(tb, input(tb), x, r_.mode, allowed_q);
      const bool moved_qd = project_.velocity(tb, input(tb), x, r_.mode, allowed_qd);
      if (moved_q || moved_qd) {
        ++r_.stats.projections;
        const S dt_next = stepper->current_time_step();
        stepper.emplace(prototype);
        stepper->initialize(join(x), tb, dt_next);
      }
      r_.t = tb;  // the state reached so far survives a later stop
      r_.x = x;
      start = read(probe_at(tb, x, w));
      report_progress();
    }
  }

  /// The event `found` of watch set `w` with state x, in the piece that ended at probe `b`: the state
  /// snapped; a look-ahead for force events; then the guard decides.
  template <class Dense>
  void event(const Found<S>& found, State<S> x, const std::vector<Watch>& w, const Probe<S>& b, const Dense& dense) {
    const S te = found.t;
    r_.arcs.back().t1 = te;
    const Watch& c = w[found.watch];
    const Probe<S> here = probe_at(te, x, w);
    // A force event (liftoff, stick to slip) is an order-0 tie: it is decided at a look-ahead state on
    // I's flow where the crossing function is clearly negative, −η (proofs/simulate_method.md (c)).
    std::optional<std::pair<S, State<S>>> ahead;
    if (!has_derivative(c)) {
      // The guard reads projected states, so the look-ahead is located on them too: at a loose
      // tolerance the dense output's drift moves λ by more than η.
      const std::size_t i = found.watch;
      const auto on_manifold = [&](const S& t) {
        State<S> y = dense(t);
        project_.onto(t, input(t), y, r_.mode);
        return std::pair<S, State<S>>{t, std::move(y)};
      };
      const auto crossing = [&](const std::pair<S, State<S>>& y) { return S(probe_at(y.first, y.second, w).g[i]); };
      using std::sqrt;
      const S eta = sqrt(S(std::numeric_limits<S>::epsilon())) * (S(1) + b.zero[i] / Tolerance<S>::relative());
      ahead.emplace(on_manifold(b.t));
      const S gb = crossing(*ahead) + eta;
      if (gb < S(0)) {
        // Where the projection alone already puts it below −η at te, te itself is the look-ahead:
        // the end of the piece may lie past another watch's crossing (test
        // SimulateLookAhead.ProjectedCrossingBelowEtaLooksAheadAtTheEventItself).
        const auto at_te = on_manifold(te);
        const S pe = crossing(at_te) + eta;
        if (pe > S(0)) ahead.emplace(on_manifold(locate([&](const S& t) { return S(crossing(on_manifold(t)) + eta); }, te, b.t, pe, gb)));
        else ahead.emplace(at_te);
      }
    }
    if (c.cause == EventCause::impact) {
      // Simultaneous impacts: every inactive gap whose root is te to the scalar's precision
      // (|a_j| ≤ |A_j qd| τ + its zero tolerance, τ = 2¹⁰ ε (1 + |te|)) is snapped with it, so the
      // guard sees all of them touching and decides with the full scope.
      Mode snapped = r_.mode.with(c.constraint);
      const S tau = Tolerance<S>::absolute(S(S(1) + abs_value(te)));
      for (std::size_t i = 0; i < w.size(); ++i)
        if (w[i].cause == EventCause::impact && abs_value(here.g[i]) <= abs_value(here.dg[i]) * tau + here.zero[i])
          snapped = snapped.with(w[i].constraint);
      project_.position(te, input(te), x, snapped, S(0), true);
    } else if (c.cause == EventCause::slip_to_stick) {
      // q onto I's manifold first: settle's projection onto I would otherwise move q after the slip
      // was zeroed and leave A_i qd at the drift's size (1.7e-43 in mp50 at tol 1e-30), which the
      // guard reads as still sliding (test SimulateStart.ASlipThatSticksIsZeroedOnTheManifold).
      project_.position(te, input(te), x, r_.mode);
      project_.velocity(te, input(te), x, r_.mode.with(c.constraint));
    }
    r_.t = te;
    r_.x = x;
    settle(c.cause, c.constraint, ahead);
  }

  /// The output points of the current arc up to t: with an output_step, its start t0 and t0 + k·output_step
  /// (k counted, so no rounding accumulates) not yet recorded; else t itself, the end of a step.
  template <class Dense> void record_until(std::size_t& k, const S& t, const Dense& dense) {
    if (!o_.record) return;
    if (o_.output_step > S(0)) {
      const S t0 = r_.arcs.back().t0;
      for (S next = t0 + S(k) * o_.output_step; !(t < next); next = t0 + S(++k) * o_.output_step) sample(next, dense(next));
    } else {
      sample(t, dense(t));
    }
  }

  /// A dense output point at the current transition count j. One per instant and j (docs/protocol.md §4.10):
  /// a point at the (t, j) of the last one is that one — an arc's start, already settle's sample; an event
  /// or `until` on an output point. The two rows of an event differ in j.
  void sample(const S& t, const State<S>& x) {
    if (!o_.record) return;
    if (!r_.trajectory.empty() && r_.trajectory.back().t == t && r_.trajectory.back().j == r_.events.size()) return;
    const Snapshot<S> s = snap(t, x);
    r_.trajectory.push_back({t, r_.events.size(), r_.mode, x.q, x.qd, acceleration(s).second, s.gap});
  }

  // ---- events ---------------------------------------------------------------------------------

  /// The guard decides at (t, x) in the current mode, and chains follow until the mode stays.
  void settle(EventCause cause, std::optional<std::size_t> constraint, std::optional<std::pair<S, State<S>>> ahead) {
    const std::size_t bound = 2 * K_.size() + 2;
    bool by_trend = false;
    project_.onto(r_.t, input(r_.t), r_.x, r_.mode);  // the guard reads the simulator's own state
    for (std::size_t chain = 0;; ++chain) {
      if (chain > bound) {
        stop(SimulationStatus::instantaneous_cycle,
             "more than 2|K| + 2 = " + std::to_string(bound) + " transitions at t = " + to_string(r_.t));
        return;
      }
      const Snapshot<S> s = snap(r_.t, r_.x);
      // Trends at order 0 only: the guard's jets hold u constant, while an execution's u(t) moves.
      GuardResult<S> g = guard(s, r_.mode, 0);
      // A force event is an order-0 tie (λ_k = 0 and the gap's acceleration 0): the first-order trend
      // decides, read by the guard at the look-ahead state on I's flow. A chain at such an instant has
      // no impact, so its resets are identities and every step of it is decided there too.
      if (chain == 0 && ahead && g.kind == Case::non_impulsive) by_trend = true;
      if (by_trend) {
        GuardResult<S> later = guard(snap(ahead->first, ahead->second), r_.mode, 0);
        RBHD_THROW_UNLESS(chain > 0 || !later.stays, "step_failure",
                          "at t = " << to_string(r_.t) << " a " << to_string(cause) << " of '" << K_[*constraint].name
                                    << "' crosses zero, yet mode " << K_.label(r_.mode) << " stays admissible after it");
        g.admissible = std::move(later.admissible);
      }
      if (g.admissible.empty()) {
        stop(SimulationStatus::no_admissible_mode, "no admissible mode at t = " + to_string(r_.t) + " from mode " + K_.label(r_.mode));
        return;
      }
      if (g.admissible.size() > 1) {
        r_.admissible = g.admissible;
        std::string list;
        for (const auto& c : g.admissible) list += (list.empty() ? "" : ", ") + K_.label(c.mode);
        stop(SimulationStatus::ambiguous, "several admissible modes at t = " + to_string(r_.t) + ": " + list);
        return;
      }
      const Candidate<S>& c = g.admissible.front();
      if (c.mode == r_.mode) {
        slip_ = c.slip;
        sample(r_.t, r_.x);
        return;
      }
      const ResetResult<S> R = reset(s, r_.mode, c.mode, c.slip);
      record(chain == 0 ? cause : EventCause::chain, chain == 0 ? constraint : std::nullopt, g.kind, c, R);
      if (stopped_) return;
    }
  }

  /// The transition to candidate c with reset R: the event, the new mode and state, and the limits.
  void record(EventCause cause, std::optional<std::size_t> constraint, Case kind, const Candidate<S>& c, const ResetResult<S>& R) {
    Event<S> e;
    e.t = r_.t;
    e.j = r_.events.size() + 1;
    e.from = r_.mode;
    e.to = c.mode;
    e.cause = cause;
    e.constraint = constraint;
    e.kind = kind;
    e.q = r_.x.q;
    e.qd_minus = r_.x.qd;
    e.qd_plus = R.qd;
    if (kind == Case::impulsive) e.impulse = R.impulse;
    e.slip = c.slip;
    r_.events.push_back(e);
    r_.x.qd = R.qd;
    r_.mode = c.mode;
    slip_ = c.slip;
    // qd⁺ carries rounding of the size of qd⁻: the projection again (idempotent in exact arithmetic)
    // brings A_J qd⁺ to the rounding of qd⁺ itself, which is what D_J's test measures.
    project_.velocity(r_.t, input(r_.t), r_.x, r_.mode);
    if (r_.events.size() >= o_.max_events) {
      stop(SimulationStatus::step_failure, "more than " + std::to_string(o_.max_events) + " events (options.max_events)");
      return;
    }
    if (kind == Case::impulsive) impact_instant(e);
  }

  /// Kinetic energy ½ qdᵀ M(q) qd.
  S kinetic(const Vec<S>& q, const Vec<S>& qd) const { return S(qd.dot(m_.mass(q) * qd) / S(2)); }

  /// Zeno (rbhd/hybrid/simulate/zeno.hpp): after each impact at a new instant, follow the impacts
  /// until the bracket of t∞ is `zeno_width` narrow, then stop or continue past the limit.
  void impact_instant(const Event<S>& e) {
    if (!instants_.empty() && !(instants_.back() < e.t)) return;
    instants_.push_back(e.t);
    kinetics_.push_back(kinetic(e.q, e.qd_plus));
    std::vector<S> seen;
    const auto z = bracket(o_.zeno_window, seen);
    if (!z || until_ < z->lower) return;
    const S width = z->upper - z->lower, size = std::max(abs_value(z->upper), S(z->upper - t0_));
    const std::size_t n = seen.size();
    // Narrow enough, or the intervals are down to the instants' own precision (nothing more to learn).
    const S last = seen[n - 1] - seen[n - 2];
    if (width <= o_.zeno_width * size || last < S(S(std::numeric_limits<S>::epsilon()) * S(1 << 20) * (S(1) + abs_value(e.t))))
      accumulate(*z);
  }

  /// The bracket of t∞ from the impact instants over `window` intervals. Impacts that alternate
  /// between two contacts (a point driven into a corner: a long interval after one wall, a short one
  /// after the other) shrink geometrically every second impact, so the instants are read with
  /// stride 1, then 2 (`seen`: the instants read).
  std::optional<AccumulationBracket<S>> bracket(int window, std::vector<S>& seen) {
    using std::sqrt;
    for (std::size_t stride = 1; stride <= 2; ++stride) {
      seen.clear();
      for (std::size_t k = (instants_.size() - 1) % stride; k < instants_.size(); k += stride) seen.push_back(instants_[k]);
      const std::size_t n = kinetics_.size();
      const S before = n > stride ? kinetics_[n - 1 - stride] : S(0);
      speed_ratio_ = before > S(0) ? S(sqrt(S(kinetics_.back() / before))) : S(1);
      if (auto z = zeno_bracket(seen, speed_ratio_, window)) return z;
    }
    return std::nullopt;
  }

  /// t∞ ∈ z: stop with zeno, or go on from the limit.
  void accumulate(const AccumulationBracket<S>& z) {
    r_.accumulation = z;
    r_.accumulation_time = S((z.lower + z.upper) / S(2));
    if (o_.zeno == ZenoPolicy::stop || until_ < z.upper) {
      stop(SimulationStatus::zeno, "impacts accumulate at t∞ ∈ [" + to_string(z.lower) + ", " + to_string(z.upper) + "]");
      return;
    }
    to_limit(*r_.accumulation_time);
  }

  /// An arc ended where it began twice after an impact at this instant: the impacts come faster than
  /// the run resolves them (their velocities are down to its tolerance). If the last instants shrink
  /// geometrically (a window of 3), t∞ is bracketed from them and the run goes on as for zeno.
  bool unresolved_impacts() {
    std::vector<S> seen;
    const auto z = instants_.size() >= 4 ? bracket(3, seen) : std::nullopt;
    if (z) accumulate(*z);
    return z.has_value();
  }

  /// The limit of accumulating impacts at t∞ (zeno.hpp, limit_mode): q projected onto the limit
  /// mode's gaps and qd M-orthogonally onto its rows; then settle's loop decides there.
  void to_limit(const S& t_inf) {
    std::vector<State<S>> after;
    for (std::size_t back = 0; back < 3 && back < r_.events.size(); ++back) {
      const Event<S>& e = r_.events[r_.events.size() - 1 - back];
      after.push_back(State<S>{e.q, e.qd_plus});
    }
    const Mode Z = limit_mode(snap(r_.t, r_.x), after, speed_ratio_, [&](const State<S>& x) { return snap(r_.t, x); });
    State<S> x = r_.x;
    project_.onto(t_inf, input(t_inf), x, Z);
    Candidate<S> c;
    c.mode = Z;
    ResetResult<S> R;
    R.qd = x.qd;
    r_.x.q = x.q;
    r_.t = t_inf;  // the tail [t_n, t∞] holds the infinitely many impacts: no arc is recorded for it
    instants_.clear();
    kinetics_.clear();
    record(EventCause::zeno_limit, std::nullopt, Case::non_impulsive, c, R);
  }
};

}  // namespace detail

template <Model Mdl>
std::optional<Root<typename Mdl::Scalar>> arc_root(const Mdl& m, const InputFunction<typename Mdl::Scalar>& u,
                                                   const RootQuery<typename Mdl::Scalar>& q,
                                                   const SimulationOptions<typename Mdl::Scalar>& options) {
  return detail::Execution<Mdl>(m, u, q.t, options).root(q);
}

template <Model Mdl>
Simulation<typename Mdl::Scalar> simulate(const Mdl& m, Mode I0, const State<typename Mdl::Scalar>& x0,
                                          const InputFunction<typename Mdl::Scalar>& u,
                                          const typename Mdl::Scalar& until,
                                          const SimulationOptions<typename Mdl::Scalar>& options,
                                          const typename Mdl::Scalar& t0) {
  using S = typename Mdl::Scalar;
  RBHD_THROW_UNLESS(!is_not_finite(until) && !is_not_finite(t0), "not_a_number", "until and t0 must be finite");
  RBHD_THROW_UNLESS(t0 <= until, "usage", "until (" << to_string(until) << ") is before t0 (" << to_string(t0) << ")");
  RBHD_THROW_UNLESS(options.tol >= S(0) && options.samples >= 1 && options.zeno_width > S(0), "usage",
                    "options: tol ≥ 0, samples ≥ 1 and zeno_width > 0");
  return detail::Execution<Mdl>(m, u, until, options).run(I0, x0, t0);
}

}  // namespace rbhd
