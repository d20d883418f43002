// rbhd — executions: the impact instants of a run, read for Zeno (docs/conventions.md §6;
// proofs/simulate_method.md (e), (g)). After each impact at a new instant the impacts are followed
// until the bracket of t∞ (zeno.hpp) is `zeno_width` narrow; the run then stops with zeno or goes on
// from the limit (rbhd/hybrid/simulate/chain.hpp).
#pragma once

#include "rbhd/hybrid/simulate/zeno.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace rbhd::detail {

/// Impacts that accumulate: the bracket of t∞, and the speed ratio across the impacts it was read
/// with (the limit mode's test, zeno.hpp limit_mode).
template <class S> struct Accumulation {
  AccumulationBracket<S> bracket;
  S speed_ratio;
};

/// The distinct impact instants of a run and the kinetic energy after the impact at each.
template <class S> class ImpactInstants {
 public:
  /// Whether an impact at t comes after every instant so far.
  bool is_new(const S& t) const { return instants_.empty() || instants_.back() < t; }

  /// After the impact at a new instant t with kinetic energy `kinetic` after it (in a run from t0
  /// until `until`): the accumulation, once its bracket is `width` narrow (relative) or the
  /// intervals are down to the instants' own precision (nothing more to learn), and before `until`.
  std::optional<Accumulation<S>> impact(const S& t, const S& kinetic, const S& t0, const S& until, int window, const S& width) {
    instants_.push_back(t);
    kinetics_.push_back(kinetic);
    std::vector<S> seen;
    const auto z = bracket(window, seen);
    if (!z || until < z->bracket.lower) return std::nullopt;
    const S wide = z->bracket.upper - z->bracket.lower, size = std::max(abs_value(z->bracket.upper), S(z->bracket.upper - t0));
    const std::size_t n = seen.size();
    const S last = seen[n - 1] - seen[n - 2];
    if (wide <= width * size || last < S(S(std::numeric_limits<S>::epsilon()) * S(1 << 20) * (S(1) + abs_value(t)))) return z;
    return std::nullopt;
  }

  /// An arc ended where it began twice after an impact at this instant: the impacts come faster than
  /// the run resolves them (their velocities are down to its tolerance). If the last instants shrink
  /// geometrically (a window of 3), t∞ is bracketed from them and the run goes on as for zeno.
  std::optional<Accumulation<S>> unresolved() const {
    std::vector<S> seen;
    return instants_.size() >= 4 ? bracket(3, seen) : std::nullopt;
  }

  /// The impacts are over (the run is at their limit).
  void clear() {
    instants_.clear();
    kinetics_.clear();
  }

 private:
  std::vector<S> instants_;  // distinct impact instants
  std::vector<S> kinetics_;  // kinetic energy after the impact at each of them

  /// The bracket of t∞ from the impact instants over `window` intervals. Impacts that alternate
  /// between two contacts (a point driven into a corner: a long interval after one wall, a short one
  /// after the other) shrink geometrically every second impact, so the instants are read with
  /// stride 1, then 2 (`seen`: the instants read). The speed ratio is the speed after the last
  /// impact over the one `stride` impacts before.
  std::optional<Accumulation<S>> bracket(int window, std::vector<S>& seen) const {
    using std::sqrt;
    for (std::size_t stride = 1; stride <= 2; ++stride) {
      seen.clear();
      for (std::size_t k = (instants_.size() - 1) % stride; k < instants_.size(); k += stride) seen.push_back(instants_[k]);
      const std::size_t n = kinetics_.size();
      const S before = n > stride ? kinetics_[n - 1 - stride] : S(0);
      const S speed_ratio = before > S(0) ? S(sqrt(S(kinetics_.back() / before))) : S(1);
      if (auto z = zeno_bracket(seen, speed_ratio, window)) return Accumulation<S>{*z, speed_ratio};
    }
    return std::nullopt;
  }
};

}  // namespace rbhd::detail
