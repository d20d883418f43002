// rbhd — the M-projection onto a polyhedron, exactly (proofs/frictionless_unique.md, Lemma).
//
// Computes the unique minimiser v* of ½ |v − c|²_M over {v : B v ≥ d} (M symmetric positive
// definite) by the primal active-set method: from a feasible point (an exact LP witness,
// rbhd/solve/lp.hpp), solve the equality-constrained step on a working set of linearly independent
// active rows (one linear solve, rbhd/solve/linear.hpp), take the longest feasible fraction of it,
// add the blocking row, and drop the row of the most negative multiplier when the step is zero.
// Field operations and comparisons only, so every step is exact in rational and the answer is the
// minimiser itself: (KKT) of the Lemma holds at the returned point with the returned multipliers.
#pragma once

#include "rbhd/core/scalar.hpp"

#include <optional>

namespace rbhd {

template <class S> struct Projection {
  Vec<S> v;   ///< the minimiser v*
  Vec<S> mu;  ///< a (KKT) multiplier μ ≥ 0, one per row of B, zero off the working set
};

/// The projection, or nothing when {B v ≥ d} is empty or the method has not converged within its
/// iteration cap (degenerate cycling; the caller then decides by other means).
template <class S>
std::optional<Projection<S>> project_onto_polyhedron(const Mat<S>& M, const Vec<S>& c, const Mat<S>& B, const Vec<S>& d);

}  // namespace rbhd
