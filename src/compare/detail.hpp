// The pieces of `compare` (rbhd/compare/compare.hpp), one file each: the reference's dense output
// (dense.cpp), the candidate's contact sets and events and their alignment (events.cpp), the report
// (compare.cpp).
#pragma once

#include "rbhd/compare/compare.hpp"

namespace rbhd::compare_detail {

/// The reference execution as piecewise cubic Hermite curves, one per arc and slip (a sliding row's
/// reversal within an arc starts a new one): q from (q, qd) and qd from (qd, q̈) at the knots (the
/// execution's step ends, its event states, q̈ from F_I at each), so the error between knots is O(h⁴) in both.
class DenseReference {
 public:
  DenseReference(const Simulation<double>& run, Mode start_mode, const State<double>& start, double t0,
                 const std::function<Snapshot<double>(double, const State<double>&)>& snapshot);
  /// The reference states at t, one per piece whose span holds t (two at an event instant, in order:
  /// before, after, and at a reversal); empty outside the execution.
  std::vector<State<double>> at(double t) const;

 private:
  struct Knot {
    double t;
    State<double> x;
    Vec<double> qdd;
  };
  std::vector<std::vector<Knot>> arcs_;
};

/// The M-orthogonal projection of qd onto ker A_I (the rows of I at s).
Vec<double> project_velocity(const Snapshot<double>& s, Mode I, const Vec<double>& qd);

/// Per candidate row: the gaps a_α(k)(q) and velocities A_k qd of every constraint k, the size of the
/// terms of those velocities (max over k of Σ_i |A_ki qd_i|, the scale of Tolerance), and the contact set.
struct Rows {
  std::vector<Vec<double>> gap, vel;
  std::vector<double> vel_scale;
  std::vector<Mode> set;
};
/// The gaps, velocities and their scales of every row (the sets are left to contact_sets).
Rows contact_rows(const CompareModel& m, const CandidateTrajectory& c);
/// The contact sets of the rows: the candidate's own mode column where it has one, else the rule of
/// rbhd/compare/compare.hpp at each row.
void contact_sets(const ConstraintSet& K, const CandidateTrajectory& c, Rows& r, double gap_tol, double vel_tol);
/// The contact set of one row (the rule of rbhd/compare/compare.hpp).
Mode contact_set(const ConstraintSet& K, const Vec<double>& gap, const Vec<double>& vel, double gap_tol, double vel_tol);

/// The candidate's events, dated (rbhd/compare/compare.hpp).
std::vector<CandidateEvent> candidate_events(const ConstraintSet& K, const CandidateTrajectory& c, const Rows& r, double gap_tol, double vel_tol);

/// The reference's events, one per instant (a chain at one t is one event, from its first mode to its
/// last; the candidate's events at one instant are merged the same way).
std::vector<MatchedEvent> reference_events(const Simulation<double>& run);

/// Aligns the two event lists in order, the least total cost taken: a match needs equal from and to
/// and costs |dt| / span; a run of consecutive reference events, all between the two rows around one
/// candidate event (its row before and its row: the candidate cannot see between them; within tol (1 + |t|)
/// of them, the agreement asked of an event time, as when the row before is the event's own instant),
/// matches that event when the run goes from its from to its to, at the same cost per reference event, marked
/// unresolved; each unmatched event costs 1. `t` are the candidate's row times. Fills t_candidate and
/// candidate, returns the unmatched candidate events.
std::vector<CandidateEvent> align(std::vector<MatchedEvent>& reference, const std::vector<CandidateEvent>& candidate,
                                  const std::vector<double>& t, double span, double tol);

}  // namespace rbhd::compare_detail
