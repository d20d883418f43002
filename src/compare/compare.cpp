// compare (rbhd/compare/compare.hpp): the reference from the candidate's first state, then the report.
#include "compare/detail.hpp"

#include "rbhd/hybrid/flow.hpp"
#include "rbhd/hybrid/guard.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rbhd {

namespace {

using namespace compare_detail;

std::string text(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

std::string vec(const Vec<double>& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + text(v[i]);
  return s + ")";
}

/// The first state moved onto mode I's manifold (a_k = 0 for its normals, A_I qd = 0): Newton steps.
State<double> project_start(const CompareModel& m, Mode I, double t, State<double> x) {
  const ConstraintSet& K = *m.K;
  const Mode N = K.alpha(I);
  for (int it = 0; it < 4 && !N.empty(); ++it) {
    const Snapshot<double> s = m.snapshot(t, x);
    Mat<double> A(static_cast<Eigen::Index>(N.size()), s.n());
    Vec<double> a(A.rows());
    Eigen::Index r = 0;
    for (auto k : N.indices()) A.row(r) = s.A.row(static_cast<Eigen::Index>(k)), a[r++] = s.gap[static_cast<Eigen::Index>(k)];
    const Mat<double> W = A * s.Minv * A.transpose();
    x.q -= s.Minv * A.transpose() * W.completeOrthogonalDecomposition().solve(a);
  }
  x.qd = project_velocity(m.snapshot(t, x), I, x.qd);
  return x;
}

struct Difference {
  double t;
  std::string words;
};

}  // namespace

Comparison compare(const CompareModel& m, const CandidateTrajectory& c, const CompareOptions& o) {
  const ConstraintSet& K = *m.K;
  const std::size_t N = c.size();
  Comparison r;
  // The velocity tolerance: a velocity that is zero at the agreement asked of a state (tol) or at the
  // candidate's own digits, whichever is coarser, relative to the size of the velocity terms Σ_i |A_ki qd_i|
  // over the trajectory (Tolerance's rule, rbhd/core/scalar.hpp) — its model's and its own scales, not its
  // sampling.
  Rows rows = contact_rows(m, c);
  r.vel_tol = o.vel_tol;
  if (!(r.vel_tol > 0)) {
    const double terms = *std::max_element(rows.vel_scale.begin(), rows.vel_scale.end());
    r.vel_tol = std::max(o.tol, c.precision) * (1 + terms);
  }
  contact_sets(K, c, rows, o.gap_tol, r.vel_tol);

  // The start: the first row, in the given or inferred mode, on that mode's manifold.
  for (auto k : K.normals().indices())
    RBHD_THROW_UNLESS(rows.gap[0][static_cast<Eigen::Index>(k)] >= -o.gap_tol, "state_not_in_domain",
                      c.source << ": " << c.where[0] << ": the first state penetrates '" << K[k].name << "': its gap is "
                               << rows.gap[0][static_cast<Eigen::Index>(k)] << " < −gap_tol = " << -o.gap_tol);
  r.start_mode = o.mode.value_or(rows.set[0]);
  r.candidate_modes = !c.mode.empty();
  RBHD_THROW_UNLESS(r.start_mode.subset_of(K.all()) && K.alpha_closed(r.start_mode), "not_a_mode",
                    "the mode " << K.label(r.start_mode) << " holds a tangential row without its normal");
  const State<double> x0 = project_start(m, r.start_mode, c.t[0], c.x[0]);
  r.start_projection = std::max((x0.q - c.x[0].q).lpNorm<Eigen::Infinity>(), (x0.qd - c.x[0].qd).lpNorm<Eigen::Infinity>());
  try {
    r.reference = m.simulate(r.start_mode, x0, c.t.front(), c.t.back());
  } catch (const Error& e) {
    throw Error(e.code(), c.source + ": " + c.where[0] + " in mode " + K.label(r.start_mode) + ": " + e.what());
  }
  const DenseReference dense(r.reference, r.start_mode, x0, c.t.front(), m.snapshot);

  // Events, aligned.
  r.events = reference_events(r.reference);
  r.candidate_events = candidate_events(K, c, rows, o.gap_tol, r.vel_tol);
  r.extra_events = align(r.events, r.candidate_events, c.t, c.t.back() - c.t.front(), o.tol);
  for (const auto& e : r.events)
    if (!e.t_candidate) r.first_discrepancy = std::min(r.first_discrepancy.value_or(e.t_reference), e.t_reference);
  for (const auto& e : r.extra_events) r.first_discrepancy = std::min(r.first_discrepancy.value_or(e.t), e.t);

  // State errors at the candidate's rows; between a matched pair of event times the candidate may be on
  // either side of the jump, so the reference's states just before and after count too.
  const auto n = static_cast<Eigen::Index>(m.coordinates.size());
  Vec<double> scale = Vec<double>::Zero(2 * n);
  for (const auto& x : c.x) scale = scale.cwiseMax((Vec<double>(2 * n) << x.q, x.qd).finished().cwiseAbs());
  r.error_total.per_component = r.error_before.per_component = std::vector<double>(static_cast<std::size_t>(2 * n), 0.0);
  std::optional<double> first_exceeds;
  r.reference_at_rows.resize(N);
  for (std::size_t i = 0; i < N; ++i) {
    std::vector<State<double>> options = dense.at(c.t[i]);
    if (options.empty()) continue;
    for (const auto& e : r.events)
      if (e.t_candidate && c.t[i] >= std::min(e.t_reference, *e.t_candidate) && c.t[i] <= std::max(e.t_reference, *e.t_candidate))
        for (auto& x : dense.at(e.t_reference)) options.push_back(std::move(x));
    Vec<double> best;
    double best_rel = 0;
    for (const auto& x : options) {
      const Vec<double> d = (Vec<double>(2 * n) << x.q - c.x[i].q, x.qd - c.x[i].qd).finished().cwiseAbs();
      const double rel = (d.array() / (1 + scale.array())).maxCoeff();
      if (best.size() == 0 || rel < best_rel) best = d, best_rel = rel, r.reference_at_rows[i] = x;
    }
    if (best_rel > o.tol && !first_exceeds) first_exceeds = c.t[i];
    for (StateError* e : {&r.error_total, &r.error_before}) {
      if (e == &r.error_before && r.first_discrepancy && c.t[i] > *r.first_discrepancy) continue;
      for (Eigen::Index j = 0; j < 2 * n; ++j) {
        auto& p = e->per_component[static_cast<std::size_t>(j)];
        p = std::max(p, best[j]);
        const double rel = best[j] / (1 + scale[j]);
        if (rel > e->max || e->component.empty())
          e->max = rel, e->t = c.t[i], e->component = (j < n ? "q_" : "qd_") + m.coordinates[static_cast<std::size_t>(j % n)];
      }
    }
  }
  for (std::size_t i = 0; i < N; ++i) {
    r.candidate_gaps.push_back(rows.gap[i]);
    r.reference_gaps.push_back(r.reference_at_rows[i].q.size() ? m.snapshot(c.t[i], r.reference_at_rows[i]).gap : Vec<double>());
  }

  // Penetration, energy.
  for (std::size_t i = 0; i < N; ++i)
    for (auto k : K.normals().indices())
      if (rows.gap[i][static_cast<Eigen::Index>(k)] < r.penetration.depth)
        r.penetration = {rows.gap[i][static_cast<Eigen::Index>(k)], c.t[i], i, k};
  if (m.potential) {
    r.energy.available = true;
    std::vector<double> E(N);
    for (std::size_t i = 0; i < N; ++i) E[i] = 0.5 * c.x[i].qd.dot(m.snapshot(c.t[i], c.x[i]).M * c.x[i].qd) + m.potential(c.x[i].q);
    for (std::size_t i = 1; i < N; ++i)
      if (rows.set[i] == rows.set[i - 1] && (c.j.empty() || c.j[i] == c.j[i - 1]) && E[i] - E[i - 1] > r.energy.max_gain) r.energy.max_gain = E[i] - E[i - 1], r.energy.t = c.t[i];
    for (const auto& e : r.candidate_events) r.energy.at_events.push_back({e.t, E[e.row] - E[e.row - 1]});
  }

  // The plastic reset (9) at each candidate impact, from its own velocity just before it (a row since the
  // previous event approaching the impacting normal; none: a normal that joined at rest, nothing to check) — not at an
  // event matched to several reference events, whose row after it is not the state right after the impact.
  std::vector<bool> unresolved(r.candidate_events.size(), false);
  for (const auto& e : r.events)
    if (e.unresolved) unresolved[*e.candidate] = true;
  for (std::size_t ci = 0; ci < r.candidate_events.size(); ++ci) {
    const CandidateEvent& e = r.candidate_events[ci];
    if (unresolved[ci]) continue;
    std::optional<std::size_t> impacting;
    for (auto k : (e.touched & K.normals()).minus(e.from).indices()) {
      impacting = k;
      break;
    }
    if (!impacting) continue;
    const auto kc = static_cast<Eigen::Index>(*impacting);
    // The last row approaching it since the previous event (the rows of the arc the impact ends).
    const std::size_t since = ci > 0 ? r.candidate_events[ci - 1].row : 0;
    std::optional<std::size_t> pre;
    for (std::size_t p = e.row; p-- > since;)
      if (c.t[p] <= e.t && rows.vel[p][kc] < -r.vel_tol) { pre = p; break; }
    if (!pre) continue;
    const State<double>& xp = c.x[*pre];
    const double tau = e.t - c.t[*pre];
    Vec<double> qdd = Vec<double>::Zero(n);
    try {
      qdd = flow(m.snapshot(c.t[*pre], xp), rows.set[*pre]).qdd;
    } catch (const Error&) {  // F of the candidate's set undefined there: no extrapolation
    }
    State<double> x{xp.q + xp.qd * tau + 0.5 * qdd * tau * tau, xp.qd + qdd * tau};
    try {
      x.qd = project_velocity(m.snapshot(e.t, x), rows.set[*pre], x.qd);
      Snapshot<double> s = m.snapshot(e.t, x);
      for (std::size_t k = 0; k < K.size(); ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        if (K.alpha(k) == *impacting || rows.set[*pre].contains(K.alpha(k)) || std::abs(s.gap[i]) <= o.gap_tol) s.gap[i] = 0;
      }
      const GuardResult<double> g = guard(s, rows.set[*pre], 0);
      if (g.kind != Case::impulsive || g.admissible.empty()) continue;
      ResetCheck rc{e.t, e.row, x.qd, g.admissible.front().motion, c.x[e.row].qd, 0, false};
      rc.error = (rc.candidate - rc.expected).lpNorm<Eigen::Infinity>();
      for (const auto& a : g.admissible) {
        const double d = (rc.candidate - a.motion).lpNorm<Eigen::Infinity>();
        if (d < rc.error) rc.error = d, rc.expected = a.motion;
      }
      rc.violation = rc.error > o.tol * (1 + x.qd.lpNorm<Eigen::Infinity>());
      r.resets.push_back(std::move(rc));
    } catch (const Error&) {  // the candidate's state there is outside every domain: nothing to check
    }
  }

  // Contact forces: λ_n ≥ 0, |λ_t| ≤ μ λ_n, and sliding friction against the sliding velocity.
  if (c.has_lambda) {
    double lscale = 0;
    for (const auto& row : c.lambda)
      for (const auto& l : row) lscale = std::max(lscale, l ? std::abs(*l) : 0.0);
    const double eps = o.tol * (1 + lscale);
    for (std::size_t i = 0; i < N; ++i) {
      const Snapshot<double> s = m.snapshot(c.t[i], c.x[i]);
      for (std::size_t k = 0; k < K.size(); ++k) {
        const auto& l = c.lambda[i][k];
        if (!l) continue;
        const auto ki = static_cast<Eigen::Index>(k);
        if (K.is_normal(k)) {
          if (*l < -eps) r.force_violations.push_back({c.t[i], i, k, "negative_normal_force", -*l});
          continue;
        }
        const double ln = c.lambda[i][K.alpha(k)].value_or(0), bound = s.mu[ki] * ln;
        if (std::abs(*l) > bound + eps) r.force_violations.push_back({c.t[i], i, k, "outside_friction_cone", std::abs(*l) - bound});
        if (!rows.set[i].contains(k) && std::abs(rows.vel[i][ki]) > r.vel_tol && *l * rows.vel[i][ki] > eps)
          r.force_violations.push_back({c.t[i], i, k, "friction_not_opposing_sliding", *l * rows.vel[i][ki]});
      }
    }
  }

  // The verdict: the earliest difference.
  std::vector<Difference> d;
  for (const auto& e : r.events) {
    const std::string what = K.label(e.from) + " → " + K.label(e.to) + " (" + e.cause +
                             (e.constraint ? " of '" + K[*e.constraint].name + "'" : "") + ")";
    if (!e.t_candidate) d.push_back({e.t_reference, "at t = " + text(e.t_reference) + " the reference's event " + what + " is missing in the candidate"});
    else if (!e.unresolved && std::abs(*e.t_candidate - e.t_reference) > o.tol * (1 + std::abs(e.t_reference)))
      d.push_back({std::min(e.t_reference, *e.t_candidate), "the event " + what + " at t = " + text(e.t_reference) + " is " +
                                                                text(std::abs(*e.t_candidate - e.t_reference)) +
                                                                (*e.t_candidate > e.t_reference ? " late" : " early") + " in the candidate"});
  }
  for (const auto& e : r.extra_events)
    d.push_back({e.t, "at t = " + text(e.t) + " the candidate has an event " + K.label(e.from) + " → " + K.label(e.to) +
                          (e.bounce ? " (a bounce)" : "") + " that the reference does not have"});
  if (first_exceeds)
    d.push_back({*first_exceeds, "from t = " + text(*first_exceeds) + " the state differs by more than tol (largest: " +
                                     text(r.error_total.max) + " relative in " + r.error_total.component + " at t = " + text(r.error_total.t) + ")"});
  if (r.penetration.depth < -o.gap_tol)
    d.push_back({r.penetration.t, "at t = " + text(r.penetration.t) + " the candidate penetrates '" + K[*r.penetration.constraint].name +
                                      "' by " + text(-r.penetration.depth)});
  for (const auto& rc : r.resets)
    if (rc.violation)
      d.push_back({rc.t, "at the candidate's impact at t = " + text(rc.t) + " its qd⁺ = " + vec(rc.candidate) +
                             " where the plastic reset (9) of its qd⁻ = " + vec(rc.qd_minus) + " gives " + vec(rc.expected)});
  for (const auto& f : r.force_violations)
    d.push_back({f.t, "at t = " + text(f.t) + " the candidate's force on '" + K[f.constraint].name + "': " + f.kind + " by " + text(f.value)});
  if (r.energy.available && r.energy.max_gain > o.tol * (1 + std::abs(m.potential(c.x[0].q)) + c.x[0].qd.squaredNorm()))
    d.push_back({r.energy.t, "at t = " + text(r.energy.t) + " the candidate's energy grows by " + text(r.energy.max_gain) + " in one row"});
  for (const auto& [t, gain] : r.energy.at_events)
    if (gain > o.tol * (1 + std::abs(m.potential(c.x[0].q)) + c.x[0].qd.squaredNorm()))
      d.push_back({t, "at the candidate's event at t = " + text(t) + " its energy grows by " + text(gain)});
  std::stable_sort(d.begin(), d.end(), [](const Difference& a, const Difference& b) { return a.t < b.t; });
  r.agrees = d.empty();
  for (const auto& x : d) r.differences.push_back(x.words);
  r.verdict = d.empty() ? "agrees" : d.front().words;
  if (r.reference.status != SimulationStatus::reached_time && r.reference.status != SimulationStatus::zeno)
    r.verdict += (r.agrees ? " (up to t = " : "; the reference stopped at t = ") + text(r.reference.t) + ": " +
                 to_string(r.reference.status) + (r.agrees ? ")" : "");
  return r;
}

}  // namespace rbhd
