// rbhd — guards G_{I,J} (chapter eq. 5) and the outlet G_I (eq. 8), as docs/conventions.md §5 defines them.
//
// At a state of D_I the guard answers with the whole admissible set: every candidate (J, s) of the
// scope — J ⊆ I_IV (impact) or J ⊆ I_FA (otherwise), α(J) ⊆ J, a slip sign for each tangential row
// of the scope∖J whose normal is in J — such that SOME solution of its equations meets its
// inequalities:
//   impulsive:      U_J(P̂_J) ≥ 0,  A_k qd⁺ > 0 (normal k ∈ I_IV∖J),  s_i A_i qd⁺ > 0;
//   non-impulsive:  U_J(λ_J) ⪰ 0,  A_k q̈ + Ȧ_k qd ≻ 0 (normal k ∈ I_FA∖J),  s_i (A_i q̈ + Ȧ_i qd) ≻ 0.
// With a unique solution this is the formula test; otherwise one exact LP (rbhd/solve/lp.hpp). The
// candidates are not all tried: a frictionless scope is one exact projection, and otherwise a tree
// over the complementarity decisions is cut where the decisions so far have no solution
// (proofs/guard_search.md); every candidate reported is decided by that same LP.
// ⪰ / ≻ are trending orders (docs/conventions.md §5). For models constant along the flow (polyhedral, constant
// input) order 0 is exact. For others, a test that order 0 leaves open — a quantity zero now — is
// read from the Taylor jet of the candidate's flow (rbhd/hybrid/trend.hpp), up to a stated order.
// Frictionless, the set has exactly one element (proofs/frictionless_unique.md); with friction it
// can be empty or have several (Painlevé), which is an answer, not an error.
#pragma once

#include "rbhd/hybrid/contact.hpp"
#include "rbhd/hybrid/domain.hpp"
#include "rbhd/hybrid/trend.hpp"

#include <optional>
#include <vector>

namespace rbhd {

template <class S> struct Candidate {
  Mode mode;                  ///< J
  Slip slip;                  ///< s_i of every sliding row of J
  Vec<S> force;               ///< a witness P̂_J (impulsive) or λ_J (non-impulsive), J's order
  Vec<S> motion;              ///< qd⁺ (impulsive) or q̈ (non-impulsive) at the witness
  bool motion_unique = true;
  bool force_unique = true;
  std::optional<S> margin;    ///< smallest value of the candidate's inequalities at the witness
};

template <class S> struct GuardResult {
  Mode mode;                  ///< I
  Case kind;                  ///< impulsive iff a new impact (eq. 5)
  Mode touching;              ///< T
  Mode scope;                 ///< I_IV or I_FA
  std::vector<Candidate<S>> admissible;
  bool stays = false;         ///< I itself is admissible
  std::vector<Mode> next;     ///< admissible modes ≠ I, each once: the J with this state in G_{I,J}
  bool outlet = false;        ///< the state is in G_I (eq. 8)
  int trend_order = 0;        ///< the highest order of ⪰ / ≻ read: 0, the quantities themselves
  /// Whether the trends decided every test. False when a deciding quantity is still zero at the
  /// stated order, or is zero at order 0 where the jet is not read (a set of forces, or a snapshot
  /// without Snapshot::along); such a quantity counts as ⪰ 0 and not ≻ 0, and the admissible set
  /// and the outlet are then provisional. Always true for models constant along the flow.
  bool decided = true;
};

/// The guard at a state of D_I, with trends read up to `max_trend_order` (0: order 0 only, exactly the
/// order-0 LP). Errors: not_a_mode, state_not_in_domain.
template <class S> GuardResult<S> guard(const Snapshot<S>& x, Mode I, int max_trend_order = default_trend_order);

/// The same answer by the projection (frictionless scopes) or the pruned search, whatever the scope's
/// size; guard() uses it for scopes of more than 16 candidates and guard_by_enumeration otherwise.
template <class S> GuardResult<S> guard_by_search(const Snapshot<S>& x, Mode I, int max_trend_order = default_trend_order);

/// The same answer by trying every candidate (J, s) of the scope with one exact LP each: the
/// reference the guard is tested against (tests/properties_guard.cpp); its cost doubles with every
/// touching row. guard_by_search finds the same set by a projection or a pruned search (proofs/guard_search.md).
template <class S> GuardResult<S> guard_by_enumeration(const Snapshot<S>& x, Mode I, int max_trend_order = default_trend_order);

/// The outlet (8): some normal trending negative (an impact, or a touching normal at zero velocity
/// accelerating inward under the flow of I), or U_i(λ_i) ≺ 0 for some i ∈ I — read for a set of
/// forces as "no force of I's flow meets U_I ⪰ 0 without a touching normal trending inward".
template <class S> bool outlet(const Snapshot<S>& x, Mode I, int max_trend_order = default_trend_order);

template <Model Mdl>
GuardResult<typename Mdl::Scalar> guard(const Mdl& m, Mode I, const State<typename Mdl::Scalar>& x,
                                        const Input<typename Mdl::Scalar>& in = {},
                                        int max_trend_order = default_trend_order) {
  return guard(snapshot(m, x, in), I, max_trend_order);
}

}  // namespace rbhd
