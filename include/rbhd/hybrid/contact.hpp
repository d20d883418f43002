// rbhd — the contact equations of a mode J with slip signs s (docs/conventions.md §2, §4), shared by the flow
// (4), the reset (9), the guard (5) and Γ̃:
//
//   M (motion − base) = B_J x,   A_J motion = target,
//   B_J = A_Jᵀ − Σ_{i sliding} μ_i s_i A_iᵀ e_{α(i)}ᵀ,
//
// with (base, target) = (M⁻¹ f, −Ȧ_J qd) for forces x = λ_J (motion q̈) and (qd⁻, 0) for impulses
// x = P̂_J (motion qd⁺). The force set is {x : A_J M⁻¹ B_J x = target − A_J base}, an affine set.
#pragma once

#include "rbhd/model/model.hpp"
#include "rbhd/solve/linear.hpp"
#include "rbhd/solve/lp.hpp"

#include <optional>
#include <vector>

namespace rbhd {

enum class Case { impulsive, non_impulsive };

/// Tangential rows that slide in mode J: i ∉ J with α(i) ∈ J (none without Coulomb sliding).
Mode sliding_rows(const ConstraintSet& K, Mode J, SlidingFriction sliding);

namespace detail {
/// Calls f(s) for each of the 2^|R| assignments of ±1 to the rows of R, merged into `fixed`.
template <class F> void for_each_slip(Mode R, const Slip& fixed, F&& f) {
  const auto rows = R.indices();
  for (std::uint64_t bits = 0; bits < (std::uint64_t{1} << rows.size()); ++bits) {
    Slip s = fixed;
    for (std::size_t r = 0; r < rows.size(); ++r) s[rows[r]] = ((bits >> r) & 1u) ? -1 : 1;
    f(s);
  }
}

}  // namespace detail

/// An affine map y ↦ L y + c (the force and the motion as functions of an LP's variables).
template <class S> struct Affine {
  Mat<S> L;
  Vec<S> c;
};

template <class S> struct ContactSystem {
  Mode J;
  std::vector<std::size_t> rows;  ///< indices of J in declaration order (entries of x)
  Slip slip;                      ///< s_i of the sliding rows
  Mat<S> AJ;                      ///< A_J, |J| × n
  Mat<S> B;                       ///< B_J, n × |J|
  Mat<S> W;                       ///< M⁻¹ B_J: motion per unit force
  Vec<S> base;                    ///< motion at zero force
  Vec<S> target;                  ///< required A_J · motion
  AffineSolution<S> force;        ///< the solution set of A_J W x = target − A_J base
  bool motion_unique = true;      ///< W · ker = 0 (always for frictionless or sticking modes)
  S force_scale = S(0);           ///< size of the terms forming the force (Tolerance scale)
  Mat<S> B_terms;                 ///< |A_Jᵀ| + μ_i |A_iᵀ| per sliding row: the size of the terms of B_J
  Mat<S> W_terms;                 ///< |M⁻¹| B_terms: the size of the terms of W, entry by entry
  Vec<S> motion_terms;            ///< per coordinate, the size of the terms forming the motion (a
                                  ///< vector: coordinates have units of their own, docs/conventions.md §8)

  Vec<S> motion(const Vec<S>& x) const { return base + W * x; }
  /// The force and the motion as affine maps of nullspace coordinates z (x = x₀ + N z).
  Affine<S> force_map() const { return {force.nullspace, force.particular}; }
  Affine<S> motion_map() const { return {W * force.nullspace, motion(force.particular)}; }

};

/// Builds the contact system of (J, slip) at a snapshot. `slip` must give every sliding row.
template <class S> ContactSystem<S> contact_system(const Snapshot<S>& x, Mode J, const Slip& slip, Case c);

namespace detail {
/// The rows `rows` of a matrix (or entries of a vector), in that order.
template <class S, int C> Eigen::Matrix<S, Eigen::Dynamic, C> rows_of(const Eigen::Matrix<S, Eigen::Dynamic, C>& m,
                                                                     const std::vector<std::size_t>& rows) {
  Eigen::Matrix<S, Eigen::Dynamic, C> r(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) r.row(static_cast<Eigen::Index>(i)) = m.row(static_cast<Eigen::Index>(rows[i]));
  return r;
}
/// Entrywise absolute values (the term sizes of the tolerance rule).
template <class S, int R, int C> Eigen::Matrix<S, R, C> abs_values(const Eigen::Matrix<S, R, C>& m) {
  Eigen::Matrix<S, R, C> a(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) a(i, j) = abs_value(S(m(i, j)));
  return a;
}
/// B_J of docs/conventions.md §4 for the rows and slip of `s`, from a constraint matrix A (|K| × n): A_Jᵀ, less
/// μ_i s_i A_iᵀ in the column of α(i) for each sliding row i.
template <class S> Mat<S> force_directions(const Snapshot<S>& x, const ContactSystem<S>& s, const Mat<S>& A);
/// The size of the terms of each entry of force_directions: |A_Jᵀ|, plus μ_i |A_iᵀ| for each sliding
/// row (an entry of B_J that cancels to rounding is zero against these, not against itself).
template <class S> Mat<S> force_direction_terms(const Snapshot<S>& x, const ContactSystem<S>& s, const Mat<S>& A);
/// Solves A_J (base + W x) = target for the force set of `s` (whose W, base and target are set) and
/// sets its tolerance scales from the sizes of the terms that formed base and target: |qd⁻| or
/// |M⁻¹| |f|, and |target|, for contact_system; the Taylor coefficients of a flow's jet
/// (rbhd/hybrid/trend.hpp) are solved with the same matrix and this same rule. The motion's terms
/// per unit force are |M⁻¹| B_terms (`abs_Minv`: the terms of M⁻¹, inverse_terms), not |W|: a W entry that cancels to rounding
/// noise must not set its own tolerance (docs/conventions.md §8). For the same reason the entries of
/// A_J W and of the right-hand side are zero against their terms before they are solved: a singular
/// A_J W whose zero is rounding noise is singular (Units.SpatialFrictionGuardInAnyUnits).
template <class S>
void solve_forces(ContactSystem<S>& s, const Mat<S>& AJ, const Vec<S>& base_terms, const Vec<S>& target_terms, const Mat<S>& abs_Minv);
}  // namespace detail

/// Calls face(a, c_a, r, c_r) for each face c_a x_a + c_r x_r ≥ 0 of U_J(x) ≥ 0 (docs/conventions.md §2), with
/// a, r positions in `rows`: x_r ≥ 0 for a normal (a = r, c_a = 1, c_r = 0); μ_i x_a ± x_r ≥ 0 for
/// a tangential r whose normal is at a (the planar cone as two linear rows). The face's terms have
/// size (c_a + |c_r|) times the force's.
template <class S, class Face> void for_each_face(const Snapshot<S>& x, const std::vector<std::size_t>& rows, Face&& face) {
  const ConstraintSet& K = x.constraints();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto ri = static_cast<Eigen::Index>(r);
    if (K.is_normal(rows[r])) {
      face(ri, S(1), ri, S(0));
      continue;
    }
    Eigen::Index a = 0;
    while (rows[static_cast<std::size_t>(a)] != K.alpha(rows[r])) ++a;
    const S mu = x.mu[static_cast<Eigen::Index>(rows[r])];
    for (int sign : {-1, 1}) face(a, mu, ri, S(sign));
  }
}

