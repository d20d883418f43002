#include "generators.hpp"

#include "rbhd/solve/linear.hpp"
#include "rbhd/solve/lp.hpp"

#include <ostream>
#include <string>

namespace rbhd::testing {

namespace {

using Q = rational;

rc::Gen<Q> small_rational(int lo, int hi, int max_den = 3) {
  return rc::gen::map(rc::gen::pair(rc::gen::inRange(lo, hi + 1), rc::gen::inRange(1, max_den + 1)),
                      [](std::pair<int, int> p) { return Q(p.first, p.second); });
}

Vec<Q> draw_vec(Eigen::Index n, int lo, int hi) {
  Vec<Q> v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = *small_rational(lo, hi);
  return v;
}

/// A point where exactly the walls of N (at least) touch, or nothing.
std::optional<Vec<Q>> face_point(const Mat<Q>& C, const Vec<Q>& d, Mode N) {
  LinearSystem<Q> lp(C.cols());
  for (Eigen::Index k = 0; k < C.rows(); ++k) {
    if (N.contains(static_cast<std::size_t>(k))) lp.equal(C.row(k).transpose(), d[k]);
    else lp.at_least(C.row(k).transpose(), d[k]);
  }
  if (auto w = lp.solve()) return w->x;
  return std::nullopt;
}

}  // namespace

std::ostream& operator<<(std::ostream& os, const RandomSystem& s) {
  const auto& m = s.m();
  os << "constraints:";
  for (std::size_t i = 0; i < m.constraints().size(); ++i)
    os << " " << m.constraints()[i].name << (m.constraints().is_normal(i) ? "" : "(μ=" + to_string(m.friction(i)) + ")");
  os << "\nM =\n" << m.mass(s.x.q) << "\nrows =\n" << m.gap_matrix() << "\noffsets = " << m.gap_offsets().transpose()
     << "\nI = " << m.constraints().label(s.I) << "\nq = " << s.x.q.transpose() << "\nqd = " << s.x.qd.transpose()
     << "\nu = " << s.u.transpose() << "\n";
  return os;
}

rc::Gen<RandomSystem> random_system(int max_extra, bool redundant, int max_n) {
  return rc::gen::exec([max_extra, redundant, max_n] {
    const int n = *rc::gen::inRange(redundant ? 2 : 1, max_n + 1);  // two walls meet in a face only for n ≥ 2
    Mat<Q> L = Mat<Q>::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      L(i, i) = *rc::gen::inRange(1, 4);
      for (int j = 0; j < i; ++j) L(i, j) = *rc::gen::inRange(-2, 3);
    }
    const Mat<Q> M = L * L.transpose();
    const int extra = redundant ? 0 : *rc::gen::inRange(0, max_extra + 1);
    const int k = n + 1 + extra;
    Mat<Q> C(k + (redundant ? 1 : 0), n);
    Vec<Q> d(C.rows());
    // Independent first n normals: a triangular matrix with non-zero diagonal, rows permuted by index.
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) C(i, j) = j == i ? Q(*rc::gen::element(-2, -1, 1, 2)) : (j > i ? Q(*rc::gen::inRange(-2, 3)) : Q(0));
    C.row(n).setZero();
    for (int i = 0; i < n; ++i) C.row(n) -= Q(*rc::gen::inRange(1, 4)) * C.row(i);
    for (int e = 0; e < extra; ++e) {
      Vec<Q> c = draw_vec(n, -2, 2);
      if (c.isZero()) c[0] = Q(1);
      C.row(n + 1 + e) = c.transpose();
    }
    for (int i = 0; i < k; ++i) d[i] = *small_rational(1, 3, 2);
    // A face: the first few walls of a random subset, shrunk until it is realised. With `redundant`,
    // two walls of the simplex, which always meet in a face (any n of its n + 1 facets do).
    Mode N(*rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << k));
    if (redundant) {
      const auto i = *rc::gen::inRange<std::size_t>(0, static_cast<std::size_t>(n + 1));
      const auto j = (i + *rc::gen::inRange<std::size_t>(1, static_cast<std::size_t>(n + 1))) % static_cast<std::size_t>(n + 1);
      N = Mode::of({i, j});
    }
    std::optional<Vec<Q>> q;
    while (!(q = face_point(C.topRows(k), d.head(k), N))) N = N.without(N.indices().back());
    ConstraintSet K;
    for (int i = 0; i < C.rows(); ++i) K.add_normal("c" + std::to_string(i + 1));
    if (redundant) {  // a wall through the face a_i = a_j = 0 at q
      std::vector<std::size_t> t;
      for (int i = 0; i < k; ++i)
        if (C.row(i).dot(*q) + d[i] == 0) t.push_back(static_cast<std::size_t>(i));
      RBHD_DEMAND(t.size() >= 2u);
      const std::size_t i = t[*rc::gen::inRange<std::size_t>(0, t.size())], j = t[(i == t[0]) ? 1 : 0];
      C.row(k) = C.row(static_cast<Eigen::Index>(i)) + C.row(static_cast<Eigen::Index>(j));
      d[k] = d[static_cast<Eigen::Index>(i)] + d[static_cast<Eigen::Index>(j)];
    }
    RandomSystem s;
    s.model.emplace(K, M, C, d);
    // I: a random subset of the walls touching at q (all are normals, so α-closed).
    Mode T;
    for (Eigen::Index i = 0; i < C.rows(); ++i)
      if (C.row(i).dot(*q) + d[i] == 0) T = T.with(static_cast<std::size_t>(i));
    s.I = T & Mode(*rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << C.rows()));
    if (redundant && *rc::gen::inRange(0, 2) == 0) s.I = T;  // often the redundant mode itself
    // qd: a random vector of ker A_I.
    Mat<Q> AI(s.I.size(), n);
    Eigen::Index r = 0;
    for (auto i : s.I.indices()) AI.row(r++) = C.row(static_cast<Eigen::Index>(i));
    const Mat<Q> Z = solve_affine<Q>(AI, Vec<Q>::Zero(AI.rows())).nullspace;
    s.x = {*q, Z * draw_vec(Z.cols(), -3, 3)};
    s.u = draw_vec(n, -3, 3);
    return s;
  });
}

