// rbhd — a candidate trajectory against rbhd's execution from its first state (docs/protocol.md §3
// compare): events aligned, state errors on the reference's dense output at the candidate's times,
// penetration, energy, the plastic reset (9) at the candidate's own impacts, and its contact forces.
//
// The candidate's contact set at a row (its "mode"): its own mode column where it has one (rbhd simulate
// --csv writes it); else inferred — the normals k with a_k(q) ≤ gap_tol and |A_k qd| ≤ vel_tol — or
// a_k(q) < 0 and A_k qd > 0, pushed back out of a penetration (a soft contact's recovery) — with their
// tangential rows i when |A_i qd| ≤ vel_tol. Its events are the rows where that set (or its j column)
// changes, dated at a t written twice, else on its rows: an impact (a normal joins) where the gap,
// extrapolated from the row before on its velocity, reaches 0; a stick where the slip, extrapolated from
// the two rows before, reaches 0; a liftoff or slip where the velocity extrapolated back from the rows
// after reaches 0. A bounce (the normal velocity turns from approaching to separating within the band,
// the set unchanged; with a j column, a row of a new arc in the same mode) is an event from the set to itself.
#pragma once

#include "rbhd/compare/candidate.hpp"
#include "rbhd/hybrid/simulate.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rbhd {

struct CompareOptions {
  std::optional<Mode> mode;  ///< the candidate's first mode; inferred from its first row if absent
  double gap_tol = 1e-6;     ///< a gap within this is touching
  /// A velocity within this is zero; 0: max(tol, the candidate's precision) (1 + the largest Σ_i |A_ki qd_i|
  /// of its rows), independent of its sampling.
  double vel_tol = 0;
  double tol = 1e-9;         ///< agreement: |dt| ≤ tol (1 + |t|), state errors ≤ tol (1 + scale), resets ≤ tol (1 + |qd⁻|)
};

/// What compare needs of a model, in double, at the input u(t) of the request (constant) or of the
/// candidate (its u_ columns, rbhd/compare/candidate.hpp candidate_input).
struct CompareModel {
  const ConstraintSet* K = nullptr;
  std::vector<std::string> coordinates;
  std::function<Snapshot<double>(double t, const State<double>&)> snapshot;
  /// V(q) when the energy ½ qdᵀ M qd + V is conserved by the flow (no inputs or forces); else empty.
  std::function<double(const Vec<double>&)> potential;
  /// The reference execution from (t0, x0) in mode I to until, under the same u(t).
  std::function<Simulation<double>(Mode, const State<double>&, double t0, double until)> simulate;
};

/// One reference event (an instant: a chain at one t is one event, from its first mode to its
/// last), with the candidate's event matched to it.
struct MatchedEvent {
  double t_reference = 0;
  std::optional<double> t_candidate;  ///< absent: missing in the candidate
  Mode from, to;
  std::string cause;                  ///< the reference's first cause (impact, liftoff, …)
  std::optional<std::size_t> constraint;
  std::optional<std::size_t> candidate;  ///< the matched event's index in Comparison::candidate_events
  /// Matched together with the reference events next to it to one candidate event, all of them between
  /// the two candidate rows around that event: the candidate's rows cannot separate them (impacts that
  /// accumulate faster than its sampling), so its t is not their time and dt is not checked.
  bool unresolved = false;
};

struct CandidateEvent {
  double t = 0;
  std::size_t row = 0;  ///< the first row after the event (of a chain at one instant, its first step)
  Mode from, to;
  bool bounce = false;  ///< an impact that left the contact set unchanged
  Mode touched;         ///< every constraint that joined at this instant (a bounce's normal too)
};

struct ResetCheck {
  double t = 0;
  std::size_t row = 0;                    ///< the candidate's row after the impact
  Vec<double> qd_minus, expected, candidate;
  double error = 0;                       ///< ‖candidate − expected‖∞
  bool violation = false;
};

struct ForceViolation {
  double t = 0;
  std::size_t row = 0;
  std::size_t constraint = 0;
  std::string kind;  ///< negative_normal_force, outside_friction_cone, friction_not_opposing_sliding
  double value = 0;  ///< by how much
};

struct StateError {
  double max = 0, t = 0;          ///< the largest error (relative: /(1 + scale)) and where
  std::string component;          ///< "q_x", "qd_theta", …
  std::vector<double> per_component;  ///< absolute, q then qd
};

struct Comparison {
  Simulation<double> reference;
  Mode start_mode;
  double start_projection = 0;    ///< how far the first state was moved onto start_mode's manifold
  double vel_tol = 0;             ///< the velocity tolerance used
  bool candidate_modes = false;   ///< the contact sets are the candidate's own mode column (else inferred)
  std::vector<MatchedEvent> events;
  std::vector<CandidateEvent> candidate_events, extra_events;
  StateError error_total, error_before;  ///< over all rows, and up to the first missing or extra event
  std::optional<double> first_discrepancy;  ///< the time of the first missing or extra event
  struct Penetration {
    double depth = 0, t = 0;
    std::size_t row = 0;
    std::optional<std::size_t> constraint;
  } penetration;
  struct Energy {
    bool available = false;
    double max_gain = 0, t = 0;           ///< the largest gain between consecutive rows of one contact set
    std::vector<std::pair<double, double>> at_events;  ///< (t, gain across the candidate event)
  } energy;
  std::vector<ResetCheck> resets;          ///< every candidate impact
  std::vector<ForceViolation> force_violations;
  /// Per candidate row: the reference state at its time (after the event, at an event instant).
  std::vector<State<double>> reference_at_rows;
  std::vector<Vec<double>> candidate_gaps, reference_gaps;  ///< per row, per constraint
  bool agrees = false;
  std::string verdict;                     ///< "agrees", or the first difference in words
  std::vector<std::string> differences;    ///< every difference in words, in time order
};

/// The comparison. Errors: state_not_in_domain (the first row penetrates, naming it and the
/// constraint), not_a_mode (a given mode), and the model's own (singular mass at a row, …).
Comparison compare(const CompareModel& m, const CandidateTrajectory& c, const CompareOptions& o);

}  // namespace rbhd
