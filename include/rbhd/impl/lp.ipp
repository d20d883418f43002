#pragma once

#include "rbhd/core/error.hpp"
#include "rbhd/solve/conditioning.hpp"
#include "rbhd/solve/lp.hpp"

namespace rbhd {

template <class S> void LinearSystem<S>::add(Row kind, const Vec<S>& a, const S& c, const S& scale) {
  RBHD_DEMAND(a.size() == n_);
  rows_.push_back({kind, a, c, scale});
}

template <class S> std::optional<Vec<S>> LinearSystem<S>::farkas() const {
  if (solve()) return std::nullopt;
  const auto m = static_cast<Eigen::Index>(rows_.size());
  Vec<S> c(m), strict = Vec<S>::Zero(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    c[i] = rows_[static_cast<std::size_t>(i)].c;
    if (rows_[static_cast<std::size_t>(i)].kind == Row::gt) strict[i] = S(1);
  }
  for (int alternative = 0; alternative < 2; ++alternative) {
    LinearSystem<S> dual(m);
    for (Eigen::Index j = 0; j < n_; ++j) {
      Vec<S> a(m);
      for (Eigen::Index i = 0; i < m; ++i) a[i] = rows_[static_cast<std::size_t>(i)].a[j];
      dual.equal(a, S(0));  // Σ y_i a_i = 0
    }
    for (Eigen::Index i = 0; i < m; ++i)
      if (rows_[static_cast<std::size_t>(i)].kind != Row::eq) dual.at_least(Vec<S>(Vec<S>::Unit(m, i)), S(0));
    if (alternative == 0) {
      dual.equal(c, S(1));  // Σ y_i c_i = −1
    } else {
      dual.at_least(Vec<S>(-c), S(0));     // Σ y_i c_i ≤ 0
      dual.equal(strict, S(-1));           // Σ y_i = 1 over the strict rows
    }
    if (auto w = dual.solve()) return w->x;
  }
  return std::nullopt;
}

namespace detail {

/// Dense simplex tableau in standard form: minimise c·y subject to A y = b, y ≥ 0, b ≥ 0.
/// Row m of `T` holds the reduced costs, column `cols` the right-hand side.
template <class S> class Tableau {
 public:
  Tableau(Mat<S> T, std::vector<Eigen::Index> basis, S scale)
      : T_(std::move(T)), basis_(std::move(basis)), scale_(scale) {}

  /// Sets the objective row from costs c (size cols), expressed in the current basis.
  void set_objective(const Vec<S>& c) {
    const Eigen::Index m = rows(), nc = cols();
    for (Eigen::Index j = 0; j < nc; ++j) T_(m, j) = c[j];
    T_(m, nc) = S(0);
    for (Eigen::Index i = 0; i < m; ++i) {
      const S cb = c[basis_[i]];
      if (cb != S(0)) T_.row(m) -= cb * T_.row(i);
    }
  }

  /// Runs the simplex method with Bland's rule over columns j < allowed. Both LPs solved here are
  /// bounded (phase 1 by 0, phase 2 by t ≤ 1), so a column with a negative reduced cost and no
  /// positive entry can only be rounding noise (floating scalars): it is passed over, and the
  /// next column by Bland's rule enters. Returns false if no column can enter while one has a
  /// negative reduced cost beyond the tolerance in an exact scalar (unbounded; never here).
  bool optimise(Eigen::Index allowed) {
    const Eigen::Index m = rows(), nc = cols();
    for (;;) {
      Eigen::Index enter = -1, leave = -1;
      for (Eigen::Index j = 0; j < allowed && leave < 0; ++j) {
        if (!(T_(m, j) < -Tolerance<S>::absolute(scale_))) continue;
        S best(0);
        for (Eigen::Index i = 0; i < m; ++i) {
          if (!(T_(i, j) > Tolerance<S>::absolute(scale_))) continue;
          const S ratio = T_(i, nc) / T_(i, j);
          if (leave < 0 || ratio < best || (ratio == best && basis_[i] < basis_[leave])) {
            leave = i;
            best = ratio;
          }
        }
        if (leave >= 0) enter = j;
        else if constexpr (ScalarTraits<S>::is_exact) return false;
      }
      if (enter < 0) return true;
      pivot(leave, enter);
    }
  }

  /// A pivot on (r, c). Its entries are formed from terms as large as the tableau's largest entry,
  /// which a small pivot can raise far above the rows' own size: `scale_` follows that size, so that
  /// the rounding a pivot spreads is read as zero, not as a reduced cost or an infeasibility
  /// (docs/conventions.md §7; LinearSystem.GrowthIsNotInfeasibility).
  void pivot(Eigen::Index r, Eigen::Index c) {
    T_.row(r) /= T_(r, c);
    if constexpr (!ScalarTraits<S>::is_exact) {  // the terms f·T(r, j) of the rows updated below, and the row itself
      const S row = max_abs<S>(Mat<S>(T_.row(r))), column = max_abs<S>(Mat<S>(T_.col(c)));
      scale_ = std::max<S>(scale_, std::max<S>(row, S(row * column)));
    }
    for (Eigen::Index i = 0; i <= rows(); ++i)
      if (i != r && T_(i, c) != S(0)) {
        const S f = T_(i, c);
        T_.row(i) -= f * T_.row(r);
        T_(i, c) = S(0);
      }
    basis_[r] = c;
  }

  Eigen::Index rows() const { return T_.rows() - 1; }
  Eigen::Index cols() const { return T_.cols() - 1; }
  S objective_value() const { return -T_(rows(), cols()); }
  const S& at(Eigen::Index i, Eigen::Index j) const { return T_(i, j); }
  Eigen::Index basic(Eigen::Index i) const { return basis_[i]; }
  const S& scale() const { return scale_; }

  /// Value of every column in the current basic solution.
  Vec<S> solution() const {
    Vec<S> y = Vec<S>::Zero(cols());
    for (Eigen::Index i = 0; i < rows(); ++i) y[basis_[i]] = T_(i, cols());
    return y;
  }

 private:
  Mat<S> T_;
  std::vector<Eigen::Index> basis_;
  S scale_;
};

}  // namespace detail

template <class S> S LinearSystem<S>::row_scale(const Entry& r, const Vec<S>& x) {
  return std::max<S>(r.scale, std::max<S>(abs_value(r.c), dot_scale<S>(r.a, x)));
}

template <class S> std::optional<S> LinearSystem<S>::relative_margin(const Vec<S>& x) const {
  std::optional<S> m;
  for (const auto& r : rows_)
    if (r.kind != Row::eq) {
      const S v = r.a.dot(x) + r.c, s = row_scale(r, x);
      const S rel = s > S(0) ? S(v / s) : v;  // s = 0: the row is 0·x + 0
      if (!m || rel < *m) m = rel;
    }
  return m;
}

template <class S> std::optional<Feasible<S>> LinearSystem<S>::solve() const {
  if constexpr (ScalarTraits<S>::is_exact) {
    return solve_tableau();
  } else if (!equilibrate_) {
    return solve_tableau();
  } else {
    // Equilibration (docs/conventions.md §8): each row divided by the size of the terms that formed it
    // (the larger of its `scale` and |c|), then each variable by its column's largest entry among
    // those rows, so that every entry is at most 1 and the one tolerance of solve_tableau is relative
    // to every row at once. A homogeneous row (a·x ≥ 0, no scale) has no size of its own; it is
    // divided by its largest entry after the columns are scaled. A change of units multiplies rows
    // and variables by positive factors, which this removes: the decisions do not depend on the units.
    LinearSystem<S> eq(n_);
    Vec<S> column = Vec<S>::Zero(n_), reached = Vec<S>::Zero(n_);
    std::vector<bool> homogeneous;
    for (const auto& r : rows_) {
      const S s = std::max<S>(r.scale, abs_value(r.c));
      homogeneous.push_back(s == S(0));
      eq.rows_.push_back(s == S(0) ? r : Entry{r.kind, r.a / s, S(r.c / s), S(r.scale / s)});
      Vec<S>& of = s != S(0) ? column : reached;  // columns that only homogeneous rows reach: by those
      for (Eigen::Index j = 0; j < n_; ++j) of[j] = std::max<S>(of[j], abs_value(S(eq.rows_.back().a[j])));
    }
    // A column that only homogeneous rows reach (a friction force named only by its cone's rows)
    // takes its scale from the columns those rows tie it to: its entry as large as the largest of
    // theirs, so that the forces of one contact keep one unit (Units.SpatialFrictionGuardInAnyUnits).
    for (bool changed = true; changed;) {
      changed = false;
      for (Eigen::Index j = 0; j < n_; ++j) {
        if (column[j] != S(0)) continue;
        S best(0);
        for (std::size_t i = 0; i < eq.rows_.size(); ++i) {
          const Vec<S>& a = eq.rows_[i].a;
          if (!homogeneous[i] || a[j] == S(0)) continue;
          S tie(0);
          for (Eigen::Index k = 0; k < n_; ++k)
            if (column[k] != S(0)) tie = std::max<S>(tie, S(abs_value(S(a[k])) / column[k]));
          if (tie != S(0)) best = std::max<S>(best, S(abs_value(S(a[j])) / tie));
        }
        if (best != S(0)) column[j] = best, changed = true;
      }
    }
    for (Eigen::Index j = 0; j < n_; ++j)
      if (column[j] == S(0)) column[j] = reached[j] == S(0) ? S(1) : reached[j];
    for (std::size_t i = 0; i < eq.rows_.size(); ++i) {
      Entry& r = eq.rows_[i];
      r.a = r.a.cwiseQuotient(column);
      if (homogeneous[i])
        if (const S s = max_abs<S>(Mat<S>(r.a)); s != S(0)) r.a /= s;
    }
    auto f = eq.solve_tableau();
    if (f) f->x = f->x.cwiseQuotient(column);  // a = a'·D, so x = x'/D
    return f;
  }
}

template <class S> std::optional<Feasible<S>> LinearSystem<S>::solve_tableau() const {
  // Columns: x⁺ (n) | x⁻ (n) | one surplus per ge/gt row | t, w (if strict rows) | artificials.
  Eigen::Index n_ineq = 0, n_strict = 0;
  for (const auto& r : rows_) {
    n_ineq += r.kind != Row::eq;
    n_strict += r.kind == Row::gt;
  }
  const bool strict = n_strict > 0;
  const Eigen::Index m = static_cast<Eigen::Index>(rows_.size()) + (strict ? 1 : 0);
  const Eigen::Index t_col = 2 * n_ + n_ineq, w_col = t_col + 1;
  const Eigen::Index real_cols = 2 * n_ + n_ineq + (strict ? 2 : 0);
  const Eigen::Index nc = real_cols + m;
  Mat<S> T = Mat<S>::Zero(m + 1, nc + 1);
  S scale(1);
  if constexpr (!ScalarTraits<S>::is_exact) {
    scale = S(0);
    for (const auto& r : rows_) {
      for (Eigen::Index j = 0; j < n_; ++j) scale = std::max<S>(scale, abs_value(S(r.a[j])));
      scale = std::max<S>(scale, std::max<S>(abs_value(r.c), r.scale));
    }
    if (scale == S(0)) scale = S(1);
  }
  if (n_ == 0) {  // no variables (a unique force): the rows are numbers, test them directly
    Feasible<S> f{Vec<S>(0), S(1)};
    for (const auto& r : rows_) {
      if (r.kind == Row::eq && !Tolerance<S>::is_zero(r.c, scale)) return std::nullopt;
      if (r.kind == Row::ge && r.c < -Tolerance<S>::absolute(scale)) return std::nullopt;
      if (r.kind == Row::gt) {
        if (!(r.c > Tolerance<S>::absolute(scale))) return std::nullopt;
        f.slack = std::min<S>(f.slack, r.c);
      }
    }
    return f;
  }
  Eigen::Index surplus = 2 * n_;
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    const auto& r = rows_[k];
    const auto i = static_cast<Eigen::Index>(k);
    T.block(i, 0, 1, n_) = r.a.transpose();
    T.block(i, n_, 1, n_) = -r.a.transpose();
    if (r.kind != Row::eq) T(i, surplus++) = S(-1);
    if (r.kind == Row::gt) T(i, t_col) = S(-1);
    T(i, nc) = -r.c;
  }
  if (strict) {  // t + w = 1
    T(m - 1, t_col) = S(1);
    T(m - 1, w_col) = S(1);
    T(m - 1, nc) = S(1);
  }
  std::vector<Eigen::Index> basis(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    if (T(i, nc) < S(0)) T.row(i) = -T.row(i);
    T(i, real_cols + i) = S(1);
    basis[i] = real_cols + i;
  }
  detail::Tableau<S> tab(std::move(T), std::move(basis), scale);

