// rbhd — achievable transitions Γ̃ = {(I, J) ∈ Γ : G_{I,J} ≠ ∅} (chapter §1.2; proofs/achievable_exact.md).
//
// Exact for polyhedral models with constant input: M, A and f do not depend on the state, so the
// guard's conditions depend on q only through the touching set T, and given T and the case they are
// linear in (qd, force). Γ̃ is decided by enumerating, for every mode I and touching set T ⊇ I_n
// realised by some q (a_k(q) = 0 exactly on T):
//   impulsive:      an impacting k ∈ T (A_k qd < 0) and a candidate (J, s) of I_IV;
//   non-impulsive:  the scope S = I_FA ⊇ I, the signs σ of the tangential velocities of S's normals
//                   outside S, and a candidate (J, s) of S;
// and solving one exact LP in (qd, P̂ or λ) for each. The witness is the first combination whose LP
// has a solution with every inequality > 0 (a positive margin), else the first feasible one (margin 0).
// With `why`, each pair of Γ that is not achievable gets its reason: every combination tried, each
// with the Farkas certificate of its LP (LinearSystem::farkas) over the LP's named rows.
#pragma once

#include "rbhd/hybrid/contact.hpp"
#include "rbhd/hybrid/modes.hpp"

#include <string>

namespace rbhd {

template <class S> struct AchievableTransition {
  Mode from, to;
  Case kind;    ///< the case of the witness (impulsive is tried first)
  Vec<S> q, qd; ///< a witness state in G_{from,to}
  std::optional<S> margin;  ///< the smallest inequality of the witness's conditions (0: on a boundary)
};

/// One combination (case, touching set, scope, candidate) that could have given a pair, and why it
/// does not: its LP's rows and a Farkas certificate over them.
template <class S> struct Refutation {
  Case kind;
  Mode touching, scope;
  std::optional<Mode> candidate;  ///< J; none when no velocity realises the case at all
  Slip slip;
  std::vector<std::string> rows;  ///< each row as a condition ("A_4 qd < 0", "U_1(P̂_14) ≥ 0")
  Vec<S> certificate;             ///< the multiplier of each row (empty if none was found)
};

/// A pair of Γ with no state in its guard, and every way it was tried.
template <class S> struct NotAchievable {
  Mode from, to;
  std::vector<Refutation<S>> tried;
};

template <class S> struct AchievableSet {
  std::vector<AchievableTransition<S>> transitions;  ///< in Γ's order
  std::vector<NotAchievable<S>> not_achievable;       ///< with `why`: the other pairs of Γ, in Γ's order
  bool exact = false;
  std::optional<std::size_t> find(Mode I, Mode J) const {
    for (std::size_t i = 0; i < transitions.size(); ++i)
      if (transitions[i].from == I && transitions[i].to == J) return i;
    return std::nullopt;
  }
};

/// Γ̃ at input (t, u) for a polyhedral model; with `why`, the reason for each pair of Γ outside it.
/// Without `why`, each context (touching set, case, scope, signs) is searched as the guard's tree
/// with the velocity among the variables, a non-impulsive context is solved once for every mode I it
/// serves, and an impulsive one tries only what solves it with I = ∅ (proofs/achievable_exact.md,
/// "Without trying every combination"); with `why`, every
/// combination is tried, since each one's refutation is reported.
template <class S> AchievableSet<S> achievable(const PolyhedralModel<S>& m, const Input<S>& in = {}, bool why = false);

/// Γ̃ by the search, with contexts of at most `enumerate_up_to` candidates tried one by one (0: every
/// context searched). The same answer as the enumeration.
template <class S> AchievableSet<S> achievable_by_search(const PolyhedralModel<S>& m, const Input<S>& in, std::size_t enumerate_up_to);

/// The same answer by trying every combination of every mode (the reference of the tests).
template <class S> AchievableSet<S> achievable_by_enumeration(const PolyhedralModel<S>& m, const Input<S>& in = {}, bool why = false);

}  // namespace rbhd
