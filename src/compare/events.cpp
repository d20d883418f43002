// The candidate's contact sets and events, the reference's events by instant, and their alignment
// (src/compare/detail.hpp).
#include "compare/detail.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbhd::compare_detail {

Mode contact_set(const ConstraintSet& K, const Vec<double>& gap, const Vec<double>& vel, double gap_tol, double vel_tol) {
  Mode I;
  for (std::size_t k = 0; k < K.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    // touching at rest, or pushed back out of a penetration (a soft contact's recovery)
    if (K.is_normal(k) && gap[i] <= gap_tol && (std::abs(vel[i]) <= vel_tol || (gap[i] < 0 && vel[i] > 0))) I = I.with(k);
  }
  for (std::size_t k = 0; k < K.size(); ++k)
    if (!K.is_normal(k) && I.contains(K.alpha(k)) && std::abs(vel[static_cast<Eigen::Index>(k)]) <= vel_tol) I = I.with(k);
  return I;
}

Rows contact_rows(const CompareModel& m, const CandidateTrajectory& c) {
  Rows r;
  for (std::size_t i = 0; i < c.size(); ++i) {
    Snapshot<double> s;
    try {
      s = m.snapshot(c.t[i], c.x[i]);
    } catch (const Error& e) {
      throw Error(e.code(), c.source + ": " + c.where[i] + ": " + e.what());
    }
    r.gap.push_back(s.gap);
    r.vel.push_back(s.A * s.qd);
    r.vel_scale.push_back(s.A.rows() == 0 ? 0.0 : Vec<double>(s.A.cwiseAbs() * s.qd.cwiseAbs()).maxCoeff());
  }
  return r;
}

void contact_sets(const ConstraintSet& K, const CandidateTrajectory& c, Rows& r, double gap_tol, double vel_tol) {
  r.set.clear();
  for (std::size_t i = 0; i < c.size(); ++i) r.set.push_back(c.mode.empty() ? contact_set(K, r.gap[i], r.vel[i], gap_tol, vel_tol) : c.mode[i]);
}

namespace {

double idx(const Vec<double>& v, std::size_t k) { return v[static_cast<Eigen::Index>(k)]; }

/// Where y (sampled at the rows [from, to]) first reaches 0 going down, by linear interpolation.
std::optional<double> first_zero(const CandidateTrajectory& c, std::size_t from, std::size_t to, const std::function<double(std::size_t)>& y) {
  for (std::size_t a = from; a < to; ++a) {
    const double ya = y(a), yb = y(a + 1);
    if (ya > 0 && yb <= 0) return c.t[a] + (c.t[a + 1] - c.t[a]) * ya / (ya - yb);
    if (a == from && ya <= 0) return c.t[a];
  }
  return std::nullopt;
}

/// Where normal n's gap, extrapolated from row a on — g + v τ + ½ ȧ τ², its gap and velocity at a and the
/// acceleration of the velocity from row a − 1 (when row a − 1 is of the same arc, `first` on) —, reaches
/// 0 within [t_a, t_{a+1}]: the impact is dated on the approach, not between it and the row after the
/// plastic reset (there the gap's slope jumps, and a chord through row a + 1 lands on t_{a+1}).
std::optional<double> impact_from(const CandidateTrajectory& c, const Rows& r, std::size_t first, std::size_t a, std::size_t n) {
  const double g = idx(r.gap[a], n), v = idx(r.vel[a], n);
  const double acc = a > first && c.t[a] > c.t[a - 1] ? (v - idx(r.vel[a - 1], n)) / (c.t[a] - c.t[a - 1]) : 0.0;
  const double disc = v * v - 2 * acc * g, den = -v + std::sqrt(std::max(disc, 0.0));
  if (!(g > 0) || disc < 0 || !(den > 0)) return std::nullopt;
  return std::clamp(c.t[a] + 2 * g / den, c.t[a], c.t[a + 1]);  // the root of least τ, in the form without cancellation
}

/// The instant of the change of contact set between rows k − 1 and k, read from the rows (the previous
/// event's first row is `previous`): where a joining normal's gap reaches 0, a joining tangential's slip
/// reaches 0, or a leaving constraint's velocity extrapolates back to 0 from the rows after it. Each on the
/// candidate's data, interpolated or extrapolated to the crossing; nothing when no row says.
std::optional<double> crossing(const ConstraintSet& K, const CandidateTrajectory& c, const Rows& r, std::size_t previous, std::size_t k,
                               double gap_tol, double vel_tol) {
  const Mode from = r.set[k - 1], to = r.set[k], joined = to.minus(from), left = from.minus(to);
  for (auto j : (joined & K.normals()).indices()) {
    // Rows from the previous event on where j touches but separates are j leaving, not joining: a
    // rocking block's impact of one corner at θ = 0 has the other's gap at 0 too, moving away.
    std::size_t from_row = previous;
    while (from_row < k && idx(r.gap[from_row], j) <= gap_tol && idx(r.vel[from_row], j) > vel_tol) ++from_row;
    std::optional<double> t = first_zero(c, from_row, k, [&](std::size_t a) { return idx(r.gap[a], j); });
    // The gap reaching 0 only at row k (touching there, after the reset): extrapolated from row k − 1.
    if (t && k > from_row && idx(r.gap[k - 1], j) > 0 && *t > c.t[k - 1])
      if (const auto e = impact_from(c, r, std::max(from_row, previous), k - 1, j)) t = e;
    for (std::size_t b = from_row; b <= k && !t; ++b)
      if (idx(r.gap[b], j) <= gap_tol) t = c.t[b];
    if (t) return t;
  }
  for (auto j : joined.minus(K.normals()).indices()) {
    // The slip s of row k − 1 (still slipping), signed so that it is positive there. It sticks at row k:
    // its slope jumps there, so its zero is extrapolated from the two slipping rows before k, k − 2 and k − 1
    // when both are of this arc and s decreases, else interpolated between k − 1 and k.
    const double sign = idx(r.vel[k - 1], j) < 0 ? -1 : 1;
    const auto slip = [&](std::size_t a) { return sign * idx(r.vel[a], j); };
    if (k >= previous + 2 && c.t[k - 1] > c.t[k - 2] && slip(k - 2) > slip(k - 1) && slip(k - 1) > 0)
      return std::clamp(c.t[k - 1] + slip(k - 1) * (c.t[k - 1] - c.t[k - 2]) / (slip(k - 2) - slip(k - 1)), c.t[k - 1], c.t[k]);
    if (const auto t = first_zero(c, k - 1, k, slip)) return t;
  }
  for (auto j : left.indices()) {
    if (k + 1 >= c.size() || !(c.t[k + 1] > c.t[k])) break;
    const double v0 = std::abs(idx(r.vel[k], j)), v1 = std::abs(idx(r.vel[k + 1], j));
    if (v1 > v0) return std::clamp(c.t[k] - v0 * (c.t[k + 1] - c.t[k]) / (v1 - v0), c.t[previous], c.t[k]);
  }
  return std::nullopt;
}

/// Whether a and b are one instant, to the rounding of an extrapolated time (the liftoff after a plastic
/// impact read back from the rows after it lands an ulp or two off the jump's t).
bool same_instant(double a, double b) { return std::abs(a - b) <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(b)); }

