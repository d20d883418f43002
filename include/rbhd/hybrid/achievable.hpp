// rbhd — achievable transitions Γ̃ = {(I, J) ∈ Γ : G_{I,J} ≠ ∅} (chapter §1.2; proofs/achievable_exact.md).
//
// Exact for polyhedral models with constant input: M, A and f do not depend on the state, so the
// guard's conditions depend on q only through the touching set T, and given T and the case they are
// linear in (qd, force). Γ̃ is decided by enumerating, for every mode I and touching set T ⊇ I_n
// realised by some q (a_k(q) = 0 exactly on T):
//   impulsive:      an impacting k ∈ T (A_k qd < 0) and a candidate (J, s) of I_IV;
//   non-impulsive:  the scope S = I_FA ⊇ I, the signs σ of the tangential velocities of S's normals
//                   outside S, and a candidate (J, s) of S;
// and solving one exact LP in (qd, P̂ or λ) for each. The first feasible combination is the witness.
#pragma once

#include "rbhd/hybrid/contact.hpp"
#include "rbhd/hybrid/modes.hpp"

namespace rbhd {

template <class S> struct AchievableTransition {
  Mode from, to;
  Case kind;    ///< the case of the witness (impulsive is tried first)
  Vec<S> q, qd; ///< a witness state in G_{from,to}
};

template <class S> struct AchievableSet {
  std::vector<AchievableTransition<S>> transitions;  ///< in Γ's order
  bool exact = false;
  std::optional<std::size_t> find(Mode I, Mode J) const {
    for (std::size_t i = 0; i < transitions.size(); ++i)
      if (transitions[i].from == I && transitions[i].to == J) return i;
    return std::nullopt;
  }
};

/// Γ̃ at input (t, u) for a polyhedral model.
template <class S> AchievableSet<S> achievable(const PolyhedralModel<S>& m, const Input<S>& in = {});

}  // namespace rbhd