  // Phase 1: minimise the sum of artificials.
  Vec<S> cost = Vec<S>::Zero(nc);
  for (Eigen::Index j = real_cols; j < nc; ++j) cost[j] = S(1);
  tab.set_objective(cost);
  RBHD_DEMAND(tab.optimise(nc));
  if constexpr (!ScalarTraits<S>::is_exact) ConditioningRecord::note(static_cast<double>(S(tab.scale() / scale)));
  if (!Tolerance<S>::is_zero(tab.objective_value(), tab.scale())) return std::nullopt;
  // Drive artificials out of the basis where a real column can replace them.
  for (Eigen::Index i = 0; i < tab.rows(); ++i) {
    if (tab.basic(i) < real_cols) continue;
    for (Eigen::Index j = 0; j < real_cols; ++j)
      if (!Tolerance<S>::is_zero(tab.at(i, j), tab.scale())) {
        tab.pivot(i, j);
        break;
      }
  }
  // Phase 2: maximise t over real columns only (artificials left basic sit in redundant rows at 0).
  if (strict) {
    cost = Vec<S>::Zero(nc);
    cost[t_col] = S(-1);
    tab.set_objective(cost);
    RBHD_DEMAND(tab.optimise(real_cols));  // bounded: t ≤ 1
    if constexpr (!ScalarTraits<S>::is_exact) ConditioningRecord::note(static_cast<double>(S(tab.scale() / scale)));
  }
  const Vec<S> y = tab.solution();
  Feasible<S> f{y.head(n_) - y.segment(n_, n_), strict ? S(y[t_col]) : S(1), S(tab.scale() / scale)};
  if (strict && !(f.slack > Tolerance<S>::absolute(tab.scale()))) return std::nullopt;
  if constexpr (ScalarTraits<S>::is_exact) {  // the witness meets every row exactly
    for (const auto& r : rows_) {
      const S v = r.a.dot(f.x) + r.c;
      RBHD_ASSERT(r.kind == Row::eq ? v == S(0) : (r.kind == Row::ge ? v >= S(0) : v > S(0)));
    }
  }
  return f;
}

}  // namespace rbhd