/// The events of a candidate that writes its own mode (and j): a row whose mode or j differs from the row
/// before it. Dated at the instant of a t written twice, else where crossing() reads it; every normal
/// outside the set before that approached at row k − 1 and touches at row k (within gap_tol) was touched —
/// a touch, an impact and a liftoff at one instant, leaves the mode unchanged and is a bounce.
std::vector<CandidateEvent> events_from_columns(const ConstraintSet& K, const CandidateTrajectory& c, const Rows& r, double gap_tol, double vel_tol) {
  std::vector<CandidateEvent> events;
  std::size_t previous = 0;
  for (std::size_t k = 1; k < c.size(); ++k) {
    const Mode from = r.set[k - 1], to = r.set[k];
    if (from == to && (c.j.empty() || c.j[k] == c.j[k - 1])) continue;
    Mode touched = to;
    for (auto n : K.normals().minus(from).indices())
      if (idx(r.gap[k], n) <= gap_tol && idx(r.vel[k - 1], n) < -vel_tol) touched = touched.with(n);
    std::optional<double> t = c.t[k] == c.t[k - 1] ? std::optional(c.t[k]) : crossing(K, c, r, previous, k, gap_tol, vel_tol);
    for (auto n : touched.minus(to).indices())  // a touch between rows: where the approach reaches the surface
      if (!t) t = impact_from(c, r, previous, k - 1, n);
    const double te = t.value_or(c.t[k]);
    if (!events.empty() && same_instant(te, events.back().t)) {
      events.back().to = to, events.back().touched = events.back().touched | touched;
      events.back().bounce = events.back().from == to && !touched.minus(to).empty();
    } else {
      events.push_back({te, k, from, to, from == to && !touched.minus(to).empty(), touched});
    }
    previous = k;
  }
  return events;
}

}  // namespace

std::vector<CandidateEvent> candidate_events(const ConstraintSet& K, const CandidateTrajectory& c, const Rows& r, double gap_tol, double vel_tol) {
  if (!c.mode.empty()) return events_from_columns(K, c, r, gap_tol, vel_tol);
  std::vector<CandidateEvent> events;
  std::size_t previous = 0;  // the row of the previous event (or the first row)
  for (std::size_t k = 1; k < c.size(); ++k) {
    const Mode from = r.set[k - 1], to = r.set[k];
    if (from == to) {
      // A bounce: a normal outside the set turns from approaching to separating near its surface.
      for (auto n : K.normals().minus(to).indices()) {
        const double va = idx(r.vel[k - 1], n), vb = idx(r.vel[k], n), ga = idx(r.gap[k - 1], n);
        if (va < -vel_tol && vb > vel_tol && ga + va * (c.t[k] - c.t[k - 1]) <= gap_tol) {
          events.push_back({c.t[k - 1] + std::max(0.0, ga) / -va, k, from, to, true, to.with(n)});
          previous = k;
          break;
        }
      }
      continue;
    }
    // The instant: a jump written as two rows at one t, if there is one since the previous event;
    // else where the rows read the change (crossing).
    std::optional<double> t;
    // (Not the jump right after the previous event's row when it leaves the set unchanged: that is the
    // previous event's own, read early — its row before the jump already showed the new set.)
    for (std::size_t i = previous + 1; i <= k && !t; ++i)
      if (c.t[i] == c.t[i - 1] && !(previous > 0 && i == previous + 1 && r.set[i] == r.set[previous])) t = c.t[i];
    if (!t) t = crossing(K, c, r, previous, k, gap_tol, vel_tol);
    const double te = t.value_or(c.t[k]);
    // A chain: at the previous event's instant.
    if (!events.empty() && same_instant(te, events.back().t) && !events.back().bounce) events.back().to = to, events.back().touched = events.back().touched | to;
    else events.push_back({te, k, from, to, false, to});
    previous = k;
  }
  return events;
}

