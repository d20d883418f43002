#include "generators.hpp"

#include "rbhd/solve/linear.hpp"
#include "rbhd/solve/lp.hpp"

#include <ostream>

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
  os << "M =\n" << m.mass(s.x.q) << "\nrows =\n" << m.gap_matrix() << "\noffsets = " << m.gap_offsets().transpose()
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

rc::Gen<std::optional<RandomSystem>> with_velocity(rc::Gen<RandomSystem> g, Velocity v) {
  return rc::gen::map(std::move(g), [v](RandomSystem s) -> std::optional<RandomSystem> {
    if (v == Velocity::any) return s;
    const auto x = snapshot(s.m(), s.x);
    const bool hits = impact(x);
    if (v == Velocity::resting) {
      if (hits) {
        s.x.qd = -s.x.qd;
        if (impact(snapshot(s.m(), s.x))) s.x.qd.setZero();
      }
      return s;
    }
    if (hits) return s;
    s.x.qd = -s.x.qd;
    if (impact(snapshot(s.m(), s.x))) return s;
    return std::nullopt;
  });
}

rc::Gen<Mode> touching_mode(const RandomSystem& s) {
  const Mode T = touching(snapshot(s.m(), s.x));
  return rc::gen::map(rc::gen::inRange<std::uint64_t>(0, std::uint64_t{1} << s.m().constraints().size()),
                      [T](std::uint64_t b) { return T & Mode(b); });
}

}  // namespace rbhd::testing
