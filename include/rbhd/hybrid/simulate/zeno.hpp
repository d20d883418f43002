// rbhd — executions: accumulating impacts (Zeno, docs/conventions.md §6; proofs/simulate_method.md (e)).
//
// Impact instants t_1 < … < t_n whose intervals Δ_j = t_j − t_{j−1} shrink geometrically (ratios
// r_j = Δ_j/Δ_{j−1} in (0, 0.99] over a window) accumulate at t∞ = t_n + Σ_{j>n} Δ_j. The tail is
// bounded by the ratios' monotonicity: if they do not decrease and stay below the limit ρ of the
// speed ratios across impacts (the rocking block, proofs/simulate_bodies.md J4), then
//     t_n + Δ_n r_n/(1 − r_n) ≤ t∞ ≤ t_n + Δ_n ρ/(1 − ρ);
// if they do not increase, t_n ≤ t∞ ≤ t_n + Δ_n r_n/(1 − r_n). The bracket narrows as O(Δ_n (ρ − r_n)),
// so following the impacts further makes it as narrow as asked.
#pragma once

#include "rbhd/hybrid/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace rbhd {

template <class S> std::optional<S> zeno_accumulation(const std::vector<S>& instants, int window) {
  if (window < 2 || instants.size() < static_cast<std::size_t>(window) + 1) return std::nullopt;
  const std::size_t n = instants.size();
  using std::log;
  S log_ratio = S(0);
  for (std::size_t k = n - static_cast<std::size_t>(window) + 1; k < n; ++k) {
    const S previous = instants[k - 1] - instants[k - 2], now = instants[k] - instants[k - 1];
    if (!(previous > S(0)) || !(now > S(0)) || !(now <= S(0.99) * previous)) return std::nullopt;
    log_ratio += log(S(now / previous));
  }
  using std::exp;
  const S r = exp(S(log_ratio / S(window - 1)));
  const S last = instants[n - 1] - instants[n - 2];
  return S(instants[n - 1] + last * r / (S(1) - r));
}

template <class S>
std::optional<AccumulationBracket<S>> zeno_bracket(const std::vector<S>& instants, const S& speed_ratio, int window) {
  if (!zeno_accumulation(instants, window)) return std::nullopt;  // not shrinking geometrically (yet)
  const std::size_t n = instants.size();
  // The instants carry the location error δt of the scalar's precision: each ratio is known to
  // ±noise_j = 4δt/Δ_j, and monotonicity is read with that slack.
  const S dt = S(S(std::numeric_limits<S>::epsilon()) * S(1024) * (S(1) + abs_value(instants.back())));
  const auto interval = [&](std::size_t j) { return S(instants[j] - instants[j - 1]); };
  const auto ratio = [&](std::size_t j) { return S(interval(j) / interval(j - 1)); };
  const auto noise = [&](std::size_t j) { return S(S(4) * dt / interval(j)); };
  bool rising = true, falling = true;
  for (std::size_t j = n - static_cast<std::size_t>(window) + 2; j < n; ++j) {
    if (ratio(j) < ratio(j - 1) - noise(j) - noise(j - 1)) rising = false;
    if (ratio(j) > ratio(j - 1) + noise(j) + noise(j - 1)) falling = false;
  }
  const S last = interval(n - 1), r = ratio(n - 1), e = noise(n - 1);
  const auto tail = [&](const S& q) { return S(last * q / (S(1) - q)); };
  const S tn = instants.back();
  if (rising && speed_ratio + e < S(1) && !(speed_ratio < r - e)) {
    const S lo = r - e > S(0) ? S(r - e) : S(0);
    return AccumulationBracket<S>{S(tn + tail(lo) - dt), S(tn + tail(S(speed_ratio + e)) + dt)};
  }
  if (falling && r + e < S(1)) return AccumulationBracket<S>{S(tn - dt), S(tn + tail(S(r + e)) + dt)};
  return std::nullopt;
}

namespace detail {
/// The limit mode of accumulating impacts (docs/conventions.md §6): every normal touching at `now` (the state
/// after the last impact), with each of its tangential rows whose velocity after the impacts shrinks —
/// zero, or at most 1.001·speed_ratio times its larger value one or two impacts before (`after`: the
/// states after the last impacts, newest first; `at` snapshots one of them).
template <class S, class At>
Mode limit_mode(const Snapshot<S>& now, const std::vector<State<S>>& after, const S& speed_ratio, const At& at) {
  const ConstraintSet& K = now.constraints();
  Mode Z;
  for (auto k : K.normals().indices())
    if (now.touching(k)) Z = Z.with(k);
  for (std::size_t i = 0; i < K.size(); ++i) {
    if (K.is_normal(i) || !Z.contains(K.alpha(i))) continue;
    const S v = abs_value(S(now.velocity(i)));
    S before = v;
    if (after.size() >= 3) before = std::max(abs_value(S(at(after[1]).velocity(i))), abs_value(S(at(after[2]).velocity(i))));
    if (Tolerance<S>::is_zero(v, now.velocity_scale(i)) || v <= speed_ratio * S(1.001) * before) Z = Z.with(i);
  }
  return Z;
}
}  // namespace detail

}  // namespace rbhd
