#pragma once

#include "rbhd/hybrid/contact.hpp"

namespace rbhd {

namespace detail {
template <class S> Mat<S> force_directions(const Snapshot<S>& x, const ContactSystem<S>& s, const Mat<S>& A) {
  const ConstraintSet& K = x.constraints();
  Mat<S> B = rows_of<S>(A, s.rows).transpose();
  for (const auto& [i, sign] : s.slip) {
    Eigen::Index col = 0;
    while (s.rows[static_cast<std::size_t>(col)] != K.alpha(i)) ++col;
    B.col(col) -= x.mu[static_cast<Eigen::Index>(i)] * S(sign) * A.row(static_cast<Eigen::Index>(i)).transpose();
  }
  return B;
}

template <class S> Mat<S> force_direction_terms(const Snapshot<S>& x, const ContactSystem<S>& s, const Mat<S>& A) {
  const ConstraintSet& K = x.constraints();
  Mat<S> B = abs_values(Mat<S>(rows_of<S>(A, s.rows).transpose()));
  for (const auto& [i, sign] : s.slip) {
    Eigen::Index col = 0;
    while (s.rows[static_cast<std::size_t>(col)] != K.alpha(i)) ++col;
    B.col(col) += abs_value(S(x.mu[static_cast<Eigen::Index>(i)])) * abs_values(Vec<S>(A.row(static_cast<Eigen::Index>(i)).transpose()));
  }
  return B;
}

template <class S>
void solve_forces(ContactSystem<S>& s, const Mat<S>& AJ, const Vec<S>& base_terms, const Vec<S>& target_terms, const Mat<S>& abs_Minv) {
  s.W_terms = abs_Minv * s.B_terms;
  Mat<S> AW = AJ * s.W;
  Vec<S> b = s.target - AJ * s.base;
  const Mat<S> absAJ = abs_values(AJ), AW_terms = absAJ * s.W_terms;
  if constexpr (!ScalarTraits<S>::is_exact) {  // rounding noise is zero against its terms (docs/conventions.md §8)
    const Vec<S> b_terms = absAJ * base_terms + target_terms;
    for (Eigen::Index i = 0; i < AW.rows(); ++i) {
      for (Eigen::Index j = 0; j < AW.cols(); ++j)
        if (Tolerance<S>::is_zero(AW(i, j), AW_terms(i, j))) AW(i, j) = S(0);
      if (Tolerance<S>::is_zero(b[i], b_terms[i])) b[i] = S(0);
    }
  }
  s.force = solve_affine<S>(AW, b);
  // Tolerance scales: the right-hand side's terms Σ_j |A_rj| base_terms_j + target_terms_r, divided
  // by the size of the terms of A_J W (not of A_J W itself, which may cancel to zero: a force that
  // does not move its own row), bound the force's terms; the motion's terms are base_terms +
  // |M⁻¹| B_terms · force.
  S rhs_terms(0);
  for (Eigen::Index r = 0; r < AJ.rows(); ++r)
    rhs_terms = std::max<S>(rhs_terms, S(dot_scale<S>(AJ.row(r).transpose(), base_terms) + target_terms[r]));
  const S w = max_abs<S>(AW_terms);
  s.force_scale = std::max<S>(s.force.consistent ? max_abs<S>(Mat<S>(s.force.particular)) : S(0),
                              w == S(0) ? rhs_terms : S(rhs_terms / w));
  const Mat<S>& W_terms = s.W_terms;
  s.motion_terms = base_terms + W_terms * Vec<S>::Constant(s.B.cols(), s.force_scale);
  s.motion_unique = true;
  if (s.force.consistent && s.force.nullspace.cols() > 0) {  // each entry of W N against its own terms
    const Mat<S> WN = s.W * s.force.nullspace, terms = W_terms * abs_values(s.force.nullspace);
    for (Eigen::Index i = 0; i < WN.rows(); ++i)
      for (Eigen::Index j = 0; j < WN.cols(); ++j)
        if (!Tolerance<S>::is_zero(WN(i, j), terms(i, j))) s.motion_unique = false;
  }
}
}  // namespace detail

template <class S> ContactSystem<S> contact_system(const Snapshot<S>& x, Mode J, const Slip& slip, Case c) {
  const ConstraintSet& K = x.constraints();
  ContactSystem<S> s;
  s.J = J;
  s.rows = J.indices();
  for (auto i : sliding_rows(K, J, x.sliding).indices()) {
    auto it = slip.find(i);
    RBHD_THROW_UNLESS(it != slip.end() && (it->second == 1 || it->second == -1), "slip_required",
                      "tangential constraint '" << K[i].name << "' slides in mode " << K.label(J)
                                                << " and needs a slip direction ±1");
    s.slip[i] = it->second;
  }
  const auto m = static_cast<Eigen::Index>(s.rows.size());
  s.AJ = detail::rows_of<S>(x.A, s.rows);
  s.B = detail::force_directions(x, s, x.A);
  s.B_terms = detail::force_direction_terms(x, s, x.A);
  s.W = x.Minv * s.B;
  const Mat<S> abs_Minv = inverse_terms<S>(x.Minv);
  Vec<S> base_terms;
  if (c == Case::non_impulsive) {
    s.base = x.Minv * x.f;
    base_terms = abs_Minv * detail::abs_values(x.f);
    s.target = -detail::rows_of<S>(x.Adot_qd, s.rows);
  } else {
    s.base = x.qd;
    base_terms = detail::abs_values(x.qd);
    s.target = Vec<S>::Zero(m);
  }
  detail::solve_forces(s, s.AJ, base_terms, detail::abs_values(s.target), abs_Minv);
  return s;
}

template <class S>
void add_admissibility_rows(LinearSystem<S>& lp, const Snapshot<S>& x, const std::vector<std::size_t>& rows,
                            const Affine<S>& F, const S& force_scale) {
  for_each_face(x, rows, [&](Eigen::Index a, const S& ca, Eigen::Index r, const S& cr) {
    if (cr == S(0)) lp.at_least(F.L.row(a).transpose(), F.c[a], force_scale);
    else lp.at_least((ca * F.L.row(a) + cr * F.L.row(r)).transpose(), ca * F.c[a] + cr * F.c[r], S((ca + abs_value(cr)) * force_scale));
  });
}

template <class S>
void add_separation_rows(LinearSystem<S>& lp, const Snapshot<S>& x, Mode scope, Mode J, const Slip& slip,
                         const Affine<S>& Mo, const Vec<S>& d, const Vec<S>& motion_terms, bool strict,
                         const Mat<S>& L_terms) {
  for_each_separating_row(x, scope, J, slip, [&](Eigen::Index k, const S& sign) {
    Vec<S> a = sign * (x.A.row(k) * Mo.L).transpose();
    if (L_terms.size())  // a coefficient that cancels to rounding is a zero (docs/conventions.md §8)
      for (Eigen::Index j = 0; j < a.size(); ++j)
        if (Tolerance<S>::is_zero(a[j], S(dot_scale<S>(x.A.row(k).transpose(), L_terms.col(j))))) a[j] = S(0);
    const S c = sign * (x.A.row(k).dot(Mo.c) + d[k]), scale = separation_scale(x, k, motion_terms, d[k]);
    if (strict) lp.greater(a, c, scale);
    else lp.at_least(a, c, scale);
  });
}

template <class S> Vec<S> admissibility(const Snapshot<S>& x, const std::vector<std::size_t>& rows, const Vec<S>& force) {
  Vec<S> U(force.size());
  std::vector<bool> seen(rows.size(), false);
  // U_r is the smallest of r's faces: x_r for a normal, μ x_a − |x_r| = min(μ x_a ∓ x_r) for a tangential.
  for_each_face(x, rows, [&](Eigen::Index a, const S& ca, Eigen::Index r, const S& cr) {
    const S face = cr == S(0) ? S(force[a]) : S(ca * force[a] + cr * force[r]);
    if (!seen[static_cast<std::size_t>(r)] || face < U[r]) U[r] = face;
    seen[static_cast<std::size_t>(r)] = true;
  });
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
