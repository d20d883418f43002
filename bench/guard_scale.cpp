// Guard time against the number of touching rows (docs/performance.md §3–§4; issue 15 §4).
//
//   ./build/rbhd_guard_scale [--scalar double|rational|both] [--budget SECONDS] [--enumeration]
//                            [--achievable | --only-achievable]
//
// Scenes (polyhedral models built here, every state at a contact, mode I = {}):
//   fan k      a point (n = 2, M = 1) at the apex of k frictionless walls through the origin with
//              normals (j − (k−1)/2, k), j = 0…k−1; "impact": qd = (0, −1) into them (qd⁺ = 0, all k
//              walls in J); "rest": qd = 0 under the force (1/5, −1) (the point slides along the
//              last wall).
//   box c      a 3-D box, translation only (n = 3, M = 1), resting on c = 1…4 corners of a floor, each
//              a normal row (0, 0, 1) and two tangential rows (1, 0, 0), (0, 1, 0) with μ = 1/2, under
//              gravity (0, 0, −10); "rest": qd = 0; "impact": qd = (1/4, 0, −1) (it sticks: 1/4 < μ).
//   stack b    b = 2…4 square boxes (side 1, mass 1, inertia 1/6; n = 3b) stacked on a floor in 2-D,
//              rows at the configuration: two bottom corners per box, a normal and a tangential row
//              each (μ = 1/2), under gravity; "rest": qd = 0; "impact": the stack falls at speed 1.
// Each guard is timed once; fast ones are repeated to about 0.3 s and the mean is printed. Once a
// scene's guard exceeds the budget (default 30 s) its larger sizes are skipped and printed as "—".
// --enumeration times the reference enumeration (guard_by_enumeration) instead of the guard.
// --achievable also times modes (𝒥) and achievable (Γ̃), each after its enumeration
// (modes_by_enumeration, achievable_by_enumeration; not run beyond 24 normals), on the fans
// k = 2…12, the boxes on 1–4 corners and a valley of k = 8…32 walls (below; u = 0, the scenes'
// force); --only-achievable times those alone.
#include "rbhd/rbhd.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