rc::Gen<RandomSystem> random_friction_system(int max_extra) {
  return rc::gen::exec([max_extra] {
    const int n = 2;
    Mat<Q> L = Mat<Q>::Zero(n, n);
    L(0, 0) = *rc::gen::inRange(1, 4);
    L(1, 1) = *rc::gen::inRange(1, 4);
    L(1, 0) = *rc::gen::inRange(-2, 3);
    const Mat<Q> M = L * L.transpose();
    // Walls: two independent normals, a third closing the triangle, up to two more.
    std::vector<Vec<Q>> normals;
    Vec<Q> c0(2), c1(2);
    c0 << Q(*rc::gen::element(-2, -1, 1, 2)), Q(*rc::gen::inRange(-2, 3));
    c1 << Q(0), Q(*rc::gen::element(-2, -1, 1, 2));
    normals = {c0, c1, Vec<Q>(-Q(*rc::gen::inRange(1, 4)) * c0 - Q(*rc::gen::inRange(1, 4)) * c1)};
    for (int e = *rc::gen::inRange(0, max_extra + 1); e > 0; --e) {
      Vec<Q> c = draw_vec(2, -2, 2);
      if (c.isZero()) c[1] = Q(1);
      normals.push_back(c);
    }
    ConstraintSet K;
    std::vector<Vec<Q>> rows;
    std::vector<Q> offsets, mus;
    for (std::size_t w = 0; w < normals.size(); ++w) {
      const std::string name = "c" + std::to_string(w + 1);
      K.add_normal(name);
      rows.push_back(normals[w]);
      offsets.push_back(*small_rational(1, 3, 2));
      mus.push_back(Q(0));
      if (*rc::gen::inRange(0, 4) == 0) continue;  // a frictionless wall
      K.add_tangential(name + "t", name);
      Vec<Q> t(2);
      t << -normals[w][1], normals[w][0];
      rows.push_back(t);
      offsets.push_back(Q(0));
      mus.push_back(*rc::gen::element(Q(0), Q(1, 3), Q(1, 2), Q(1), Q(2)));
    }
    const auto k = static_cast<Eigen::Index>(rows.size());
    Mat<Q> C(k, n);
    Vec<Q> d(k), mu(k);
    for (Eigen::Index i = 0; i < k; ++i) {
      C.row(i) = rows[static_cast<std::size_t>(i)].transpose();
      d[i] = offsets[static_cast<std::size_t>(i)];
      mu[i] = mus[static_cast<std::size_t>(i)];
    }
    RandomSystem s;
    s.model.emplace(K, M, C, d, mu);
    // A face: a random set of walls, shrunk until realised (normals only; tangential rows carry no gap).
    place_on_face(s, C, d, K.normals() & Mode(*rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << k)), false);
    return s;
  });
}

