// rbhd — exact linear algebra for any scalar: field operations and comparisons only (no sqrt), so
// the same code is exact in rational and rounding-aware in floating scalars (docs/conventions.md §7).
#pragma once

#include "rbhd/core/scalar.hpp"

namespace rbhd {

/// The solution set {x₀ + N z} of A x = b, or `consistent = false` when it is empty.
/// Computed by Gauss–Jordan elimination with largest-magnitude pivots; an entry is zero under
/// Tolerance<S> relative to the largest entry of its column in [A b] (exactly zero for rational).
template <class S> struct AffineSolution {
  bool consistent = false;
  Eigen::Index rank = 0;
  Vec<S> particular;  ///< x₀ (free variables set to zero); meaningful only when consistent
  Mat<S> nullspace;   ///< columns form a basis of ker A (cols() == A.cols() − rank)
  bool unique() const { return consistent && nullspace.cols() == 0; }
};

template <class S> AffineSolution<S> solve_affine(const Mat<S>& A, const Vec<S>& b);

/// Whether the symmetric matrix M is positive definite, decided by the pivots of symmetric
/// elimination without pivoting (all positive ⇔ SPD; Sylvester). No sqrt.
template <class S> bool is_symmetric_positive_definite(const Mat<S>& M);

/// M⁻¹ for an invertible M (the caller has checked it); throws singular_constraints otherwise.
template <class S> Mat<S> inverse(const Mat<S>& M);

}  // namespace rbhd
