// rbhd — exact linear algebra for any scalar: field operations and comparisons only (no sqrt), so
// the same code is exact in rational and rounding-aware in floating scalars (docs/conventions.md §7).
#pragma once

#include "rbhd/core/scalar.hpp"

#include <string>

namespace rbhd {

/// The solution set {x₀ + N z} of A x = b, or `consistent = false` when it is empty.
/// Computed by Gauss–Jordan elimination with largest-magnitude pivots; an entry is zero under
/// Tolerance<S> relative to the largest entry of its column in A, a residual of b relative to the terms
/// that formed it (exactly zero for rational), so neither depends on the units (docs/conventions.md §8).
template <class S> struct AffineSolution {
  bool consistent = false;
  Eigen::Index rank = 0;
  Vec<S> particular;  ///< x₀ (free variables set to zero); meaningful only when consistent
  Mat<S> nullspace;   ///< columns form a basis of ker A (cols() == A.cols() − rank)
  bool unique() const { return consistent && nullspace.cols() == 0; }
};

template <class S> AffineSolution<S> solve_affine(const Mat<S>& A, const Vec<S>& b);

/// Why M is not symmetric positive definite, or "" if it is: a diagonal entry that is not positive,
/// the first asymmetric pair, or the first pivot of symmetric elimination without pivoting that is
/// not positive (all positive ⇔ SPD; Sylvester). Every test is relative to M's own diagonal scaling
/// D^{-1/2} M D^{-1/2}, so it does not depend on the units of the coordinates (docs/conventions.md §8).
/// No sqrt; exact in rational.
template <class S> std::string spd_failure(const Mat<S>& M);
/// spd_failure(M) is empty.
template <class S> bool is_symmetric_positive_definite(const Mat<S>& M);

/// M⁻¹ for a symmetric positive definite M (the caller has checked it: spd_failure), by Gauss–Jordan
/// elimination on the diagonal pivots in order, which are positive for an SPD M. Without row exchanges
/// the result does not depend on the units of the coordinates: for E diagonal and positive,
/// (E M E)⁻¹ = E⁻¹ M⁻¹ E⁻¹ entry by entry, with the same rounding (docs/conventions.md §8). Largest-
/// magnitude pivots would choose rows by their units.
template <class S> Mat<S> spd_inverse(const Mat<S>& M);

/// The size of the terms of each entry of an SPD inverse M⁻¹, for zero tests of what is computed from it
/// (docs/conventions.md §8): √(M⁻¹_ii M⁻¹_jj), the bound Cauchy–Schwarz gives |M⁻¹_ij| in M⁻¹'s own
/// metric, which a change of units scales as it scales M⁻¹_ij. |M⁻¹_ij| itself is no size for an entry
/// that cancels to rounding noise (an exact zero of M⁻¹ computed in double, Units.FrictionlessImpactInAnyUnits).
/// In an exact scalar, |M⁻¹| (no sqrt, and no rounding to measure).
template <class S> Mat<S> inverse_terms(const Mat<S>& Minv);

/// M⁻¹ for an invertible M (the caller has checked it); throws singular_constraints otherwise.
template <class S> Mat<S> inverse(const Mat<S>& M);

}  // namespace rbhd
