// rbhd — the contact equations of a mode J with slip signs s (MATH.md §2, §4), shared by the flow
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
  Mat<S> B;                       ///< B_J, n × |J|
  Mat<S> W;                       ///< M⁻¹ B_J: motion per unit force
  Vec<S> base;                    ///< motion at zero force
  Vec<S> target;                  ///< required A_J · motion
  AffineSolution<S> force;        ///< the solution set of A_J W x = target − A_J base
  bool motion_unique = true;      ///< W · ker = 0 (always for frictionless or sticking modes)
  S force_scale = S(0);           ///< size of the terms forming the force (Tolerance scale)
  S motion_scale = S(0);          ///< size of the terms forming the motion

  Vec<S> motion(const Vec<S>& x) const { return base + W * x; }
  /// The force and the motion as affine maps of nullspace coordinates z (x = x₀ + N z).
  Affine<S> force_map() const { return {force.nullspace, force.particular}; }
  Affine<S> motion_map() const { return {W * force.nullspace, motion(force.particular)}; }
};

/// Builds the contact system of (J, slip) at a snapshot. `slip` must give every sliding row.
template <class S> ContactSystem<S> contact_system(const Snapshot<S>& x, Mode J, const Slip& slip, Case c);

/// Adds U_J(x) ≥ 0 for a force or impulse x = F(y), whose terms have size `force_scale` (MATH.md §2: x_k ≥ 0 for a normal k,
/// μ_i x_{α(i)} ± x_i ≥ 0 for a tangential i, the planar cone written as two linear rows).
template <class S>
void add_admissibility_rows(LinearSystem<S>& lp, const Snapshot<S>& x, const std::vector<std::size_t>& rows,
                            const Affine<S>& F, const S& force_scale);

/// Adds the strict separation rows of a candidate (J, s) with scope `scope` (MATH.md §5):
/// A_k m + d_k > 0 for normals k ∈ scope∖J, and s_i (A_i m + d_i) > 0 for sliding tangentials
/// i ∈ scope∖J whose normal is in J, where m = Mo(y) is the motion and d = Ȧ qd (FA) or 0 (IV).
/// With strict = false the rows are ≥ 0 (the closure, to see whether a rejection hinged on a zero).
template <class S>
void add_separation_rows(LinearSystem<S>& lp, const Snapshot<S>& x, Mode scope, Mode J, const Slip& slip,
                         const Affine<S>& Mo, const Vec<S>& d, const S& motion_scale, bool strict = true);

/// U(x) for the rows of J: x_k for normals, μ_i x_{α(i)} − |x_i| for tangentials (MATH.md §2).
template <class S> Vec<S> admissibility(const Snapshot<S>& x, const std::vector<std::size_t>& rows, const Vec<S>& force);

/// A force of the system meeting U_J ≥ 0 if one exists, else the particular solution; the flag
/// says which. Used by flow and reset to report one witness of a non-unique force.
template <class S> std::pair<Vec<S>, bool> admissible_witness(const Snapshot<S>& x, const ContactSystem<S>& sys);

}  // namespace rbhd