void place_on_face(RandomSystem& s, const Mat<Q>& C, const Vec<Q>& d, Mode N, bool strict) {
  const ConstraintSet& K = s.m().constraints();
  const Eigen::Index n = C.cols();
  const auto k = static_cast<Eigen::Index>(K.size());
  std::optional<Vec<Q>> q;
  for (;;) {
    LinearSystem<Q> lp(n);
    for (auto i : K.normals().indices()) {
      const auto ii = static_cast<Eigen::Index>(i);
      if (N.contains(i)) lp.equal(C.row(ii).transpose(), d[ii]);
      else if (strict) lp.greater(C.row(ii).transpose(), d[ii]);
      else lp.at_least(C.row(ii).transpose(), d[ii]);
    }
    if (auto w = lp.solve()) {
      q = w->x;
      break;
    }
    N = N.without(N.indices().back());
  }
  const Mode T = touching(snapshot(s.m(), State<Q>{*q, Vec<Q>::Zero(n)}));
  s.I = T & Mode(*rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << k));
  s.I = s.I | (K.over_normals(s.I).minus(s.I) & Mode(*rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << k)));
  Mat<Q> AI(s.I.size(), n);
  Eigen::Index r = 0;
  for (auto i : s.I.indices()) AI.row(r++) = C.row(static_cast<Eigen::Index>(i));
  const Mat<Q> Z = solve_affine<Q>(AI, Vec<Q>::Zero(AI.rows())).nullspace;
  s.x = {*q, Z * draw_vec(Z.cols(), -3, 3)};
  if (*rc::gen::inRange(0, 4) == 0) s.x.qd.setZero();
  s.u = draw_vec(n, -3, 3);
}

rc::Gen<std::optional<RandomSystem>> with_velocity(rc::Gen<RandomSystem> g, Velocity v) {
  return rc::gen::exec([g, v]() -> std::optional<RandomSystem> {
    RandomSystem s = *g;
    if (v == Velocity::any) return s;
    const ConstraintSet& K = s.m().constraints();
    const Mode T = touching(snapshot(s.m(), s.x));
    if (v == Velocity::resting) {
      if (impact(snapshot(s.m(), s.x))) {
        s.x.qd = -s.x.qd;
        if (impact(snapshot(s.m(), s.x))) s.x.qd.setZero();
      }
      return s;
    }
    // Impact: leave a touching normal k out of I (with its tangential rows) and approach it along
    // ker A_I: qd = Z z with z = −(A_k Z)ᵀ plus a random part too small to undo A_k qd < 0.
    Mode outside = T.minus(s.I);
    if (outside.empty()) {
      const auto t = T.indices();
      if (t.empty()) return std::nullopt;
      const std::size_t k = t[*rc::gen::inRange<std::size_t>(0, t.size())];
      s.I = s.I.minus(K.over_normals(Mode::of({k})));
      outside = Mode::of({k});
    }
    const auto candidates = outside.indices();
    const std::size_t k = candidates[*rc::gen::inRange<std::size_t>(0, candidates.size())];
    const auto x = snapshot(s.m(), s.x);
    Mat<Q> AI(s.I.size(), x.n());
    Eigen::Index r = 0;
    for (auto i : s.I.indices()) AI.row(r++) = x.A.row(static_cast<Eigen::Index>(i));
    const Mat<Q> Z = solve_affine<Q>(AI, Vec<Q>::Zero(AI.rows())).nullspace;
    const Vec<Q> grad = (x.A.row(static_cast<Eigen::Index>(k)) * Z).transpose();
    if (grad.isZero()) return std::nullopt;  // k's row lies in the span of A_I: no approach possible
    Vec<Q> z = -grad * Q(4);
    const Vec<Q> wiggle = draw_vec(Z.cols(), -1, 1);
    if (grad.dot(wiggle) < grad.dot(grad)) z += wiggle;  // keeps A_k qd = grad·z < 0
    s.x.qd = Z * z;
    return s;
  });
}

rc::Gen<Mode> touching_mode(const RandomSystem& s) {
  const Mode T = touching(snapshot(s.m(), s.x));
  return rc::gen::map(rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << s.m().constraints().size()),
                      [T](std::uint64_t b) { return T & Mode(b); });
}

}  // namespace rbhd::testing
