#pragma once

#include "rbhd/hybrid/trend.hpp"

#include <algorithm>

namespace rbhd {

template <class S> FlowJet<S> flow_jet(const Snapshot<S>& x, const ContactSystem<S>& sys, int order) {
  RBHD_DEMAND(x.along && sys.force.unique() && order >= 0);
  const auto k = static_cast<Eigen::Index>(x.constraints().size());
  std::vector<Vec<S>> q{x.q, x.qd}, v{x.qd};  // the curve's coefficients: q to order p + 1, qd to order p
  std::vector<Vec<S>> a;                      // q̈ to order p − 1 (λ_J's coefficients are jet.force)
  std::vector<Vec<S>> motion_terms;
  FlowJet<S> jet;
  ModelJet<S> along;
  const Mat<S> absMinv = inverse_terms<S>(x.Minv);
  for (int p = 0; p <= order; ++p) {
    along = x.along(x.t, x.u, q, v);  // M_j, f_j to order p and A_j to order p + 1 are exact
    RBHD_DEMAND(along.A.size() == static_cast<std::size_t>(p) + 2);
    ContactSystem<S> s = sys;
    if (p > 0) {
      const auto P = static_cast<std::size_t>(p);
      Vec<S> rhs = along.f[P], rhs_terms = detail::abs_values(along.f[P]);
      for (std::size_t j = 1; j <= P; ++j) {
        const Mat<S> Bj = detail::force_directions(x, sys, along.A[j]);
        rhs -= along.M[j] * a[P - j] - Bj * jet.force[P - j];
        rhs_terms += detail::abs_values(along.M[j]) * detail::abs_values(a[P - j]) +
                     detail::abs_values(Bj) * detail::abs_values(jet.force[P - j]);
      }
      Vec<S> target = Vec<S>::Zero(sys.AJ.rows()), target_terms = target;
      for (std::size_t j = 1; j <= P + 1; ++j) {
        const Mat<S> AJj = detail::rows_of<S>(along.A[j], sys.rows);
        target -= S(p + 1) * (AJj * v[P + 1 - j]);
        target_terms += S(p + 1) * (detail::abs_values(AJj) * detail::abs_values(v[P + 1 - j]));
      }
      s.base = x.Minv * rhs;
      s.target = target;
      detail::solve_forces(s, sys.AJ, Vec<S>(absMinv * rhs_terms), target_terms, absMinv);
      RBHD_DEMAND(s.force.unique());  // the matrix of order 0, which had a unique solution
    }
    a.push_back(s.motion(s.force.particular));
    jet.force.push_back(s.force.particular);
    jet.force_scale.push_back(s.force_scale);
    motion_terms.push_back(s.motion_terms);
    v.push_back(a.back() / S(p + 1));
    q.push_back(v.back() / S(p + 2));
  }
  // w_p = Σ_{j≤p} A_j v_{p−j}, p ≤ order + 1: A to order + 1 from the last evaluation, v to order + 1.
  for (std::size_t p = 0; p < along.A.size(); ++p) {
    Vec<S> w = Vec<S>::Zero(k), scale = Vec<S>::Zero(k);
    for (std::size_t j = 0; j <= p; ++j) {
      w += along.A[j] * v[p - j];
      scale += detail::abs_values(along.A[j]) * detail::abs_values(v[p - j]);
    }
    if (p > 0) {  // v_p was computed with the scale of a_{p−1}, divided by p
      scale += detail::abs_values(along.A[0]) * Vec<S>(motion_terms[p - 1] / S(p));
    } else {  // order 0 is A qd itself: the snapshot's scale, with its floor (docs/conventions.md §6)
      for (Eigen::Index i = 0; i < k; ++i) scale[i] = x.velocity_scale(static_cast<std::size_t>(i));
    }
    jet.velocity.push_back(std::move(w));
    jet.velocity_scale.push_back(std::move(scale));
  }
  jet.q = std::move(q);
  jet.qd = std::move(v);
  return jet;
}

namespace detail {
/// The sign of the first coefficient that is not zero under the tolerance, and its index; (0, last)
/// when every one is zero.
template <class S> std::pair<int, int> first_sign(const std::vector<S>& c, const std::vector<S>& scale) {
  for (std::size_t p = 0; p < c.size(); ++p)
    if (const int s = Tolerance<S>::sign(c[p], scale[p]); s != 0) return {s, static_cast<int>(p)};
  return {0, static_cast<int>(c.size()) - 1};
}
}  // namespace detail

template <class S>
TrendDecision decide_by_trends(const Snapshot<S>& x, const ContactSystem<S>& sys,
                               const std::vector<std::pair<Eigen::Index, S>>& strict,
                               const std::vector<std::pair<Eigen::Index, S>>& weak, int order) {
  const FlowJet<S> jet = flow_jet(x, sys, order);
  const auto P = static_cast<std::size_t>(order);
  bool fails = false, zero = false, zero_fails = false;
  TrendDecision d;
  const auto read = [&](const std::vector<S>& c, const std::vector<S>& scale, bool is_strict) {
    const auto [sign, p] = detail::first_sign(c, scale);
    d.order = std::max(d.order, p);
    if (sign < 0) fails = true;
    if (sign == 0) {
      zero = true;
      if (is_strict) zero_fails = true;
    }
  };
  for_each_face(x, sys.rows, [&](Eigen::Index a, const S& ca, Eigen::Index r, const S& cr) {
    std::vector<S> c, scale;
    for (std::size_t p = 0; p <= P; ++p) {
      c.push_back(ca * jet.force[p][a] + cr * jet.force[p][r]);
      scale.push_back((ca + abs_value(cr)) * jet.force_scale[p]);
    }
    read(c, scale, false);
  });
  for (const auto* rows : {&strict, &weak})
    for (const auto& [k, sigma] : *rows) {
      std::vector<S> c, scale;
      for (std::size_t p = 1; p <= P + 1; ++p) {
        c.push_back(sigma * jet.velocity[p][k]);
        scale.push_back(jet.velocity_scale[p][k]);
      }
      read(c, scale, rows == &strict);
    }
  d.holds = !fails && !zero_fails;
  d.decided = fails || !zero;
  return d;
}

}  // namespace rbhd
