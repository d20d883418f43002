// rbhd — resets R_{I,J} (chapter eq. 9; docs/conventions.md §2; proofs/reset_projection.md): plastic impact into J,
//
//   M (qd⁺ − qd⁻) = B_J P̂_J,   A_J qd⁺ = 0,   q unchanged.
//
// Frictionless, qd⁺ = qd⁻ − A_J†ᵀ A_J qd⁻, the M-orthogonal projection onto ker A_J, unique even
// with dependent rows; P̂_J = −Λ_J A_J qd⁻ is then one witness of an affine set.
#pragma once

#include "rbhd/hybrid/contact.hpp"
#include "rbhd/hybrid/domain.hpp"

namespace rbhd {

template <class S> struct ResetResult {
  Vec<S> q;         ///< unchanged
  Vec<S> qd;        ///< qd⁺
  Vec<S> impulse;   ///< P̂_J in J's declaration order (one witness when !force_unique)
  Slip slip;
  bool motion_unique = true;
  bool force_unique = true;
};

/// R_{I,J} at a state of D_I touching every normal of J (so (I, J) ∈ Γ at this q when I ≠ J).
/// Sliding rows take s_i = sign(A_i qd⁻) unless `slip` gives them. The same map serves every
/// transition; a liftoff reset is the identity up to rounding.
template <class S> ResetResult<S> reset(const Snapshot<S>& x, Mode I, Mode J, const Slip& slip = {});

template <Model Mdl>
ResetResult<typename Mdl::Scalar> reset(const Mdl& m, Mode I, Mode J, const State<typename Mdl::Scalar>& x,
                                        const Slip& slip = {}) {
  return reset(snapshot(m, x), I, J, slip);
}

}  // namespace rbhd
