// rbhd — executions: the loop (docs/conventions.md §6; the method in rbhd/hybrid/simulate.hpp).
//
//   run:     check the user's start state strictly (D_I0), set the run's scales, settle at t0, then
//            arcs until `until` or a stop;
//   arc:     integrate F_I step by step; the first crossing of a watched function in a step ends the
//            arc at the event; otherwise correct the drift and go on (arc.hpp);
//   event:   snap the state at the crossing (event.hpp), then settle;
//   settle:  the guard decides at the (projected) state; one admissible element → reset and repeat
//            until the mode stays (a chain, at most 2|K| + 2 steps); none → no_admissible_mode;
//            several → ambiguous; accumulating impacts → zeno (or its limit) (chain.hpp, impacts.hpp).
#pragma once

#include "rbhd/hybrid/scope.hpp"
#include "rbhd/hybrid/simulate.hpp"
#include "rbhd/hybrid/simulate/arc.hpp"
#include "rbhd/hybrid/simulate/chain.hpp"
#include "rbhd/hybrid/simulate/impacts.hpp"
#include "rbhd/hybrid/simulate/output.hpp"
#include "rbhd/hybrid/simulate/projection.hpp"
#include "rbhd/hybrid/simulate/refine.hpp"
#include "rbhd/hybrid/simulate/run.hpp"

#include <optional>
#include <string>
#include <utility>

namespace rbhd {

namespace detail {

/// One execution of model m under input u until `until`: its arcs (ArcStepping) and the chains at
/// their events (Chain), composed over one run.
template <Model Mdl> class Execution {
 public:
  using S = typename Mdl::Scalar;

  Execution(const Mdl& m, const InputFunction<S>& u, const S& until, const SimulationOptions<S>& o)
      : m_(m), u_(u), until_(until), o_(o) {
    if (o_.tol == S(0)) o_.tol = default_simulation_tolerance<S>();
  }

  Simulation<S> run(Mode I0, const State<S>& x0, const S& t0) {
    Run<S> run;
    run.result.t = t0;
    run.result.mode = I0;
    run.result.x = x0;
    const Snapshot<S> s0 = snapshot(m_, x0, Input<S>{t0, input_at(m_, u_, t0)});
    require_in_domain(s0, I0);  // a user's input: the strict test; errors before starting are thrown
    Projector<Mdl> project{m_, run_scales(s0, S(until_ - t0))};
    Progress<S> progress(o_.progress);
    const Output<S> output{o_.record, o_.output_step};
    ImpactInstants<S> impacts;
    Chain<Mdl> chain(m_, u_, o_, t0, until_, project, output, impacts);
    ArcStepping<Mdl> arc(m_, u_, o_, until_, project, output, progress);
    // An arc that ends at its own start twice at the last impact's instant: impacts faster than the
    // run resolves them, taken to their limit if their instants shrink geometrically.
    const auto unresolved = [&](const S& t) {
      if (impacts.is_new(t)) return false;
      const auto a = impacts.unresolved();
      if (a) chain.accumulate(run, *a);
      return a.has_value();
    };
    try {
      chain.settle(run, EventCause::start, std::nullopt, std::nullopt);
      while (!run.stopped) {
        if (!(run.result.t < until_)) {
          run.result.status = SimulationStatus::reached_time;
          break;
        }
        std::optional<ArcEvent<S>> e;
        with_dense_stepper(o_.tol, o_.max_step, [&](const auto& stepper) { e = arc(stepper, run, unresolved); });
        if (!e) continue;
        run.result.t = e->t;
        run.result.x = std::move(e->x);
        chain.settle(run, e->cause, e->constraint, std::move(e->ahead));
      }
    } catch (const Error& e) {
      if (!is_step_failure(e)) throw;
      run.stop(SimulationStatus::step_failure, std::string(e.code()) + ": " + e.what());
    }
    return std::move(run.result);
  }

 private:
  const Mdl& m_;
  const InputFunction<S>& u_;
  S until_;
  SimulationOptions<S> o_;
};

}  // namespace detail

template <Model Mdl>
std::optional<Root<typename Mdl::Scalar>> arc_root(const Mdl& m, const InputFunction<typename Mdl::Scalar>& u,
                                                   const RootQuery<typename Mdl::Scalar>& q,
                                                   const SimulationOptions<typename Mdl::Scalar>& options) {
  return detail::ArcRoot<Mdl>(m, u, options)(q);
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
