// rbhd — executions: ill-conditioned event roots asked again (proofs/simulate_method.md (j)).
//
//   which:   a gap or slip velocity whose rate at the root is small against its scale, so that the
//            rounding of the watched value moves the root by more than ε/4 of t (`refined`);
//   answer:  the root of one watch on one arc, from the arc's start, as its own computation: a query
//            in, a root out, nothing kept (ArcRoot, what arc_root and the command line's mp50
//            refinement evaluate).
#pragma once

#include "rbhd/hybrid/simulate/locate.hpp"
#include "rbhd/hybrid/simulate/mode_flow.hpp"
#include "rbhd/hybrid/simulate/run.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace rbhd::detail {

/// The root of a RootQuery's watch on F_{q.mode} from q.x0 (arc_root in rbhd/hybrid/simulate.hpp):
/// the model, input and options are its inputs, the query its argument, the root its value.
template <Model Mdl> class ArcRoot {
 public:
  using S = typename Mdl::Scalar;
  using Vector = std::vector<S>;

  ArcRoot(const Mdl& m, const InputFunction<S>& u, const SimulationOptions<S>& o) : m_(m), u_(u), o_(o) {
    if (o_.tol == S(0)) o_.tol = default_simulation_tolerance<S>();
  }

  std::optional<Root<S>> operator()(const RootQuery<S>& q) const {
    const std::vector<Watch> w = watches(m_.constraints(), q.mode, m_.sliding_friction(), q.slip);
    const auto i = static_cast<std::size_t>(std::find_if(w.begin(), w.end(), [&](const Watch& c) {
                                              return c.cause == q.cause && c.constraint == q.constraint;
                                            }) - w.begin());
    if (i == w.size() || !has_derivative(w[i]) || !(q.t0 < q.t)) return std::nullopt;
    // To t_lo, just before the root, with the stepper; from there one Runge–Kutta step of length
    // h ≤ 2·margin to each Newton iterate, its error O(h⁵) far below this scalar's tolerance.
    Projector<Mdl> project{m_, {}};
    std::size_t steps = 0, evaluations = 0;
    const ModeFlow<Mdl> f{m_, u_, project, q.mode, q.slip, evaluations};
    const auto rhs = f.rhs();
    const S margin = S(S(1e-9) * (S(1) + abs_value(q.t)));
    const S t_lo = q.t0 < q.t - margin ? S(q.t - margin) : q.t0;
    // The start is another scalar's rounding of a state on the manifold: onto this model's first, or
    // the rounding's offset from it enters the energy, and every later velocity, at the digits this
    // root is asked for (proofs/simulate_method.md (j), "The start of an arc").
    State<S> x0 = q.x0;
    project.floor = run_scales(snapshot(m_, x0, Input<S>{q.t0, f.input(q.t0)}), S(q.t - q.t0));
    project.onto(q.t0, f.input(q.t0), x0, q.mode);
    Vector x_lo = join(x0);
    bool reached = !(q.t0 < t_lo);
    with_dense_stepper(o_.tol, o_.max_step, [&](const auto& prototype) {
      if (reached) return;
      auto stepper = prototype;
      stepper.initialize(x_lo, q.t0, S((t_lo - q.t0) / S(16)));
      while (!reached && steps < o_.max_steps) {
        const auto span = stepper.do_step(rhs);
        ++steps;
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
      const Probe<S> p = f.probe_at(t, at(t), w);
      if (!(abs_value(p.dg[i]) > S(0))) return std::nullopt;
      const S step = p.g[i] / p.dg[i];
      t -= step;
      if (!(t_lo <= t && t <= q.t + margin)) return std::nullopt;
      if (abs_value(step) <= o_.tol * (S(1) + abs_value(t))) return Root<S>{t, at(t)};
    }
    return std::nullopt;
  }

 private:
  const Mdl& m_;
  const InputFunction<S>& u_;
  SimulationOptions<S> o_;
};

/// A root located on an arc, asked again if it is ill-conditioned: `asked` whether it was (one of
/// SimulationStats::refinements), `root` the answer if there is one within the step that holds it.
template <class S> struct Refined {
  bool asked = false;
  std::optional<Root<S>> root;
};

/// The root `found` of watch set w on the arc of flow f from (t0, x_start), with the dense state x
/// there, in the step [ta, tb]. Rounding of the watched value, ε·scale, moves the root by
/// ε·scale/|rate|; beyond ε/4 of t (the digits asked of an event time) the arc is asked again from
/// its start by `refine`, in the wider scalar of the refinement. Its root replaces the one found only
/// within [ta, tb].
template <Model Mdl, class S = typename Mdl::Scalar>
Refined<S> refined(const RootRefinement<S>& refine, const ModeFlow<Mdl>& f, const Found<S>& found, const std::vector<Watch>& w,
                   const S& t0, const State<S>& x_start, const State<S>& x, const S& ta, const S& tb) {
  const Watch& c = w[found.watch];
  if (!refine || !has_derivative(c)) return {};
  const Probe<S> p = f.probe_at(found.t, x, w);
  const S eps = S(std::numeric_limits<S>::epsilon());
  const S moved = p.zero[found.watch] / Tolerance<S>::relative() * eps / abs_value(p.dg[found.watch]);  // ε·scale/|rate|
  if (!(moved > eps / S(4) * abs_value(found.t))) return {};
  Refined<S> r;
  r.asked = true;
  try {
    r.root = refine(RootQuery<S>{f.I, f.slip, t0, x_start, c.cause, c.constraint, found.t});
  } catch (const Error& e) {
    if (!is_step_failure(e)) throw;
    r.root.reset();  // the wider model cannot follow the arc (e.g. singular there): the root found stays
  }
  if (r.root && !(ta <= r.root->t && r.root->t <= tb)) r.root.reset();
  return r;
}

}  // namespace rbhd::detail
