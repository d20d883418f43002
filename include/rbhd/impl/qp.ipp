#pragma once

#include "rbhd/solve/linear.hpp"
#include "rbhd/solve/lp.hpp"
#include "rbhd/solve/qp.hpp"

#include <algorithm>
#include <vector>

namespace rbhd {

template <class S>
std::optional<Projection<S>> project_onto_polyhedron(const Mat<S>& M, const Vec<S>& c, const Mat<S>& B, const Vec<S>& d) {
  const Eigen::Index n = M.rows(), m = B.rows();
  LinearSystem<S> start(n);  // a feasible point
  for (Eigen::Index r = 0; r < m; ++r) start.at_least(B.row(r).transpose(), -d[r]);
  const auto w = start.solve();
  if (!w) return std::nullopt;
  Vec<S> v = w->x;
  S scale = max_abs<S>(M) * (S(1) + max_abs<S>(Mat<S>(c)) + max_abs<S>(Mat<S>(v)));
  if (m > 0) scale = std::max<S>(scale, max_abs<S>(B) * (S(1) + max_abs<S>(Mat<S>(v))) + max_abs<S>(Mat<S>(d)));
  const S tol = Tolerance<S>::absolute(scale);
  std::vector<Eigen::Index> W;  // working set: linearly independent rows active at v
  const Eigen::Index cap = 50 + 10 * (n + m);
  for (Eigen::Index it = 0; it < cap; ++it) {
    // The step p with B_W p = 0 minimising ½|v + p − c|²_M, and its multipliers:
    //   M p − B_Wᵀ μ = M (c − v),  B_W p = 0.
    const auto k = static_cast<Eigen::Index>(W.size());
    Mat<S> K = Mat<S>::Zero(n + k, n + k);
    Vec<S> rhs = Vec<S>::Zero(n + k);
    K.topLeftCorner(n, n) = M;
    for (Eigen::Index i = 0; i < k; ++i) {
      K.block(0, n + i, n, 1) = -B.row(W[static_cast<std::size_t>(i)]).transpose();
      K.block(n + i, 0, 1, n) = B.row(W[static_cast<std::size_t>(i)]);
    }
    rhs.head(n) = M * (c - v);
    const AffineSolution<S> step = solve_affine<S>(K, rhs);
    if (!step.unique()) return std::nullopt;  // W dependent: cannot happen in exact arithmetic
    const Vec<S> p = step.particular.head(n);
    bool zero = true;
    for (Eigen::Index j = 0; j < n; ++j) zero = zero && Tolerance<S>::is_zero(p[j], scale);
    if (zero) {
      Eigen::Index drop = -1;
      for (Eigen::Index i = 0; i < k; ++i)
        if (step.particular[n + i] < -tol && (drop < 0 || step.particular[n + i] < step.particular[n + drop])) drop = i;
      if (drop < 0) {
        Projection<S> r{v, Vec<S>::Zero(m)};
        for (Eigen::Index i = 0; i < k; ++i) r.mu[W[static_cast<std::size_t>(i)]] = std::max<S>(S(0), step.particular[n + i]);
        return r;
      }
      W.erase(W.begin() + drop);
      continue;
    }
    // The longest fraction α ≤ 1 of p that stays feasible; the first row to block it joins W.
    S alpha(1);
    Eigen::Index block = -1;
    for (Eigen::Index r = 0; r < m; ++r) {
      if (std::find(W.begin(), W.end(), r) != W.end()) continue;
      const S bp = B.row(r).dot(p);
      if (!(bp < -tol)) continue;
      const S ratio = std::max<S>(S(0), S((d[r] - B.row(r).dot(v)) / bp));
      if (ratio < alpha) {
        alpha = ratio;
        block = r;
      }
    }
    v += alpha * p;
    if (block >= 0) W.push_back(block);
  }
  return std::nullopt;
}

}  // namespace rbhd
