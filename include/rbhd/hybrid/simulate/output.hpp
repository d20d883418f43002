// rbhd — executions: what a run shows (docs/protocol.md §4.10): the trajectory's dense output points,
// one Sample per (t, j), and the progress reported while it runs.
#pragma once

#include "rbhd/hybrid/simulate/mode_flow.hpp"

#include <chrono>
#include <cstddef>
#include <functional>
#include <vector>

namespace rbhd::detail {

/// The trajectory of a run: `record` whether it is kept, `step` the output step (0: the end of each
/// integration step).
template <class S> struct Output {
  bool record = true;
  S step = S(0);

  /// A dense output point at transition count j on the flow f. One per instant and j
  /// (docs/protocol.md §4.10): a point at the (t, j) of the last one is that one — an arc's start,
  /// already settle's sample; an event or `until` on an output point. The two rows of an event
  /// differ in j.
  template <Model Mdl>
  void sample(std::vector<Sample<S>>& trajectory, std::size_t j, const ModeFlow<Mdl>& f, const S& t, const State<S>& x) const {
    if (!record) return;
    if (!trajectory.empty() && trajectory.back().t == t && trajectory.back().j == j) return;
    const Snapshot<S> s = f.snap(t, x);
    trajectory.push_back({t, j, f.I, x.q, x.qd, f.acceleration(s).second, s.gap});
  }

  /// The output points of the arc from t0 up to t, on its dense output: with an output step, t0 and
  /// t0 + k·step not yet recorded (k counted, so no rounding accumulates; it is the arc's next k on
  /// return); else t itself, the end of a step.
  template <Model Mdl, class Dense>
  void until(std::vector<Sample<S>>& trajectory, std::size_t j, const ModeFlow<Mdl>& f, const S& t0, std::size_t& k,
             const S& t, const Dense& dense) const {
    if (!record) return;
    if (step > S(0)) {
      for (S next = t0 + S(k) * step; !(t < next); next = t0 + S(++k) * step) sample(trajectory, j, f, next, dense(next));
    } else {
      sample(trajectory, j, f, t, dense(t));
    }
  }
};

/// SimulationOptions::progress, called at most twice a second of wall-clock time.
template <class S> class Progress {
 public:
  explicit Progress(const std::function<void(const S& t, std::size_t events)>& report)
      : report_(report), wall_(std::chrono::steady_clock::now()) {}

  void operator()(const S& t, std::size_t events) {
    if (!report_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - wall_ < std::chrono::milliseconds(500)) return;
    wall_ = now;
    report_(t, events);
  }

 private:
  const std::function<void(const S& t, std::size_t events)>& report_;
  std::chrono::steady_clock::time_point wall_;
};

}  // namespace rbhd::detail
