// rbhd — executions: locating events on a step's dense output (docs/conventions.md §6; proofs/simulate_method.md (a)).
//
// Each step is cut into pieces; in each piece a watched function that is clearly below zero at the
// end is located by TOMS 748 to the scalar's precision. A gap or sliding velocity whose derivative
// goes from negative to positive inside a piece has its minimum located too; if it is below zero
// there, the crossing before it is the event, so a dip below zero and back within one step (grazing)
// is found although both ends are positive; one that starts at zero and rises first is found after
// its maximum.
#pragma once

#include "rbhd/hybrid/simulate/watch.hpp"

#include <boost/math/tools/toms748_solve.hpp>

#include <limits>
#include <optional>

namespace rbhd::detail {

/// A root of f in [a, b], f(a) > 0 ≥ f(b), to the scalar's precision; returns the end before it.
/// A bracket of no length (a piece or a look-ahead at the resolution of t) is its own root: TOMS 748
/// refuses a ≥ b.
template <class S, class F> S locate(F&& f, const S& a, const S& b, const S& fa, const S& fb) {
  using boost::math::tools::eps_tolerance;
  if (!(a < b)) return a;
  std::uintmax_t iterations = 200;
  const auto bracket =
      boost::math::tools::toms748_solve(f, a, b, fa, fb, eps_tolerance<S>(std::numeric_limits<S>::digits - 2), iterations);
  return bracket.first;
}

/// The earliest crossing in a piece: its time and the watch.
template <class S> struct Found {
  S t;
  std::size_t watch;
};

/// The earliest event in the piece [a, b], from the probes at its ends; `at(t)` probes the dense
/// output at t.
template <class S, class At>
std::optional<Found<S>> scan(const At& at, const std::vector<Watch>& w, const Probe<S>& a, const Probe<S>& b) {
  std::optional<Found<S>> best;
  const auto value = [&](std::size_t i) { return [&, i](const S& t) { return S(at(t).g[i]); }; };
  for (std::size_t i = 0; i < w.size(); ++i) {
    std::optional<S> t;
    if (b.g[i] < -b.zero[i]) {  // clearly below zero at b
      if (a.g[i] > S(0)) {
        t = locate(value(i), a.t, b.t, a.g[i], b.g[i]);
      } else if (has_derivative(w[i]) && a.dg[i] > S(0) && b.dg[i] < S(0)) {
        // Zero at a (it has just left zero, e.g. a corner lifting off the floor at an impact of
        // another) and rising: it crosses down after its maximum, unless it never rose above zero.
        const S tm = locate([&](const S& t) { return S(at(t).dg[i]); }, a.t, b.t, a.dg[i], b.dg[i]);
        const Probe<S> pm = at(tm);
        t = pm.g[i] > S(0) ? locate(value(i), tm, b.t, pm.g[i], b.g[i]) : a.t;
      } else if (has_derivative(w[i]) && abs_value(a.g[i]) <= a.zero[i]) {
        // Zero at a with rate zero to rounding (a corner lifted in a chain after its plastic impact)
        // and a rise of second order: the first point of a halving toward a where it is above zero
        // starts the bracket of the crossing; if there is none, it never rose and the crossing is at a
        // (test SimulateStart.ACornerLiftedInAChainIsNotAnImpactAtOnce).
        t = a.t;
        S m = b.t;
        for (int k = 0; k < std::numeric_limits<S>::digits && a.t < m; ++k) {
          m = S(a.t + (m - a.t) / S(2));
          const S gm = at(m).g[i];
          if (gm > S(0)) {
            t = locate(value(i), m, b.t, gm, b.g[i]);
            break;
          }
        }
      } else {
        t = a.t;
      }
    } else if (has_derivative(w[i]) && a.g[i] > S(0) && a.dg[i] < S(0) && b.dg[i] > S(0)) {
      // A minimum inside the piece, where the derivative vanishes: below zero there → a crossing
      // before it, which end-point signs alone would miss (grazing).
      const S tm = locate([&](const S& t) { return S(-at(t).dg[i]); }, a.t, b.t, S(-a.dg[i]), S(-b.dg[i]));
      const Probe<S> pm = at(tm);
      if (pm.g[i] < -pm.zero[i]) t = locate(value(i), a.t, tm, a.g[i], pm.g[i]);
    }
    if (t && (!best || *t < best->t)) best = Found<S>{*t, i};
  }
  return best;
}

}  // namespace rbhd::detail