/// Calls row(k, σ) for each separating row of a candidate (J, s) with scope `scope` (docs/conventions.md §5):
/// the normals k ∈ scope∖J (σ = 1) and, with Coulomb sliding, the tangentials k ∈ scope∖J whose
/// normal is in J (σ = s_k). The candidate needs σ (A_k m + d_k) > 0 (or ≻ 0) for each.
template <class S, class Row>
void for_each_separating_row(const Snapshot<S>& x, Mode scope, Mode J, const Slip& slip, Row&& row) {
  const ConstraintSet& K = x.constraints();
  for (auto k : scope.minus(J).indices()) {
    if (K.is_normal(k)) {
      row(static_cast<Eigen::Index>(k), S(1));
    } else if (J.contains(K.alpha(k)) && x.sliding == SlidingFriction::coulomb) {
      row(static_cast<Eigen::Index>(k), S(slip.at(k)));
    }
  }
}

/// Adds U_J(x) ≥ 0 for a force or impulse x = F(y), whose terms have size `force_scale` (docs/conventions.md §2: x_k ≥ 0 for a normal k,
/// μ_i x_{α(i)} ± x_i ≥ 0 for a tangential i, the planar cone written as two linear rows).
template <class S>
void add_admissibility_rows(LinearSystem<S>& lp, const Snapshot<S>& x, const std::vector<std::size_t>& rows,
                            const Affine<S>& F, const S& force_scale);

/// The tolerance scale of A_k m + d_k for a motion m whose coordinates have terms of size
/// `motion_terms`: Σ_j |A_kj| motion_terms_j + |d_k|, each coordinate in its own units (docs/conventions.md §8).
template <class S> S separation_scale(const Snapshot<S>& x, Eigen::Index k, const Vec<S>& motion_terms, const S& d_k) {
  return dot_scale<S>(x.A.row(k).transpose(), motion_terms) + abs_value(d_k);
}

/// Adds the strict separation rows of a candidate (J, s) with scope `scope` (docs/conventions.md §5):
/// A_k m + d_k > 0 for normals k ∈ scope∖J, and s_i (A_i m + d_i) > 0 for sliding tangentials
/// i ∈ scope∖J whose normal is in J, where m = Mo(y) is the motion and d = Ȧ qd (FA) or 0 (IV).
/// With strict = false the rows are ≥ 0 (the closure, to see whether a rejection hinged on a zero).
template <class S>
void add_separation_rows(LinearSystem<S>& lp, const Snapshot<S>& x, Mode scope, Mode J, const Slip& slip,
                         const Affine<S>& Mo, const Vec<S>& d, const Vec<S>& motion_terms, bool strict = true,
                         const Mat<S>& L_terms = Mat<S>());

/// U(x) for the rows of J: x_k for normals, μ_i x_{α(i)} − |x_i| for tangentials (docs/conventions.md §2).
template <class S> Vec<S> admissibility(const Snapshot<S>& x, const std::vector<std::size_t>& rows, const Vec<S>& force);

/// A force of the system meeting U_J ≥ 0 if one exists, else the particular solution; the flag
/// says which. Used by flow and reset to report one witness of a non-unique force.
template <class S> std::pair<Vec<S>, bool> admissible_witness(const Snapshot<S>& x, const ContactSystem<S>& sys);

}  // namespace rbhd
