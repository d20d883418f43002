// rbhd — executions: the watched functions of an arc in mode I (docs/conventions.md §6). Each event is a watched
// function reaching zero from above:
//   impact         a_k(q) of a normal k ∉ I                        (derivative A_k qd);
//   liftoff        λ_k of a normal k ∈ I;
//   stick_to_slip  U_i(λ) = μ_i λ_α(i) − |λ_i| of a tangential i ∈ I (the face of the cone (2));
//   slip_to_stick  s_i A_i qd of a sliding row i                    (derivative s_i (A_i q̈ + Ȧ_i qd)).
// Each has a zero tolerance: below −zero it has clearly crossed.
#pragma once

#include "rbhd/hybrid/simulate.hpp"

#include <algorithm>
#include <vector>

namespace rbhd::detail {

/// What a watched function is: its cause, its constraint, and the slip sign s_i of a sliding row.
struct Watch {
  EventCause cause;
  std::size_t constraint;
  int sign = 1;
};

/// The value of one watched function at one state, its derivative along the flow where it is known
/// (gaps and sliding velocities; 0 otherwise) and its zero tolerance.
template <class S> struct Watched {
  S value, derivative, zero;
};

/// The watches of an arc in mode I with slip s.
inline std::vector<Watch> watches(const ConstraintSet& K, Mode I, SlidingFriction sliding, const Slip& slip) {
  std::vector<Watch> w;
  const Mode slides = sliding_rows(K, I, sliding);
  for (std::size_t k = 0; k < K.size(); ++k) {
    if (K.is_normal(k)) w.push_back({I.contains(k) ? EventCause::liftoff : EventCause::impact, k});
    else if (I.contains(k)) w.push_back({EventCause::stick_to_slip, k});
    else if (slides.contains(k)) w.push_back({EventCause::slip_to_stick, k, slip.at(k)});
  }
  return w;
}

inline bool has_derivative(const Watch& w) { return w.cause == EventCause::impact || w.cause == EventCause::slip_to_stick; }

/// impact: the gap a_k(q), falling at A_k qd.
template <class S> Watched<S> impact_watch(const Snapshot<S>& s, std::size_t k) {
  return {s.gap[static_cast<Eigen::Index>(k)], s.velocity(k), Tolerance<S>::absolute(s.gap_scale(k))};
}

/// liftoff: the normal force λ_k, against the size of the forces of the arc.
template <class S> Watched<S> liftoff_watch(const S& lambda_k, const S& force_scale) {
  return {lambda_k, S(0), Tolerance<S>::absolute(force_scale)};
}

/// stick_to_slip: U_i = μ_i λ_α(i) − |λ_i|.
template <class S> Watched<S> stick_to_slip_watch(const S& mu, const S& normal, const S& tangential, const S& force_scale) {
  return {S(mu * normal - abs_value(tangential)), S(0), Tolerance<S>::absolute(S(force_scale * (S(1) + mu)))};
}

/// slip_to_stick: s_i A_i qd, with its derivative s_i (A_i q̈ + Ȧ_i qd) along the flow.
template <class S> Watched<S> slip_to_stick_watch(const Snapshot<S>& s, std::size_t i, int sign, const Vec<S>& qdd) {
  const auto row = static_cast<Eigen::Index>(i);
  const S si(sign);
  return {S(si * s.velocity(i)), S(si * (s.A.row(row).dot(qdd) + s.Adot_qd[row])), Tolerance<S>::absolute(s.velocity_scale(i))};
}

/// Every watch at one state of the arc: q̈ and λ of the arc's mode at the snapshot, and each value.
template <class S> struct Probe {
  S t;
  State<S> x;
  std::vector<S> g, dg, zero;  ///< values, derivatives, zero tolerances, in the watches' order
};

template <class S>
Probe<S> probe(const Snapshot<S>& s, Mode I, const Vec<S>& qdd, const Vec<S>& lambda, const std::vector<Watch>& w) {
  Probe<S> p;
  p.t = s.t;
  p.x = State<S>{s.q, s.qd};
  const auto rows = I.indices();
  const auto force = [&](std::size_t k) {
    return S(lambda[static_cast<Eigen::Index>(std::find(rows.begin(), rows.end(), k) - rows.begin())]);
  };
  S force_scale = S(0);
  for (Eigen::Index i = 0; i < lambda.size(); ++i) force_scale += abs_value(S(lambda[i]));
  force_scale += max_abs<S>(Mat<S>(s.f)) + max_abs<S>(Mat<S>(s.Adot_qd));
  const ConstraintSet& K = s.constraints();
  for (const Watch& c : w) {
    Watched<S> v;
    switch (c.cause) {
      case EventCause::impact: v = impact_watch(s, c.constraint); break;
      case EventCause::liftoff: v = liftoff_watch(force(c.constraint), force_scale); break;
      case EventCause::stick_to_slip:
        v = stick_to_slip_watch(S(s.mu[static_cast<Eigen::Index>(c.constraint)]), force(K.alpha(c.constraint)),
                                force(c.constraint), force_scale);
        break;
      default: v = slip_to_stick_watch(s, c.constraint, c.sign, qdd);
    }
    p.g.push_back(v.value);
    p.dg.push_back(v.derivative);
    p.zero.push_back(v.zero);
  }
  return p;
}

}  // namespace rbhd::detail
