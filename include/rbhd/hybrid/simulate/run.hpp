// rbhd — executions: the run so far (docs/conventions.md §6) and how it stops.
//
// A run is the point it has reached, (t, I, x) in the result and the slip of the current arc beside
// it, together with everything recorded on the way: events, arcs, samples, counts. It stops with a
// status and its message, or with step_failure when an error inside a step means what that status
// says; every other error propagates.
#pragma once

#include "rbhd/hybrid/simulate.hpp"

#include <algorithm>
#include <iterator>
#include <string>
#include <string_view>

namespace rbhd::detail {

/// Whether an error thrown inside a step means what the status step_failure says: the run reached a
/// state where the model or the method cannot go on — the step bound or an arc that cannot leave its
/// start (step_failure), contact equations without a solution (singular_constraints), a reset whose
/// preconditions the reached state misses (state_not_in_domain), a sliding row without its direction
/// (slip_required), a state, force or row that is no longer finite (not_a_number), a mass matrix
/// that is not positive definite there (model_invalid). Anything else — a failed internal invariant
/// (std::logic_error from RBHD_DEMAND / RBHD_ASSERT), an error of another code — is not an answer and
/// propagates to the caller (the oracle's internal_error, docs/protocol.md §5).
inline bool is_step_failure(const Error& e) {
  static constexpr std::string_view codes[] = {"step_failure", "singular_constraints", "state_not_in_domain",
                                               "slip_required", "not_a_number", "model_invalid"};
  return std::find(std::begin(codes), std::end(codes), e.code()) != std::end(codes);
}

/// The execution so far: its result (whose t, mode and x are the point reached), the slip of the
/// current arc's sliding rows, and whether it has stopped.
template <class S> struct Run {
  Simulation<S> result;
  Slip slip;
  bool stopped = false;

  /// The first stop is the run's: its status and message; later ones are ignored.
  void stop(SimulationStatus s, std::string message) {
    if (stopped) return;
    stopped = true;
    result.status = s;
    result.message = std::move(message);
  }
};

}  // namespace rbhd::detail
