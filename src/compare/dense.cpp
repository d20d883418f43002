// The reference's dense output at any time (src/compare/detail.hpp): cubic Hermite on each arc.
#include "compare/detail.hpp"

#include "rbhd/hybrid/flow.hpp"

#include <Eigen/QR>

#include <algorithm>

namespace rbhd::compare_detail {

Vec<double> project_velocity(const Snapshot<double>& s, Mode I, const Vec<double>& qd) {
  if (I.empty()) return qd;
  Mat<double> A(static_cast<Eigen::Index>(I.size()), s.n());
  Eigen::Index r = 0;
  for (auto k : I.indices()) A.row(r++) = s.A.row(static_cast<Eigen::Index>(k));
  const Mat<double> W = A * s.Minv * A.transpose();
  return qd - s.Minv * A.transpose() * W.completeOrthogonalDecomposition().solve(Vec<double>(A * qd));
}

DenseReference::DenseReference(const Simulation<double>& run, Mode start_mode, const State<double>& start, double t0,
                               const std::function<Snapshot<double>(double, const State<double>&)>& snapshot) {
  const std::size_t arcs = run.events.size() + 1;
  arcs_.resize(arcs);
  std::vector<Mode> mode(arcs, start_mode);
  std::vector<Slip> slip(arcs);
  for (std::size_t j = 1; j < arcs; ++j) mode[j] = run.events[j - 1].to, slip[j] = run.events[j - 1].slip;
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
  // An arc j whose slip turns within it (a sliding row's velocity reversing: the execution's arcs of one j,
  // Arc::slip each) is one piece per slip, split at the reversal's knot (a step end), which both pieces hold:
  // q̈ jumps there, and a cubic across it would smear the jump over the steps around it.
  std::vector<std::vector<Knot>> pieces;
  std::vector<Slip> piece_slip;
  std::vector<Mode> piece_mode;
  for (std::size_t j = 0; j < arcs; ++j) {
    std::vector<std::pair<double, Slip>> turns;  // (the t from which it holds, the slip) of j's later arcs
    bool first = true;
    for (const auto& a : run.arcs) {
      if (a.j != j) continue;
      if (first) slip[j] = a.slip, first = false;
      else turns.push_back({a.t0, a.slip});
    }
    std::vector<Knot> k = std::move(arcs_[j]);
    Slip current = slip[j];
    for (const auto& [t, next] : turns) {
      const auto it = std::find_if(k.begin(), k.end(), [t = t](const Knot& x) { return x.t >= t; });
      std::vector<Knot> before(k.begin(), it);
      if (it != k.end() && it->t == t) before.push_back(*it);  // the reversal's knot ends this piece and starts the next
      k.erase(k.begin(), it);
      pieces.push_back(std::move(before)), piece_slip.push_back(current), piece_mode.push_back(mode[j]);
      current = next;
    }
    pieces.push_back(std::move(k)), piece_slip.push_back(current), piece_mode.push_back(mode[j]);
  }
  arcs_ = std::move(pieces);
  for (std::size_t j = 0; j < arcs_.size(); ++j) {
    auto& k = arcs_[j];
    for (std::size_t i = 0; i < k.size(); ++i) {
      // F_I at the knot; where its A_I qd is a rounding off 0 (outside D_I at Tolerance's rule, as a step
      // end in a mode at rest on a corner is), at its velocity projected onto ker A_I (a rounding's move).
      for (int attempt = 0; attempt < 2 && k[i].qdd.size() == 0; ++attempt) {
        try {
          Snapshot<double> s = snapshot(k[i].t, k[i].x);
          if (attempt == 1) s = snapshot(k[i].t, State<double>{k[i].x.q, project_velocity(s, piece_mode[j], k[i].x.qd)});
          k[i].qdd = flow(s, piece_mode[j], piece_slip[j]).qdd;
        } catch (const Error&) {  // a knot F_I cannot evaluate (rounding at a corner): the chord's slope, below
        }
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
