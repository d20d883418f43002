// The reference's dense output at any time (src/compare/detail.hpp): cubic Hermite on each arc.
#include "compare/detail.hpp"

#include "rbhd/hybrid/flow.hpp"

#include <algorithm>

namespace rbhd::compare_detail {

DenseReference::DenseReference(const Simulation<double>& run, Mode start_mode, const State<double>& start, double t0,
                               const std::function<Snapshot<double>(double, const State<double>&)>& snapshot) {
  const std::size_t arcs = run.events.size() + 1;
  arcs_.resize(arcs);
  std::vector<Mode> mode(arcs, start_mode);
  std::vector<Slip> slip(arcs);
  for (std::size_t j = 1; j < arcs; ++j) mode[j] = run.events[j - 1].to, slip[j] = run.events[j - 1].slip;
  for (const auto& a : run.arcs)
    if (a.j < arcs) slip[a.j] = a.slip;
  const auto add = [&](std::size_t j, double t, const State<double>& x) {
    auto& k = arcs_[j];
    if (!k.empty() && !(t > k.back().t)) return;
    k.push_back({t, x, Vec<double>()});
  };
  add(0, t0, start);
  for (std::size_t j = 1; j < arcs; ++j) {
    const auto& e = run.events[j - 1];
    add(j - 1, e.t, State<double>{e.q, e.qd_minus});
    add(j, e.t, State<double>{e.q, e.qd_plus});
  }
  // The samples of arc j lie between its first and last event states: insert them in time order.
  for (const auto& s : run.trajectory) {
    if (s.j >= arcs) continue;
    auto& k = arcs_[s.j];
    const auto it = std::lower_bound(k.begin(), k.end(), s.t, [](const Knot& a, double t) { return a.t < t; });
    if (it != k.end() && it->t == s.t) continue;
    k.insert(it, Knot{s.t, State<double>{s.q, s.qd}, Vec<double>()});
  }
  if (!run.events.empty() || run.t > t0) {
    // The final state ends the last arc (a Zeno tail, which has no arc, ends at the last impact).
    const auto& last = run.events.empty() ? nullptr : &run.events.back();
    if (!last || last->cause != EventCause::zeno_limit) add(arcs - 1, run.t, run.x);
  }
  for (std::size_t j = 0; j < arcs; ++j) {
    auto& k = arcs_[j];
    for (std::size_t i = 0; i < k.size(); ++i) {
      try {
        k[i].qdd = flow(snapshot(k[i].t, k[i].x), mode[j], slip[j]).qdd;
      } catch (const Error&) {  // a knot F_I cannot evaluate (rounding at a corner): the chord's slope
        k[i].qdd = Vec<double>();
      }
    }
    for (std::size_t i = 0; i < k.size(); ++i) {
      if (k[i].qdd.size() != 0) continue;
      const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, k.size() - 1);
      k[i].qdd = a == b || !(k[b].t > k[a].t) ? Vec<double>(Vec<double>::Zero(k[i].x.q.size()))
                                               : Vec<double>((k[b].x.qd - k[a].x.qd) / (k[b].t - k[a].t));
    }
  }
}

std::vector<State<double>> DenseReference::at(double t) const {
  std::vector<State<double>> r;
  for (const auto& k : arcs_) {
    if (k.empty() || t < k.front().t || t > k.back().t) continue;
    if (k.size() == 1) {
      r.push_back(k.front().x);
      continue;
    }
    auto hi = std::lower_bound(k.begin(), k.end(), t, [](const Knot& a, double x) { return a.t < x; });
    if (hi == k.begin()) ++hi;
    const Knot& a = *(hi - 1);
    const Knot& b = *hi;
    const double h = b.t - a.t, s = (t - a.t) / h;
    const double h00 = (2 * s - 3) * s * s + 1, h10 = ((s - 2) * s + 1) * s, h01 = (3 - 2 * s) * s * s, h11 = (s - 1) * s * s;
    r.push_back(State<double>{h00 * a.x.q + h10 * h * a.x.qd + h01 * b.x.q + h11 * h * b.x.qd,
                              h00 * a.x.qd + h10 * h * a.qdd + h01 * b.x.qd + h11 * h * b.qdd});
  }
  return r;
}

}  // namespace rbhd::compare_detail
