#pragma once

#include "rbhd/hybrid/contact.hpp"

namespace rbhd {

template <class S> ContactSystem<S> contact_system(const Snapshot<S>& x, Mode J, const Slip& slip, Case c) {
  const ConstraintSet& K = x.constraints();
  const Eigen::Index n = x.n();
  ContactSystem<S> s;
  s.J = J;
  s.rows = J.indices();
  const auto m = static_cast<Eigen::Index>(s.rows.size());
  Mat<S> AJ(m, n);
  Vec<S> AdJ(m);
  for (Eigen::Index r = 0; r < m; ++r) {
    AJ.row(r) = x.A.row(static_cast<Eigen::Index>(s.rows[r]));
    AdJ[r] = x.Adot_qd[static_cast<Eigen::Index>(s.rows[r])];
  }
  s.B = AJ.transpose();
  for (auto i : sliding_rows(K, J, x.sliding).indices()) {
    auto it = slip.find(i);
    RBHD_THROW_UNLESS(it != slip.end() && (it->second == 1 || it->second == -1), "slip_required",
                      "tangential constraint '" << K[i].name << "' slides in mode " << K.label(J)
                                                << " and needs a slip direction ±1");
    s.slip[i] = it->second;
    Eigen::Index col = 0;
    while (s.rows[col] != K.alpha(i)) ++col;
    s.B.col(col) -= x.mu[static_cast<Eigen::Index>(i)] * S(it->second) *
                    x.A.row(static_cast<Eigen::Index>(i)).transpose();
  }
  s.W = x.Minv * s.B;
  if (c == Case::non_impulsive) {
    s.base = x.Minv * x.f;
    s.target = -AdJ;
  } else {
    s.base = x.qd;
    s.target = Vec<S>::Zero(m);
  }
  const Mat<S> AW = AJ * s.W;
  s.force = solve_affine<S>(AW, s.target - AJ * s.base);
  // Tolerance scales: the right-hand side's terms Σ_j |A_rj base_j| + |target_r|, divided by the
  // size of A_J W, bound the force's terms; the motion's terms are |base| + |W| · force.
  S rhs_terms(0);
  for (Eigen::Index r = 0; r < m; ++r)
    rhs_terms = std::max<S>(rhs_terms, S(dot_scale<S>(AJ.row(r).transpose(), s.base) + abs_value(S(s.target[r]))));
  const S w = max_abs<S>(AW);
  s.force_scale = std::max<S>(s.force.consistent ? max_abs<S>(Mat<S>(s.force.particular)) : S(0),
                              w == S(0) ? rhs_terms : S(rhs_terms / w));
  s.motion_scale = max_abs<S>(Mat<S>(s.base)) + max_abs<S>(s.W) * s.force_scale;
  if (s.force.consistent && s.force.nullspace.cols() > 0) {
    const Mat<S> WN = s.W * s.force.nullspace;
    s.motion_unique = true;
    const S scale = max_abs<S>(s.W);
    for (Eigen::Index i = 0; i < WN.rows(); ++i)
      for (Eigen::Index j = 0; j < WN.cols(); ++j)
        if (!Tolerance<S>::is_zero(WN(i, j), scale)) s.motion_unique = false;
  }
  return s;
}

template <class S>
void add_admissibility_rows(LinearSystem<S>& lp, const Snapshot<S>& x, const std::vector<std::size_t>& rows,
                            const Affine<S>& F, const S& force_scale) {
  const ConstraintSet& K = x.constraints();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto ri = static_cast<Eigen::Index>(r);
    if (K.is_normal(rows[r])) {
      lp.at_least(F.L.row(ri).transpose(), F.c[ri], force_scale);
      continue;
    }
    Eigen::Index a = 0;
    while (rows[static_cast<std::size_t>(a)] != K.alpha(rows[r])) ++a;
    const S mu = x.mu[static_cast<Eigen::Index>(rows[r])];
    for (int sign : {-1, 1})
      lp.at_least((mu * F.L.row(a) + S(sign) * F.L.row(ri)).transpose(), mu * F.c[a] + S(sign) * F.c[ri],
                  S((mu + S(1)) * force_scale));
  }
}

template <class S>
void add_separation_rows(LinearSystem<S>& lp, const Snapshot<S>& x, Mode scope, Mode J, const Slip& slip,
                         const Affine<S>& Mo, const Vec<S>& d, const S& motion_scale, bool strict) {
  const ConstraintSet& K = x.constraints();
  for (auto k : scope.minus(J).indices()) {
    const auto kk = static_cast<Eigen::Index>(k);
    S sign(1);
    if (!K.is_normal(k)) {
      if (!J.contains(K.alpha(k)) || x.sliding == SlidingFriction::none) continue;
      sign = S(slip.at(k));
    }
    S row_size(0);
    for (Eigen::Index j = 0; j < x.A.cols(); ++j) row_size += abs_value(S(x.A(kk, j)));
    const Vec<S> a = sign * (x.A.row(kk) * Mo.L).transpose();
    const S c = sign * (x.A.row(kk).dot(Mo.c) + d[kk]), scale = row_size * motion_scale + abs_value(S(d[kk]));
    if (strict) lp.greater(a, c, scale);
    else lp.at_least(a, c, scale);
  }
}

template <class S> Vec<S> admissibility(const Snapshot<S>& x, const std::vector<std::size_t>& rows, const Vec<S>& force) {
  const ConstraintSet& K = x.constraints();
  Vec<S> U(force.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto ri = static_cast<Eigen::Index>(r);
    if (K.is_normal(rows[r])) {
      U[ri] = force[ri];
      continue;
    }
    Eigen::Index a = 0;
    while (rows[static_cast<std::size_t>(a)] != K.alpha(rows[r])) ++a;
    U[ri] = x.mu[static_cast<Eigen::Index>(rows[r])] * force[a] - abs_value(S(force[ri]));
  }
  return U;
}

template <class S> std::pair<Vec<S>, bool> admissible_witness(const Snapshot<S>& x, const ContactSystem<S>& sys) {
  RBHD_DEMAND(sys.force.consistent);
  if (sys.force.unique()) return {sys.force.particular, true};
  LinearSystem<S> lp(sys.force.nullspace.cols());
  const Affine<S> F = sys.force_map();
  add_admissibility_rows(lp, x, sys.rows, F, sys.force_scale);
  if (auto w = lp.solve()) return {F.L * w->x + F.c, true};
  return {sys.force.particular, false};
}

}  // namespace rbhd
