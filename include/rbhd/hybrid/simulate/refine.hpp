// rbhd — executions: the last digits of an event time (proofs/simulate_method.md (h)).
//
// A crossing located on a step's dense output carries the interpolant's error, which for
// Dormand–Prince's order-4 interpolant is far above the step's own (order 5, within tol). The root
// is refined by Newton's method on the watched function g along states reached by the method itself
// from the step's start t_a (core/odeint.hpp, integrate_to), g and ġ read at each:
//   t_{m+1} = t_m − g(x(t_m)) / ġ(x(t_m)),
// until the correction is down to the scalar's rounding of t. The refined root is kept only if it
// lies in the step and |g| there is no larger than at the located root, both on reached states; so
// refining never moves an event out of its step nor to a worse root.
#pragma once

#include "rbhd/model/model.hpp"

#include <limits>
#include <utility>

namespace rbhd::detail {

/// The crossing t0 ∈ (ta, tb] of a watched function, refined. `reach(t)` is the state at t reached
/// from the step's start; `watched(t, x)` is (g, ġ) there. Returns the time and its reached state.
template <class S, class Reach, class Watched>
std::pair<S, State<S>> refine(const S& t0, const S& ta, const S& tb, Reach&& reach, Watched&& watched) {
  const S rounding = S(4) * S(std::numeric_limits<S>::epsilon()) * (S(1) + abs_value(t0));
  State<S> x0 = reach(t0);
  std::pair<S, S> here = watched(t0, x0);  // (g, ġ) at (t, x)
  const S g0 = here.first;
  S t = t0;
  State<S> x = x0;
  for (int iteration = 0; iteration < 6; ++iteration) {
    if (!(here.second < S(0)) && !(here.second > S(0))) break;  // a zero slope (or not a number): no step
    const S step = here.first / here.second;
    const S next = t - step;
    if (!(ta < next) || tb < next) break;
    t = next;
    x = reach(t);
    here = watched(t, x);
    if (!(abs_value(step) > rounding)) break;
  }
  if (abs_value(g0) < abs_value(here.first)) return {t0, std::move(x0)};
  return {t, std::move(x)};
}

}  // namespace rbhd::detail
