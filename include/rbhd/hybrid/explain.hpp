// rbhd — answers that explain themselves in the chapter's terms (issue 16; docs/learn.md).
//
// The guard (5) is explained by trying EVERY candidate (J, s) of its scope, as
// guard_by_enumeration does, and reading out each condition the candidate must meet: the quantity,
// its value at the candidate's force (exact in rational), whether it holds, strict or not, and the
// equation it comes from. Each candidate is still decided by the guard's own decision
// (detail::decide_candidate), so "admissible" here is exactly the guard's answer; the conditions are
// the same rows that decision solves, evaluated. The guard itself is untouched (its search prunes
// the tree of candidates, impl/guard_search.ipp, and keeps no bookkeeping). A learner's scopes are
// small; a scope of more than `max_explained_candidates` candidates is refused (not_supported).
//
// The domain (3), the reset (9) and the modes (1) are explained the same way: each condition with
// its value, the preconditions of the reset and whether the state is in G_{I,J}, and each excluded
// set of walls with its Farkas certificate read as a sentence.
#pragma once

#include "rbhd/hybrid/achievable.hpp"
#include "rbhd/hybrid/guard.hpp"
#include "rbhd/hybrid/modes.hpp"
#include "rbhd/hybrid/reset.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rbhd {

/// The largest scope, in candidates (J, s), that explain_guard enumerates.
inline constexpr std::size_t max_explained_candidates = 4096;

/// One condition of an answer: `what` (a quantity, in the chapter's notation with K's names) must be
/// > 0 (`strict`) or ≥ 0; `value` is its value (none for a condition without a number, such as "the
/// equations have a solution").
template <class S> struct Condition {
  std::string what;
  std::optional<S> value;
  bool holds = false;
  bool strict = false;
  std::string equation;  ///< the chapter's equation: "(3)", "(5)", "(6)", "(7)", "(9)"
  int order = 0;         ///< the trending order that decided it (0: the quantity itself)
};

template <class S> struct CandidateExplanation {
  Mode mode;  ///< J
  Slip slip;
  bool admissible = false;    ///< the guard's own decision
  bool force_unique = true;   ///< false: the values are at one force of the set (see `note`)
  std::vector<Condition<S>> conditions;
  std::string note;           ///< how the candidate was decided when the conditions alone do not say it
};

/// A row of K and why it is (or is not) in the scope.
struct ScopeRow {
  std::size_t constraint;
  bool in_scope = false;
  std::string reason;    ///< e.g. "a_2 = 0 and A_2 qd = 0, A_2 qd = 0"
  std::string equation;  ///< "(6)" or "(7)"
};

template <class S> struct GuardExplanation {
  GuardResult<S> result;                   ///< the guard's answer (guard_by_enumeration)
  std::vector<Condition<S>> why_case;      ///< each touching normal's velocity: the impact test of (5)
  std::vector<ScopeRow> why_scope;         ///< every row of K
  std::vector<CandidateExplanation<S>> candidates;  ///< every candidate of the scope, in enumeration order
};

/// The guard at a state of D_I with every candidate of its scope explained. Errors: those of guard(),
/// and not_supported for a scope of more than max_explained_candidates candidates.
template <class S> GuardExplanation<S> explain_guard(const Snapshot<S>& x, Mode I, int max_trend_order = default_trend_order);

/// Every condition of D_I (3) at the snapshot, held or not.
template <class S> std::vector<Condition<S>> explain_domain(const Snapshot<S>& x, Mode I);

template <class S> struct ResetExplanation {
  std::vector<Condition<S>> preconditions;  ///< x ∈ D_I (3) and a_k = 0 for the normals of J (9)
  bool in_guard = false;                    ///< J ∈ next of the guard of I here: the state is in G_{I,J}
  std::string warning;                      ///< when !in_guard: where the guard of I sends the state
};

/// The preconditions of R_{I,J} at the snapshot, and whether the state is in G_{I,J} (the guard is
/// asked only when the preconditions hold and I ≠ J).
template <class S> ResetExplanation<S> explain_reset(const Snapshot<S>& x, Mode I, Mode J);

/// The Farkas certificate of an excluded set of normals as a sentence: "walls 1 and 3 cannot touch
/// at once: 1·a_1 + 1·a_3 = 2 for every q, …".
template <class S> std::string farkas_sentence(const PolyhedralModel<S>& m, const ModeExclusion<S>& e);

/// A pair of Γ outside Γ̃ in words (achievable with `why`): each way its guard could hold, and the
/// conditions its Farkas certificate combines there, which cannot hold together.
template <class S> std::string not_achievable_reason(const ConstraintSet& K, const NotAchievable<S>& na);

}  // namespace rbhd
