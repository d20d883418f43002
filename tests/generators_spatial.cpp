// A random frictional point mass in 3-D (tests/generators.hpp, random_spatial_friction_system): the
// guard search is checked against the enumeration on these (tests/properties_guard.cpp).
#include "generators.hpp"

#include "rbhd/solve/linear.hpp"
#include "rbhd/solve/lp.hpp"

#include <string>

namespace rbhd::testing {

namespace {
using Q = rational;

Vec<Q> cross(const Vec<Q>& a, const Vec<Q>& b) {
  Vec<Q> c(3);
  c << a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0];
  return c;
}
}  // namespace

rc::Gen<RandomSystem> random_spatial_friction_system() {
  return rc::gen::exec([] {
    const int n = 3;
    Mat<Q> L = Mat<Q>::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      L(i, i) = *rc::gen::inRange(1, 3);
      for (int j = 0; j < i; ++j) L(i, j) = *rc::gen::inRange(-1, 2);
    }
    const Mat<Q> M = L * L.transpose();
    // Walls: three independent normals and one closing the simplex; with probability 1/2 a copy of
    // the first (the same row and offset: two corners of a box on one floor, dependent rows).
    std::vector<Vec<Q>> normals;
    std::vector<Q> offsets;
    for (int i = 0; i < n; ++i) {
      Vec<Q> c = Vec<Q>::Zero(n);
      c[i] = Q(*rc::gen::element(-2, -1, 1, 2));
      for (int j = i + 1; j < n; ++j) c[j] = Q(*rc::gen::inRange(-1, 2));
      normals.push_back(c);
    }
    normals.push_back(-Q(*rc::gen::inRange(1, 3)) * normals[0] - Q(*rc::gen::inRange(1, 3)) * normals[1] -
                      Q(*rc::gen::inRange(1, 3)) * normals[2]);
    for (int i = 0; i <= n; ++i) offsets.push_back(Q(*rc::gen::inRange(1, 3)));
    if (*rc::gen::inRange(0, 2) == 0) {
      normals.push_back(normals[0]);
      offsets.push_back(offsets[0]);
    }
    ConstraintSet K;
    std::vector<Vec<Q>> rows;
    std::vector<Q> d, mus;
    for (std::size_t w = 0; w < normals.size(); ++w) {
      const std::string name = "c" + std::to_string(w + 1);
      K.add_normal(name);
      rows.push_back(normals[w]);
      d.push_back(offsets[w]);
      mus.push_back(Q(0));
      if (*rc::gen::inRange(0, 4) == 0) continue;  // a frictionless wall
      // Two tangential rows spanning the plane ⊥ the normal (the pyramid of docs/conventions.md §2).
      Vec<Q> e = Vec<Q>::Zero(n);
      e[normals[w][0] == Q(0) ? 0 : 1] = Q(1);
      const Vec<Q> t1 = cross(normals[w], e), t2 = cross(normals[w], t1);
      const Q mu = *rc::gen::element(Q(0), Q(1, 3), Q(1, 2), Q(1), Q(2));
      for (int j = 0; j < 2; ++j) {
        K.add_tangential(name + (j == 0 ? "u" : "v"), name);
        rows.push_back(j == 0 ? t1 : t2);
        d.push_back(Q(0));
        mus.push_back(mu);
      }
    }
    const auto k = static_cast<Eigen::Index>(rows.size());
    Mat<Q> C(k, n);
    Vec<Q> dv(k), mu(k);
    for (Eigen::Index i = 0; i < k; ++i) {
      C.row(i) = rows[static_cast<std::size_t>(i)].transpose();
      dv[i] = d[static_cast<std::size_t>(i)];
      mu[i] = mus[static_cast<std::size_t>(i)];
    }
    const SlidingFriction sliding = *rc::gen::inRange(0, 4) == 0 ? SlidingFriction::none : SlidingFriction::coulomb;
    RandomSystem s;
    s.model.emplace(K, M, C, dv, mu, Vec<Q>(), sliding);
    // A face of at most two walls (and the copy), shrunk until realised, so the enumeration stays small.
    const auto normal_rows = K.normals().indices();
    Mode N;
    for (int pick = *rc::gen::inRange(0, 3); pick > 0; --pick)
      N = N.with(normal_rows[*rc::gen::inRange<std::size_t>(0, normal_rows.size())]);
    place_on_face(s, C, dv, N, true);  // no other wall touches (but a copy)
    return s;
  });
}

}  // namespace rbhd::testing
