// rbhd — flows F_J (chapter eq. 4; docs/conventions.md §2, §4; proofs/flow_gauss.md).
//
//   M q̈ = f + B_J λ_J,   A_J q̈ + Ȧ_J qd = 0.
//
// Frictionless this is q̈ = M_J† f − A_J†ᵀ Ȧ_J qd with λ_J = −Λ_J (A_J M⁻¹ f + Ȧ_J qd). Dependent
// rows are no error: q̈ stays unique (the M-orthogonal projection) and λ_J is one witness of an
// affine set, preferring one with U_J(λ_J) ≥ 0.
#pragma once

#include "rbhd/hybrid/contact.hpp"
#include "rbhd/hybrid/domain.hpp"

namespace rbhd {

template <class S> struct FlowResult {
  Mode mode;
  Vec<S> qdd;          ///< q̈
  Vec<S> lambda;       ///< λ_J in J's declaration order (one witness when !force_unique)
  Vec<S> U;            ///< U_J(λ_J)
  Slip slip;           ///< direction of each sliding row
  bool motion_unique = true;
  bool force_unique = true;
};

/// F_J at a state of D_J. Sliding rows take s_i = sign(A_i qd) unless `slip` gives them; a sliding
/// row at zero velocity with no slip is `slip_required`. Errors: not_a_mode, state_not_in_domain,
/// singular_constraints (the equations have no solution).
template <class S> FlowResult<S> flow(const Snapshot<S>& x, Mode J, const Slip& slip = {});

template <Model Mdl>
FlowResult<typename Mdl::Scalar> flow(const Mdl& m, Mode J, const State<typename Mdl::Scalar>& x,
                                      const Input<typename Mdl::Scalar>& in = {}, const Slip& slip = {}) {
  return flow(snapshot(m, x, in), J, slip);
}

namespace detail {
/// `given` completed with s_i = sign(A_i qd) for each sliding row of J it does not name.
template <class S> Slip default_slip(const Snapshot<S>& x, Mode J, const Slip& given);
}

}  // namespace rbhd
