#pragma once

#include <string>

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
  // The size of the terms that formed each row's right-hand side (b_i and the multiples of other rows'
  // subtracted from it): a residual is zero against this, in b's own units (docs/conventions.md §8).
  Vec<S> rhs_terms(m);
  for (Eigen::Index i = 0; i < m; ++i) rhs_terms[i] = abs_value(S(b[i]));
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
    std::swap(rhs_terms[row], rhs_terms[best]);
    const S p = T(row, j);
    T.row(row) /= p;
    rhs_terms[row] /= abs_value(p);
    for (Eigen::Index i = 0; i < m; ++i)
      if (i != row && T(i, j) != S(0)) {
        const S factor = T(i, j);
        T.row(i) -= factor * T.row(row);
        rhs_terms[i] += abs_value(factor) * rhs_terms[row];
        T(i, j) = S(0);
      }
    pivot_col.push_back(j);
    ++row;
  }
  AffineSolution<S> r;
  r.rank = row;
  r.consistent = true;
  r.particular = Vec<S>::Zero(n);
  for (Eigen::Index k = 0; k < row; ++k) r.particular[pivot_col[k]] = T(k, n);
  // A row left without a pivot is consistent iff its right-hand side is zero against the terms that
  // formed it and against what its entries, zero only to the tolerance of their columns, could carry
  // at the solution: Σ_j col_scale_j |x₀_j| (in b's units too).
  S carried(0);
  for (Eigen::Index j = 0; j < n; ++j) carried += col_scale[j] * abs_value(S(r.particular[j]));
  for (Eigen::Index i = row; i < m; ++i)
    if (!Tolerance<S>::is_zero(T(i, n), S(rhs_terms[i] + carried))) r.consistent = false;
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

template <class S> std::string spd_failure(const Mat<S>& M) {
  using std::to_string;
  const auto at = [](Eigen::Index i, Eigen::Index j) { return "M(" + to_string(i + 1) + "," + to_string(j + 1) + ")"; };
  if (M.rows() != M.cols()) return "not square: " + to_string(M.rows()) + " × " + to_string(M.cols());
  // Each test is relative to the diagonal scaling D = diag(M): D^{-1/2} M D^{-1/2} has a unit diagonal,
  // and a change of units (M → E M E, E diagonal and positive) leaves it as it is (docs/conventions.md §8).
  const S tol = Tolerance<S>::relative();
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < i; ++j) {
      const S d = M(i, j) - M(j, i);  // |d| ≤ tol·√(M_ii M_jj), squared: no sqrt
      if (d * d > tol * tol * abs_value(S(M(i, i) * M(j, j))))
        return "not symmetric: " + at(i, j) + " = " + rbhd::to_string<S>(M(i, j)) + " but " + at(j, i) + " = " + rbhd::to_string<S>(M(j, i));
    }
  // Symmetric elimination without pivoting: M is SPD iff every pivot is positive (Sylvester); pivot k
  // of D^{-1/2} M D^{-1/2} is pivot k of M divided by M(k,k) (a pivot ≤ M(k,k) ≤ 0 fails the test too).
  Mat<S> L = M;
  for (Eigen::Index k = 0; k < L.rows(); ++k) {
    if (!(L(k, k) > tol * M(k, k)))
      return "not positive definite: pivot " + to_string(k + 1) + " of its elimination (leading minor " + to_string(k + 1) +
             " / leading minor " + to_string(k) + ") is " + rbhd::to_string<S>(L(k, k));
    for (Eigen::Index i = k + 1; i < L.rows(); ++i) {
      const S factor = L(i, k) / L(k, k);
      for (Eigen::Index j = k; j < L.cols(); ++j) L(i, j) -= factor * L(k, j);
    }
  }
  return "";
}

template <class S> bool is_symmetric_positive_definite(const Mat<S>& M) { return spd_failure<S>(M).empty(); }

template <class S> Mat<S> spd_inverse(const Mat<S>& M) {
  RBHD_DEMAND(M.rows() == M.cols());
  const Eigen::Index n = M.rows();
  Mat<S> T(n, 2 * n);
  T.leftCols(n) = M;
  T.rightCols(n) = Mat<S>::Identity(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const S p = T(k, k);
    RBHD_THROW_UNLESS(p > S(0), "model_invalid", "mass matrix is not positive definite: pivot " << (k + 1) << " is " << to_string<S>(p));
    T.row(k) /= p;
    for (Eigen::Index i = 0; i < n; ++i)
      if (i != k && T(i, k) != S(0)) {
        const S f = T(i, k);
        T.row(i) -= f * T.row(k);
        T(i, k) = S(0);
      }
  }
  return T.rightCols(n);
}

template <class S> Mat<S> inverse_terms(const Mat<S>& Minv) {
  const Eigen::Index n = Minv.rows();
  Mat<S> T(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      if constexpr (ScalarTraits<S>::is_exact) {
        T(i, j) = abs_value(S(Minv(i, j)));
      } else {
        using std::sqrt;
        T(i, j) = std::max<S>(abs_value(S(Minv(i, j))), S(sqrt(S(abs_value(S(Minv(i, i))) * abs_value(S(Minv(j, j)))))));
      }
    }
  return T;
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