std::vector<MatchedEvent> reference_events(const Simulation<double>& run) {
  std::vector<MatchedEvent> r;
  for (const auto& e : run.events) {
    if (!r.empty() && r.back().t_reference == e.t) {
      r.back().to = e.to;  // a chain at the same instant
      continue;
    }
    r.push_back({e.t, std::nullopt, e.from, e.to, to_string(e.cause), e.constraint, std::nullopt, false});
  }
  return r;  // an impact and a liftoff at one instant (a touch) is an event from a mode to itself
}

std::vector<CandidateEvent> align(std::vector<MatchedEvent>& ref, const std::vector<CandidateEvent>& cand, const std::vector<double>& t,
                                  double span, double tol) {
  const std::size_t m = ref.size(), n = cand.size();
  const double scale = span > 0 ? span : 1;
  std::vector<CandidateEvent> extra;
  if (m * n > 4'000'000) {  // too many for the table: match greedily in order
    std::size_t j = 0;
    for (std::size_t i = 0; i < m; ++i) {
      auto& e = ref[i];
      std::size_t k = j;
      while (k < n && !(cand[k].from == e.from && cand[k].to == e.to)) ++k;
      if (k == n) continue;
      for (; j < k; ++j) extra.push_back(cand[j]);
      e.t_candidate = cand[k].t, e.candidate = k, j = k + 1;
    }
    for (; j < n; ++j) extra.push_back(cand[j]);
    return extra;
  }
  // The rows around candidate event j, widened by tol (1 + |t|): the reference events between them are one
  // change to the candidate (a reference event a rounding before the candidate's row at its own instant too).
  const auto window = [&](std::size_t j) {
    const double lo = t[cand[j].row - 1], hi = t[cand[j].row];
    return std::pair{lo - tol * (1 + std::abs(lo)), hi + tol * (1 + std::abs(hi))};
  };
  // cost(i, j): the least cost of aligning ref[i..] with cand[j..]; take(i, j): its first step — 0: ref[i]
  // unmatched, −1: cand[j] unmatched, L ≥ 1: ref[i..i+L) matched to cand[j].
  std::vector<double> cost((m + 1) * (n + 1), 0);
  std::vector<std::ptrdiff_t> take((m + 1) * (n + 1), 0);
  const auto at = [&](std::size_t i, std::size_t j) { return i * (n + 1) + j; };
  for (std::size_t i = m + 1; i-- > 0;) {
    for (std::size_t j = n + 1; j-- > 0;) {
      if (i == m && j == n) continue;
      double best = std::numeric_limits<double>::infinity();
      std::ptrdiff_t step = 0;  // on a tie: a match, then ref[i] unmatched, then cand[j]
      if (i < m && j < n && ref[i].from == cand[j].from) {
        const auto [lo, hi] = window(j);
        double dts = 0;
        for (std::size_t L = 1; i + L <= m; ++L) {
          const MatchedEvent& last = ref[i + L - 1];
          if (L > 1 && !(last.t_reference >= lo && last.t_reference <= hi && ref[i].t_reference >= lo)) break;
          dts += std::abs(cand[j].t - last.t_reference) / scale;
          if (last.to == cand[j].to && dts + cost[at(i + L, j + 1)] < best) best = dts + cost[at(i + L, j + 1)], step = static_cast<std::ptrdiff_t>(L);
        }
      }
      if (i < m && 1 + cost[at(i + 1, j)] < best) best = 1 + cost[at(i + 1, j)], step = 0;
      if (j < n && 1 + cost[at(i, j + 1)] < best) best = 1 + cost[at(i, j + 1)], step = -1;
      cost[at(i, j)] = best, take[at(i, j)] = step;
    }
  }
  std::size_t i = 0, j = 0;
  while (i < m || j < n) {
    const std::ptrdiff_t step = take[at(i, j)];
    if (step > 0) {
      for (std::ptrdiff_t l = 0; l < step; ++l, ++i) ref[i].t_candidate = cand[j].t, ref[i].candidate = j, ref[i].unresolved = step > 1;
      ++j;
    } else if (step == 0) {
      ++i;
    } else {
      extra.push_back(cand[j++]);
    }
  }
  return extra;
}

}  // namespace rbhd::compare_detail
