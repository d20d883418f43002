// rbhd — executions: the state at an arc's event, before the guard decides (docs/conventions.md §6).
//
//   impact:         every gap whose root is the event's time to the scalar's precision is snapped with
//                   the one that crossed, so the guard (5) sees all of them touching;
//   slip_to_stick:  q onto I's manifold, then the slip velocity zeroed;
//   force events:   (liftoff, stick to slip) an order-0 tie, decided at a look-ahead state on F_I where
//                   the crossing function is clearly negative (proofs/simulate_method.md (c)).
#pragma once

#include "rbhd/hybrid/simulate/locate.hpp"
#include "rbhd/hybrid/simulate/mode_flow.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace rbhd::detail {

/// An event of an arc, ready for the guard: its time, cause and constraint, the snapped state, and
/// for a force event the look-ahead (t_l, x(t_l)) the guard reads the trend at.
template <class S> struct ArcEvent {
  S t;
  EventCause cause;
  std::size_t constraint;
  State<S> x;
  std::optional<std::pair<S, State<S>>> ahead;
};

/// The event `found` of watch set w on flow f, with state x at found.t, in the piece of the step that
/// ended at probe b; `dense(t)` is the step's dense output.
template <Model Mdl, class Dense, class S = typename Mdl::Scalar>
ArcEvent<S> event_at(const ModeFlow<Mdl>& f, const Found<S>& found, State<S> x, const std::vector<Watch>& w, const Probe<S>& b,
                     const Dense& dense) {
  const S te = found.t;
  const Watch& c = w[found.watch];
  const Probe<S> here = f.probe_at(te, x, w);
  const Projector<Mdl>& project = f.project;
  std::optional<std::pair<S, State<S>>> ahead;
  if (!has_derivative(c)) {
    // The guard reads projected states, so the look-ahead is located on them too: at a loose
    // tolerance the dense output's drift moves λ by more than η.
    const std::size_t i = found.watch;
    const auto on_manifold = [&](const S& t) {
      State<S> y = dense(t);
      project.onto(t, f.input(t), y, f.I);
      return std::pair<S, State<S>>{t, std::move(y)};
    };
    const auto crossing = [&](const std::pair<S, State<S>>& y) { return S(f.probe_at(y.first, y.second, w).g[i]); };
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
    Mode snapped = f.I.with(c.constraint);
    const S tau = Tolerance<S>::absolute(S(S(1) + abs_value(te)));
    for (std::size_t i = 0; i < w.size(); ++i)
      if (w[i].cause == EventCause::impact && abs_value(here.g[i]) <= abs_value(here.dg[i]) * tau + here.zero[i])
        snapped = snapped.with(w[i].constraint);
    project.position(te, f.input(te), x, snapped, S(0), true);
  } else if (c.cause == EventCause::slip_to_stick) {
    // q onto I's manifold first: settle's projection onto I would otherwise move q after the slip
    // was zeroed and leave A_i qd at the drift's size, far above rounding, which the guard reads as
    // still sliding (test SimulateStart.ASlipThatSticksIsZeroedOnTheManifold).
    project.position(te, f.input(te), x, f.I);
    project.velocity(te, f.input(te), x, f.I.with(c.constraint));
  }
  return ArcEvent<S>{te, c.cause, c.constraint, std::move(x), std::move(ahead)};
}

}  // namespace rbhd::detail
