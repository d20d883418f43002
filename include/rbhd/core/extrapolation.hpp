// rbhd — Gragg–Bulirsch–Stoer extrapolation with many columns: the stepper of the executions in mp50
// and mp100 (rbhd/core/odeint.hpp; proofs/simulate_method.md (k)).
//
// The method is that of Hairer, Nørsett & Wanner, Solving ODEs I, §II.9: Gragg's modified midpoint
// rule with n_j = 2j substeps (its error has an expansion in h² for even n, eq. (9.13)) gives T_{j,1},
// and the Aitken–Neville scheme (9.10)
//     T_{j,l+1} = T_{j,l} + (T_{j,l} − T_{j−1,l}) / ((n_j / n_{j−l})² − 1)
// extrapolates them to h → 0: T_{j,j} is of order 2j. |T_{j,j} − T_{j,j−1}| estimates the error of
// T_{j,j−1} and T_{j,j} is taken (local extrapolation). Order and step size are chosen by the work per
// unit step (9.25)–(9.28).
//
// Why not Boost.Odeint's bulirsch_stoer_dense_out: its columns stop at 8 (order 16). At mp100's
// default tolerance 1e-97 order 16 needs steps of about 10⁻⁵ of a period (error ∝ (ωh)¹⁷ / Π n_j²),
// far too many for runs at 1e-80 and below; 16 columns (order 32) take steps of about 10⁻² of a
// period. The limit on the columns is rounding: the extrapolation weights' sum L_j grows
// with j (6·10⁴ at 16 columns). So the tableau extrapolates increments from the step's start (their
// rounding is ε h|ẋ|, not ε|x|), and a column is used only while L_j ε |increment| stays below a
// quarter of the tolerance (`trial`): more columns without that rule take fewer steps but miss the
// tolerance, their rounding above it (both measured in docs/performance.md §7).
//
// Dense output: the state at t inside the last step is one more extrapolated step from the step's
// start to t with the columns of the accepted step. Its error is that of the same method over a
// shorter step, so it is at most the accepted step's, and it is exactly the step's end at t = t_new.
// The step ends are exact: h = fl(t_n + h*) − t_n (as in rbhd/core/dormand_prince.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rbhd::detail {

