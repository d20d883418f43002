// rbhd — executions: the flow F_I of one arc's mode I and slip s (docs/conventions.md §6), read at
// the run's scales (proofs/simulate_method.md (f)): q̈ and λ at a state, every watched function there,
// and the right-hand side (q̇, q̈) the steppers integrate.
#pragma once

#include "rbhd/core/odeint.hpp"
#include "rbhd/hybrid/flow.hpp"
#include "rbhd/hybrid/simulate/projection.hpp"
#include "rbhd/hybrid/simulate/watch.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace rbhd::detail {

/// odeint's state vector (q, then qd) and back.
template <class S> State<S> split(const std::vector<S>& v) {
  auto [q, qd] = odeint_split<S>(v);
  return {std::move(q), std::move(qd)};
}
template <class S> std::vector<S> join(const State<S>& x) { return odeint_join<S>(x.q, x.qd); }

/// u(t) of model m; an empty input function is u = 0.
template <Model Mdl, class S = typename Mdl::Scalar> Vec<S> input_at(const Mdl& m, const InputFunction<S>& u, const S& t) {
  return u ? u(t) : Vec<S>(Vec<S>::Zero(m.inputs()));
}

/// F_I of mode I with slip s of model m under input u. Snapshots carry the run's floor (the
/// projector's); every flow solve is counted in `evaluations` (SimulationStats::evaluations).
template <Model Mdl> struct ModeFlow {
  using S = typename Mdl::Scalar;
  using Vector = std::vector<S>;

  const Mdl& m;
  const InputFunction<S>& u;
  const Projector<Mdl>& project;
  Mode I;
  Slip slip;
  std::size_t& evaluations;

  Vec<S> input(const S& t) const { return input_at(m, u, t); }
  Snapshot<S> snap(const S& t, const State<S>& x) const { return project.snap(t, input(t), x); }

  /// q̈ and λ of I at a snapshot (no domain check: stages may leave it slightly).
  std::pair<Vec<S>, Vec<S>> acceleration(const Snapshot<S>& s) const {
    ++evaluations;
    const ContactSystem<S> sys = contact_system(s, I, slip, Case::non_impulsive);
    RBHD_THROW_UNLESS(sys.force.consistent, "singular_constraints",
                      "the constraint equations of mode " << m.constraints().label(I) << " have no solution at t = " << to_string(s.t));
    Vec<S> lambda = admissible_witness(s, sys).first;
    return {sys.motion(lambda), std::move(lambda)};
  }

  /// Every watch of w at (t, x) (watch.hpp).
  Probe<S> probe_at(const S& t, const State<S>& x, const std::vector<Watch>& w) const {
    const Snapshot<S> s = snap(t, x);
    const auto [qdd, lambda] = acceleration(s);
    return probe(s, I, qdd, lambda, w);
  }

  /// The steppers' right-hand side (q̇, q̈); it refers to this flow, which must outlive it.
  auto rhs() const {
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
};

}  // namespace rbhd::detail