namespace {

using namespace rbhd;
using Q = rational;

struct Scene {
  std::string name;
  int size;
  PolyhedralModel<Q> model;
  State<Q> x;
};

Scene fan(int k, bool impact) {
  ConstraintSet K;
  Mat<Q> C(k, 2);
  for (int j = 0; j < k; ++j) {
    K.add_normal("w" + std::to_string(j));
    C(j, 0) = Q(2 * j - (k - 1), 2);
    C(j, 1) = Q(k);
  }
  const Vec<Q> force = impact ? Vec<Q>(Vec<Q>::Zero(2)) : Vec<Q>((Vec<Q>(2) << Q(1, 5), Q(-1)).finished());
  PolyhedralModel<Q> m(K, Mat<Q>::Identity(2, 2), C, Vec<Q>::Zero(k), {}, force);
  const Vec<Q> qd = impact ? Vec<Q>((Vec<Q>(2) << Q(0), Q(-1)).finished()) : Vec<Q>(Vec<Q>::Zero(2));
  return {impact ? "fan impact" : "fan rest", k, m, State<Q>{Vec<Q>::Zero(2), qd}};
}

Scene box(int corners, bool impact) {
  ConstraintSet K;
  const int rows = 3 * corners;
  Mat<Q> C = Mat<Q>::Zero(rows, 3);
  Vec<Q> mu = Vec<Q>::Zero(rows);
  for (int c = 0; c < corners; ++c) {
    const std::string n = "c" + std::to_string(c + 1);
    K.add_normal(n);
    K.add_tangential(n + "x", n);
    K.add_tangential(n + "y", n);
    C(3 * c, 2) = Q(1);
    C(3 * c + 1, 0) = Q(1);
    C(3 * c + 2, 1) = Q(1);
    mu[3 * c + 1] = mu[3 * c + 2] = Q(1, 2);
  }
  const Vec<Q> gravity = (Vec<Q>(3) << Q(0), Q(0), Q(-10)).finished();
  PolyhedralModel<Q> m(K, Mat<Q>::Identity(3, 3), C, Vec<Q>::Zero(rows), mu, gravity);
  const Vec<Q> qd = impact ? Vec<Q>((Vec<Q>(3) << Q(1, 4), Q(0), Q(-1)).finished()) : Vec<Q>(Vec<Q>::Zero(3));
  return {impact ? "box impact" : "box rest", corners, m, State<Q>{Vec<Q>::Zero(3), qd}};
}

/// A point (n = 2, M = 1) above k walls tangent to the parabola y = x²/2 at the slopes
/// s_j = j − (k−1)/2: a_j(q) = y − s_j x + s_j²/2, under the force (0, −1). Only ∅, each wall and each
/// pair of neighbours touch at once (2k normal sets of 2^k).
Scene valley(int k, bool) {
  ConstraintSet K;
  Mat<Q> C(k, 2);
  Vec<Q> d(k);
  for (int j = 0; j < k; ++j) {
    K.add_normal("w" + std::to_string(j));
    const Q s(2 * j - (k - 1), 2);
    C(j, 0) = -s;
    C(j, 1) = Q(1);
    d[j] = s * s / 2;
  }
  PolyhedralModel<Q> m(K, Mat<Q>::Identity(2, 2), C, d, {}, (Vec<Q>(2) << Q(0), Q(-1)).finished());
  return {"valley rest", k, m, State<Q>{Vec<Q>::Zero(2), Vec<Q>::Zero(2)}};
}

/// Box b has coordinates (x_b, y_b, θ_b); a bottom corner at (±1/2, −1/2) from its centre touches the
/// top of box b − 1 (or the floor for b = 0) at (±1/2, +1/2) from that one's centre. At θ = 0 the
/// normal row is v_y + r_x ω of the upper point less the lower's, the tangential v_x − r_y ω.
Scene stack(int boxes, bool impact) {
  ConstraintSet K;
  const int n = 3 * boxes, rows = 4 * boxes;
  Mat<Q> C = Mat<Q>::Zero(rows, n), M = Mat<Q>::Zero(n, n);
  Vec<Q> mu = Vec<Q>::Zero(rows), gravity = Vec<Q>::Zero(n);
  int r = 0;
  for (int b = 0; b < boxes; ++b) {
    M(3 * b, 3 * b) = M(3 * b + 1, 3 * b + 1) = Q(1);
    M(3 * b + 2, 3 * b + 2) = Q(1, 6);
    gravity[3 * b + 1] = Q(-10);
    for (int side : {-1, 1}) {
      const std::string name = "b" + std::to_string(b + 1) + (side < 0 ? "L" : "R");
      K.add_normal(name);
      K.add_tangential(name + "t", name);
      const Q rx(side, 2);
      C(r, 3 * b + 1) = Q(1);
      C(r, 3 * b + 2) = rx;
      C(r + 1, 3 * b) = Q(1);
      C(r + 1, 3 * b + 2) = Q(1, 2);  // −r_y with r_y = −1/2
      if (b > 0) {
        C(r, 3 * (b - 1) + 1) = Q(-1);
        C(r, 3 * (b - 1) + 2) = -rx;
        C(r + 1, 3 * (b - 1)) = Q(-1);
        C(r + 1, 3 * (b - 1) + 2) = Q(1, 2);  // +r_y' with r_y' = +1/2
      }
      mu[r + 1] = Q(1, 2);
      r += 2;
    }
  }
  PolyhedralModel<Q> m(K, M, C, Vec<Q>::Zero(rows), mu, gravity);
  Vec<Q> qd = Vec<Q>::Zero(n);
  if (impact)
    for (int b = 0; b < boxes; ++b) qd[3 * b + 1] = Q(-1);
  return {impact ? "stack impact" : "stack rest", boxes, m, State<Q>{Vec<Q>::Zero(n), qd}};
}

/// Mean seconds per call of f: one call, then repeats up to about 0.3 s.
double seconds(const std::function<void()>& f) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  f();
  const double first = std::chrono::duration<double>(clock::now() - t0).count();
  if (first > 0.1) return first;
  const int reps = std::min(1000, static_cast<int>(0.3 / std::max(first, 1e-6)));
  const auto t1 = clock::now();
  for (int i = 0; i < reps; ++i) f();
  return std::chrono::duration<double>(clock::now() - t1).count() / std::max(reps, 1);
}

