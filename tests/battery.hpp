// A battery of ordinary scenes (issue 10, item 2): seeded random executions of the bodies users
// simulate most — boxes, the bar, a rod, a double pendulum against a wall, a disk, a point in a
// V-groove, rocking blocks — and the checks every one of their runs must pass. Shared by the ctest
// subset (tests/test_battery.cpp) and the benchmark (bench/battery.cpp, `rbhd_battery`).
//
// A scene is everything `rbhd simulate` needs: a model file of examples/models, parameter overrides,
// the start mode, q, qd, until, the scalar and the tolerance (0: the scalar's default). Numbers are
// kept as the texts the command line would be given, so a scene reproduces as one command line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rbhd::battery {

struct Scene {
  std::string family;                        ///< box, bar, rod, double_pendulum, disk, vgroove, rocking
  std::size_t index = 0;                     ///< its place in the battery (stable for a seed)
  std::string model;                         ///< file name in examples/models
  std::map<std::string, std::string> params; ///< parameter overrides (--param name=value)
  std::vector<std::string> mode;             ///< constraint names of the start mode I0
  std::vector<std::string> q, qd;            ///< the start state, as texts read by parse_scalar
  std::string until;
  std::string scalar;                        ///< double, mp50 or mp100
  std::string tol = "0";                     ///< 0: the scalar's default tolerance

  /// The `rbhd simulate` command line that runs this scene (the model read from `models_dir`),
  /// with `until` replaced when `until_override` is not empty.
  std::string command(const std::string& models_dir, const std::string& until_override = "") const;
  /// "box#12 (double, tol 1e-10)".
  std::string name() const;
};

/// The whole battery for a seed: ≥ 200 scenes in double, an mp50 subset and an mp100 subset (fewer
/// and shorter), every family in each, tolerances from the loosest to the tightest a user may ask
/// for (double 1e-6…1e-14, mp50 1e-20…1e-45, mp100 1e-40…1e-90, and each scalar's default).
/// Deterministic: the same seed gives the same scenes on every platform (std::mt19937_64 and our
/// own mapping of its integers to decimals).
inline constexpr std::uint64_t default_seed() { return 20261215; }
std::vector<Scene> generate(std::uint64_t seed = default_seed());
std::vector<std::string> families();

/// One check that failed, and why (with the numbers).
struct Failure {
  std::string check;   ///< status, recheck, event_energy, energy, gap, prefix
  std::string reason;
};

/// A run of a scene and the verdict of every check.
struct Outcome {
  std::string status;                 ///< to_string(SimulationStatus)
  std::string message;                ///< the simulator's message for a stop
  std::size_t events = 0;
  std::string t_final;
  double seconds = 0;                 ///< wall time of the run itself (not of the checks)
  std::vector<Failure> failures;      ///< empty: every check passed
  std::string prefix_until;           ///< the T′ of the prefix run, for its command line
  bool passed() const { return failures.empty(); }
};

/// Runs the scene through the library (load_model → PolyhedralModel or ExpressionModel → simulate)
/// and checks the run:
///  1. status: reached_time or zeno; ambiguous or no_admissible_mode only when the guard, asked again
///     at the stop state in exact arithmetic (polyhedral models) or mp100, finds the admissible set
///     really multiple or really empty; never step_failure or instantaneous_cycle.
///  2. energy: the models have no inputs, so E = ½ qdᵀM qd + V never grows — at each impulsive event
///     E(qd⁺) ≤ E(qd⁻) up to rounding (the plastic reset is an M-orthogonal projection), and along the
///     recorded samples no value exceeds an earlier one by more than the integration error.
///  3. gaps: no gap a_k(q) below −(integration error) at any event: an impact is caught before the
///     body is inside the floor.
///  4. prefix: the same scene asked to stop at T′ < T (midway between two event instants, or half the
///     time reached) reaches T′ and has the same events before T′: the same modes and causes, at times
///     within 100 tol·max(1, t) — the integration error, since the two runs need not take the same
///     steps (the simulator draws its first step from until − t0).
Outcome run(const Scene& scene, const std::string& models_dir);

}  // namespace rbhd::battery