/// Extrapolation of the modified midpoint rule, with error-per-step control of
/// |err_i| ≤ tol (1 + |x_i| + h |ẋ_i|) (odeint's measure). The interface is that of odeint's
/// dense-output steppers: initialize, do_step, calc_state, current_state, current_time,
/// current_time_step.
template <class S> class Extrapolation {
 public:
  using state_type = std::vector<S>;
  /// Columns j = 1 … max_columns (orders 2 … 2·max_columns).
  static constexpr int max_columns = 16;

  Extrapolation(const S& tol, const S& max_step) : tol_(tol), max_step_(max_step) {}

  void initialize(const state_type& x0, const S& t0, const S& dt0) {
    x_ = x0;
    t_ = t0;
    dt_ = dt0;
    columns_ = 6;
  }

  /// One accepted step from current_time(); returns (t_old, t_new). calc_state calls `sys` again, so
  /// it must outlive the step (odeint's dense output does not need it; this one re-integrates).
  template <class Sys> std::pair<S, S> do_step(Sys&& sys) {
    sys_ = [&sys](const state_type& x, state_type& dxdt, const S& t) { sys(x, dxdt, t); };
    x_old_ = x_;
    t_old_ = t_;
    f_old_.resize(x_.size());
    sys_(x_old_, f_old_, t_old_);
    for (int fails = 0;; ++fails) {
      if (fails >= 100) throw std::runtime_error("extrapolation: no step size found in 100 trials");
      if (max_step_ > S(0) && dt_ > max_step_) dt_ = max_step_;
      const S t1 = t_old_ + dt_;
      const S h = t1 - t_old_;  // the step taken: t_old + h == t1 exactly
      const Trial r = trial(h, std::min(columns_ + 1, max_columns));
      // The next column count: the least work per unit step among the columns tried (9.26).
      int best = 2;
      for (int j = 2; j <= r.last; ++j)
        if (r.work[j] < r.work[best]) best = j;
      if (r.accepted == 0) {
        // Rejected: the column that promises the longest step (a high column's estimate is the
        // truncation's; the least-work one after a far too long first step would be a low column
        // whose h_opt shrinks h fifty-fold per trial).
        int longest = 2;
        for (int j = 2; j <= r.last; ++j)
          if (r.h_opt[j] >= r.h_opt[longest]) longest = j;  // ties: the higher column
        columns_ = longest;
        dt_ = bounded_step(r.h_opt[longest], h);
        continue;
      }
      // After an accepted step, one more column if the last one tried is the best and converged.
      columns_ = best;
      S next = bounded_step(r.h_opt[best], h);
      if (best == r.last && r.accepted == r.last && best < max_columns) {
        next *= cost(best + 1) / cost(best);
        columns_ = best + 1;
      }
      x_ = r.x;
      t_ = t1;
      used_ = r.accepted;
      dt_ = std::min(next, S(S(4) * h));
      return {t_old_, t_};
    }
  }

  /// The state at t in the last step [t_old, t_new]: the extrapolated step from t_old to t with the
  /// columns of the accepted step.
  void calc_state(const S& t, state_type& x) const {
    if (t == t_) {
      x = x_;
    } else if (t == t_old_) {
      x = x_old_;
    } else {
      x = from_start(tableau(S(t - t_old_), used_).back().back());
    }
  }

  const state_type& current_state() const { return x_; }
  const S& current_time() const { return t_; }
  const S& current_time_step() const { return dt_; }

 private:
  struct Trial {
    int last = 0;                     ///< the last column computed
    int accepted = 0;                 ///< the column whose estimate met the tolerance (0: none)
    state_type x;                     ///< T_{j,j} of that column
    std::vector<S> h_opt, work;       ///< per column j ≥ 2: the step that would meet tol, its work per unit
  };

  /// A new step from h: at most 4 h, at least h / 50.
  static S bounded_step(const S& h_opt, const S& h) { return std::clamp(h_opt, S(h / S(50)), S(S(4) * h)); }

  /// Right-hand-side evaluations of columns 1 … j: the start's, then n_i − 1 per column (9.27).
  static S cost(int j) { return S(1 + j * j); }  // 1 + Σ_{i≤j} (2i − 1)

  /// T_{j,1} − x_old: the modified midpoint rule with n = 2j substeps of h/n from (t_old, x_old)
  /// (9.12), carried as the increment from x_old. The tableau extrapolates increments, so its rounding
  /// is relative to |x − x_old| ≈ h|ẋ| and not to |x|: with 16 columns at mp100's 1e-97 the estimates
  /// would otherwise stall on the amplified rounding of the state itself.
  state_type midpoint(const S& h, int j) const {
    const int n = 2 * j;
    const S step = h / S(n);
    const std::size_t m = x_old_.size();
    state_type d0(m, S(0)), d1(m), z(m), f(m);
    for (std::size_t i = 0; i < m; ++i) d1[i] = step * f_old_[i];
    for (int k = 1; k < n; ++k) {
      for (std::size_t i = 0; i < m; ++i) z[i] = x_old_[i] + d1[i];
      sys_(z, f, S(t_old_ + step * S(k)));
      for (std::size_t i = 0; i < m; ++i) d0[i] += S(2) * step * f[i];
      std::swap(d0, d1);
    }
    return d1;
  }

  /// x_old + an extrapolated increment.
  state_type from_start(const state_type& d) const {
    state_type x = x_old_;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += d[i];
    return x;
  }

  /// Rows j = 1 … columns of the Aitken–Neville tableau for step h; row j holds T_{j,1} … T_{j,j}
  /// (as increments from x_old).
  std::vector<std::vector<state_type>> tableau(const S& h, int columns) const {
    std::vector<std::vector<state_type>> T;
    for (int j = 1; j <= columns; ++j) add_row(T, h, j);
    return T;
  }

  void add_row(std::vector<std::vector<state_type>>& T, const S& h, int j) const {
    std::vector<state_type> row{midpoint(h, j)};
    for (int l = 1; l < j; ++l) {
      const S ratio = S(j) / S(j - l);  // n_j / n_{j−l}
      const S d = ratio * ratio - S(1);
      state_type next = row.back();
      const state_type& above = T[static_cast<std::size_t>(j - 2)][static_cast<std::size_t>(l - 1)];
      for (std::size_t i = 0; i < next.size(); ++i) next[i] += (row.back()[i] - above[i]) / d;
      row.push_back(std::move(next));
    }
    T.push_back(std::move(row));
  }

  /// Columns 1 … up to `columns` for step h, stopping at the first column j ≥ columns − 1 (and j ≥ 2)
  /// whose estimate ‖T_{j,j} − T_{j,j−1}‖ ≤ 1 in the scaled norm. A column whose rounding,
  /// L_j ε |T_{j,j}| (L_j the sum of the extrapolation weights' moduli, `lebesgue`), would exceed a
  /// quarter of the tolerance is not used: its estimate is no longer the truncation's. Then the column
  /// before it is accepted if it meets the tolerance.
  Trial trial(const S& h, int columns) const {
    using std::abs;
    using std::pow;
    Trial r;
    r.h_opt.assign(static_cast<std::size_t>(max_columns) + 1, S(0));
    r.work.assign(static_cast<std::size_t>(max_columns) + 1, S(0));
    std::vector<std::vector<state_type>> T;
    S previous_err = S(2);
    for (int j = 1; j <= columns; ++j) {
      add_row(T, h, j);
      if (j < 2) {
        r.last = j;
        continue;
      }
      const state_type& hi = T.back()[static_cast<std::size_t>(j - 1)];
      const state_type& lo = T.back()[static_cast<std::size_t>(j - 2)];
      const S eps = S(std::numeric_limits<S>::epsilon());
      S err = S(0), rounding = S(0);
      for (std::size_t i = 0; i < hi.size(); ++i) {
        const S scale = tol_ * (S(1) + abs(x_old_[i]) + abs(h) * abs(f_old_[i]));
        err = std::max(err, S(abs(hi[i] - lo[i]) / scale));
        rounding = std::max(rounding, S(S(lebesgue(j)) * eps * abs(hi[i]) / scale));
      }
      if (rounding > S(0.25) && j > 2) {
        if (previous_err <= S(1)) {
          r.accepted = j - 1;
          r.x = from_start(T[static_cast<std::size_t>(j - 2)].back());
        }
        return r;
      }
      r.last = j;
      // (9.25): h_opt = h · 0.94 (0.65 / err)^(1/(2j − 1)). The work compares columns by it unbounded
      // (bounded, a hopeless low column would look cheap); the step taken is bounded (bounded_step).
      const S ratio = err > S(0) ? S(S(0.94) * pow(S(S(0.65) / err), S(1) / S(2 * j - 1))) : S(4);
      const auto J = static_cast<std::size_t>(j);
      r.h_opt[J] = h * std::min(ratio, S(4));
      r.work[J] = cost(j) / r.h_opt[J];
      if (err <= S(1) && j >= columns - 1) {
        r.accepted = j;
        r.x = from_start(hi);
        return r;
      }
      previous_err = err;
    }
    return r;
  }

  /// L_j = Σ_i |c_i|, the weights c_i = Π_{m≠i} i² / (i² − m²) (i, m ≤ j) of the extrapolation to
  /// h = 0 from n_i = 2i: the factor by which T_{j,j} can amplify the rounding of T_{1,1} … T_{j,1}.
  static double lebesgue(int j) {
    double sum = 0;
    for (int i = 1; i <= j; ++i) {
      double c = 1;
      for (int m = 1; m <= j; ++m)
        if (m != i) c *= double(i * i) / double(i * i - m * m);
      sum += std::abs(c);
    }
    return sum;
  }

  S tol_, max_step_;
  state_type x_, x_old_, f_old_;
  S t_ = S(0), t_old_ = S(0), dt_ = S(0);
  int columns_ = 6;  ///< the columns to try in the next step (one more is allowed)
  int used_ = 2;     ///< the columns of the last accepted step
  std::function<void(const state_type&, state_type&, const S&)> sys_;
};

}  // namespace rbhd::detail