std::string ms(double s) {
  char buf[32];
  if (s < 1) std::snprintf(buf, sizeof buf, "%.3g ms", 1000 * s);
  else std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

struct Options {
  bool rational = true, floating = true, enumeration = false, achievable = false, only_achievable = false;
  double budget = 30;
};

template <class S> std::string time_guard(const Scene& sc, const Options& o, std::size_t& admissible) {
  const auto m = sc.model.template cast<S>();
  const Snapshot<S> x = snapshot(m, State<S>{vec_cast<S>(sc.x.q), vec_cast<S>(sc.x.qd)});
  const double t = seconds([&] {
    const auto g = o.enumeration ? guard_by_enumeration(x, Mode()) : guard(x, Mode());
    admissible = g.admissible.size();
  });
  return ms(t) + (t > o.budget ? "!" : "");
}

void guards(const Options& o) {
  std::printf("%-13s %4s %5s %8s %12s %12s\n", "scene", "size", "rows", "answers", "double", "rational");
  const std::vector<std::pair<std::function<Scene(int, bool)>, std::vector<int>>> families{
      {fan, {4, 8, 12, 14, 16, 20, 30, 64}}, {box, {1, 2, 3, 4}}, {stack, {2, 3, 4}}};
  for (const auto& [make, sizes] : families)
    for (bool impact : {true, false}) {
      bool skip_d = false, skip_q = false;
      for (int size : sizes) {
        const Scene sc = make(size, impact);
        std::size_t answers = 0;
        std::string td = "—", tq = "—";
        if (o.floating && !skip_d) skip_d = (td = time_guard<double>(sc, o, answers)).back() == '!';
        if (o.rational && !skip_q) skip_q = (tq = time_guard<Q>(sc, o, answers)).back() == '!';
        const std::string count = td == "—" && tq == "—" ? "—" : std::to_string(answers);
        std::printf("%-13s %4d %5zu %8s %12s %12s\n", sc.name.c_str(), size, sc.model.constraints().size(), count.c_str(),
                    td.c_str(), tq.c_str());
        std::fflush(stdout);
      }
    }
}

/// 𝒥 and Γ̃ of one scene in S by the enumerations (`before`) or as they run: the count and time of
/// each, "—" once a smaller size exceeded the budget.
struct Timed {
  std::size_t count = 0;
  std::string time = "—";
};
template <class S> std::pair<Timed, Timed> time_achievable(const Scene& sc, const Options& o, bool before, bool& skip_m, bool& skip_a) {
  const auto m = sc.model.template cast<S>();
  Timed tm, ta;
  if (before && sc.model.constraints().normals().size() > 24) {  // 2^k normal sets: minutes
    tm.time = ta.time = "not run";
    return {tm, ta};
  }
  if (!skip_m) {
    const double t = seconds([&] { tm.count = (before ? modes_by_enumeration(m) : modes(m)).modes.size(); });
    tm.time = ms(t) + (t > o.budget ? "!" : "");
    skip_m = t > o.budget;
  }
  if (!skip_a) {
    const Input<S> in{S(0), Vec<S>()};
    const double t = seconds([&] { ta.count = (before ? achievable_by_enumeration(m, in) : achievable(m, in)).transitions.size(); });
    ta.time = ms(t) + (t > o.budget ? "!" : "");
    skip_a = t > o.budget;
  }
  return {tm, ta};
}

/// 𝒥 and Γ̃ (the same subset enumeration appears there): the number of modes and of pairs, and the
/// time of the enumeration (before) and of modes / achievable (after), timed one after the other.
void achievables(const Options& o) {
  std::printf("\n%-7s %4s %5s %10s %10s %10s %10s %6s %10s %10s %10s %10s\n", "scene", "size", "modes", "d before", "d after",
              "q before", "q after", "Γ̃", "d before", "d after", "q before", "q after");
  const std::vector<std::pair<std::function<Scene(int, bool)>, std::vector<int>>> families{{fan, {2, 4, 6, 8, 10, 12}}, {box, {1, 2, 3, 4}}, {valley, {8, 16, 24, 32}}};
  for (const auto& [make, sizes] : families) {
    // [scalar][before][modes, Γ̃]: skipped once over the budget (or not asked for)
    bool skip[2][2][2] = {{{!o.floating, !o.floating}, {!o.floating, !o.floating}}, {{!o.rational, !o.rational}, {!o.rational, !o.rational}}};
    for (int size : sizes) {
      const Scene sc = make(size, false);
      Timed t[2][2][2];
      for (int before : {1, 0}) {
        std::tie(t[0][before][0], t[0][before][1]) = time_achievable<double>(sc, o, before, skip[0][before][0], skip[0][before][1]);
        std::tie(t[1][before][0], t[1][before][1]) = time_achievable<Q>(sc, o, before, skip[1][before][0], skip[1][before][1]);
      }
      std::size_t nm = 0, na = 0;
      for (const auto& a : t)
        for (const auto& b : a) nm = std::max(nm, b[0].count), na = std::max(na, b[1].count);
      const std::string name = sc.name.substr(0, sc.name.find(' '));
      std::printf("%-7s %4d %5zu %10s %10s %10s %10s %6zu %10s %10s %10s %10s\n", name.c_str(), size, nm, t[0][1][0].time.c_str(),
                  t[0][0][0].time.c_str(), t[1][1][0].time.c_str(), t[1][0][0].time.c_str(), na, t[0][1][1].time.c_str(),
                  t[0][0][1].time.c_str(), t[1][1][1].time.c_str(), t[1][0][1].time.c_str());
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scalar" && i + 1 < argc) {
      const std::string s = argv[++i];
      o.rational = s != "double";
      o.floating = s != "rational";
    } else if (a == "--budget" && i + 1 < argc) {
      o.budget = std::stod(argv[++i]);
    } else if (a == "--enumeration") {
      o.enumeration = true;
    } else if (a == "--achievable") {
      o.achievable = true;
    } else if (a == "--only-achievable") {
      o.achievable = o.only_achievable = true;
    } else {
      std::fprintf(stderr, "usage: %s [--scalar double|rational|both] [--budget SECONDS] [--enumeration] [--achievable] [--only-achievable]\n", argv[0]);
      return 2;
    }
  }
  if (!o.only_achievable) guards(o);
  if (o.achievable) achievables(o);
  return 0;
}
