#pragma once

#include "rbhd/core/error.hpp"
#include "rbhd/solve/linear.hpp"

#include <algorithm>
#include <vector>

namespace rbhd {

template <class S> AffineSolution<S> solve_affine(const Mat<S>& A, const Vec<S>& b) {
  RBHD_DEMAND(A.rows() == b.size());
  const Eigen::Index m = A.rows(), n = A.cols();
  Mat<S> T(m, n + 1);
  T.leftCols(n) = A;
  T.col(n) = b;
  // Zero threshold per column, from the original entries (scale-invariant per unknown).
  std::vector<S> col_scale(n + 1, S(0));
  for (Eigen::Index j = 0; j <= n; ++j)
    for (Eigen::Index i = 0; i < m; ++i) {
      S a = abs_value(S(T(i, j)));
      if (a > col_scale[j]) col_scale[j] = a;
    }
  std::vector<Eigen::Index> pivot_col;  // pivot column of each pivot row, increasing
  pivot_col.reserve(static_cast<std::size_t>(std::min(m, n)));
  Eigen::Index row = 0;
  for (Eigen::Index j = 0; j < n && row < m; ++j) {
    Eigen::Index best = -1;
    S best_abs(0);
    for (Eigen::Index i = row; i < m; ++i) {
      S a = abs_value(S(T(i, j)));
      if (!Tolerance<S>::is_zero(a, col_scale[j]) && a > best_abs) {
        best = i;
        best_abs = a;
      }
    }
    if (best < 0) {
      for (Eigen::Index i = row; i < m; ++i) T(i, j) = S(0);  // below tolerance: exactly zero
      continue;
    }
    T.row(row).swap(T.row(best));
    const S p = T(row, j);
    T.row(row) /= p;
    for (Eigen::Index i = 0; i < m; ++i)
      if (i != row && T(i, j) != S(0)) {
        const S factor = T(i, j);
        T.row(i) -= factor * T.row(row);
        T(i, j) = S(0);
      }
    pivot_col.push_back(j);
    ++row;
  }
  AffineSolution<S> r;
  r.rank = row;
  r.consistent = true;
  S rhs_scale = col_scale[n];
  for (Eigen::Index j = 0; j < n; ++j) rhs_scale = rhs_scale > col_scale[j] ? rhs_scale : col_scale[j];
  for (Eigen::Index i = row; i < m; ++i)
    if (!Tolerance<S>::is_zero(T(i, n), rhs_scale)) r.consistent = false;
  r.particular = Vec<S>::Zero(n);
  for (Eigen::Index k = 0; k < row; ++k) r.particular[pivot_col[k]] = T(k, n);
  r.nullspace = Mat<S>::Zero(n, n - row);
  Eigen::Index f = 0;
  std::size_t next_pivot = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (next_pivot < pivot_col.size() && pivot_col[next_pivot] == j) {
      ++next_pivot;
      continue;
    }
    r.nullspace(j, f) = S(1);
    for (Eigen::Index k = 0; k < row; ++k) r.nullspace(pivot_col[k], f) = -T(k, j);
    ++f;
  }
  return r;
}

template <class S> bool is_symmetric_positive_definite(const Mat<S>& M) {
  if (M.rows() != M.cols()) return false;
  const S scale = max_abs(M);
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < i; ++j)
      if (!Tolerance<S>::is_zero(S(M(i, j) - M(j, i)), scale)) return false;
  Mat<S> L = M;
  for (Eigen::Index k = 0; k < L.rows(); ++k) {
    if (!(L(k, k) > Tolerance<S>::absolute(scale))) return false;
    for (Eigen::Index i = k + 1; i < L.rows(); ++i) {
      const S factor = L(i, k) / L(k, k);
      for (Eigen::Index j = k; j < L.cols(); ++j) L(i, j) -= factor * L(k, j);
    }
  }
  return true;
}

template <class S> Mat<S> inverse(const Mat<S>& M) {
  RBHD_DEMAND(M.rows() == M.cols());
  const Eigen::Index n = M.rows();
  Mat<S> X(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Vec<S> e = Vec<S>::Zero(n);
    e[j] = S(1);
    auto s = solve_affine<S>(M, e);
    RBHD_THROW_UNLESS(s.unique(), "singular_constraints", "matrix is singular, cannot invert");
    X.col(j) = s.particular;
  }
  return X;
}

}  // namespace rbhd
