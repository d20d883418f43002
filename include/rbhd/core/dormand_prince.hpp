// rbhd — Dormand–Prince 5(4) with dense output and compensated accumulation: the stepper of the
// executions in double (rbhd/core/odeint.hpp; proofs/simulate_method.md (h)).
//
// The method, its error estimate, its step-size control and its dense output are those of
// Boost.Odeint's runge_kutta_dopri5 behind make_dense_output(tol, tol[, max_step]) (Dormand & Prince,
// J. Comput. Appl. Math. 6 (1980); Hairer, Nørsett & Wanner, Solving ODEs I, §II.4–II.6). Two things
// differ, both about rounding at tolerances near ε, where a run takes thousands of steps:
//
//  - the state is a sum x = hi + lo (Kahan, Comm. ACM 8 (1965); Møller's compensated update): the
//    update x_{n+1} = x_n + h Σ b_i k_i adds the increment to lo first and re-splits by an error-free
//    TwoSum (Knuth, TAOCP 2, §4.2.2), so the state's rounding does not grow with the number of steps;
//    the stages and the dense output read hi + (lo + h Σ a_ij k_j);
//  - the step ends are exact: the step taken is h = fl(t_n + h*) − t_n, so t_n = t_0 + Σ h_j without
//    rounding (Sterbenz) and the dense output's θ = (t − t_n)/h is that of the step integrated.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rbhd::detail {

/// Dormand–Prince 5(4), FSAL, with error-per-step control of |err_i| ≤ tol (1 + |x_i| + h |ẋ_i|) and
/// the order-4 dense output of its seven stages; the state is carried as hi + lo (see the file's head).
/// The interface is that of odeint's dense-output steppers: initialize, do_step, calc_state,
/// current_state, current_time, current_time_step.
template <class S> class CompensatedDormandPrince {
 public:
  using state_type = std::vector<S>;

  CompensatedDormandPrince(const S& tol, const S& max_step) : tol_(tol), max_step_(max_step) {}

  void initialize(const state_type& x0, const S& t0, const S& dt0) {
    hi_ = x0;
    lo_.assign(x0.size(), S(0));
    t_ = t0;
    dt_ = dt0;
    deriv_ready_ = false;
  }

  /// One accepted step from current_time(); returns (t_old, t_new). Rejected trials shrink h as
  /// odeint does (factor max(0.9 err^(−1/3), 1/5)); accepted ones grow it (0.9 err^(−1/5), at most 5).
  template <class Sys> std::pair<S, S> do_step(Sys&& sys) {
    const std::size_t n = hi_.size();
    if (!deriv_ready_) {
      k_[0].resize(n);
      sys(hi_, k_[0], t_);
      deriv_ready_ = true;
    }
    for (int fails = 0;; ++fails) {
      if (fails >= 500) throw std::runtime_error("Dormand–Prince: no step size found in 500 trials");
      if (max_step_ > S(0) && dt_ > max_step_) dt_ = max_step_;
      const S t1 = t_ + dt_;
      const S h = t1 - t_;  // the step taken: t_ + h == t1 exactly
      const S err = trial(sys, h);
      if (err > S(1)) {
        dt_ = h * std::max(S(S(0.9) * pow_of(err, S(-1) / S(3))), S(0.2));
        continue;
      }
      accept(h);
      const S t_old = t_;
      t_ = t1;
      if (err < S(0.5)) {
        const S e = std::max(err, S(1) / S(3125));
        dt_ = h * S(0.9) * pow_of(e, S(-1) / S(5));
      } else {
        dt_ = h;
      }
      if (max_step_ > S(0) && dt_ > max_step_) dt_ = max_step_;
      return {t_old, t_};
    }
  }

  /// The dense output at t in the last step [t_old, t_new]: x_old + h Σ b_i(θ) k_i, θ = (t − t_old)/h.
  void calc_state(const S& t, state_type& x) const {
    const S theta = (t - t_old_) / h_;
    const S tm1 = theta - S(1), th2 = theta * theta;
    const S A = th2 * (S(3) - S(2) * theta), B = th2 * tm1, C = th2 * tm1 * tm1, D = theta * tm1 * tm1;
    const S X1 = S(5) * (S(2558722523LL) - S(31403016) * theta) / S(11282082432LL);
    const S X3 = S(100) * (S(882725551) - S(15701508) * theta) / S(32700410799LL);
    const S X4 = S(25) * (S(443332067) - S(31403016) * theta) / S(1880347072LL);
    const S X5 = S(32805) * (S(23143187) - S(3489224) * theta) / S(199316789632LL);
    const S X6 = S(55) * (S(29972135) - S(7076736) * theta) / S(822651844);
    const S X7 = S(10) * (S(7414447) - S(829305) * theta) / S(29380423);
    const S b[7] = {A * c1() - C * X1 + D, S(0),        A * c3() + C * X3, A * c4() - C * X4,
                    A * c5() + C * X5,     A * c6() - C * X6, B + C * X7};
    x.resize(hi_old_.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      S d = S(0);
      for (int j = 0; j < 7; ++j)
        if (j != 1) d += b[j] * kold_[j][i];
      x[i] = hi_old_[i] + (lo_old_[i] + h_ * d);
    }
  }

  /// hi + lo rounded: hi (the pair is kept normalised, |lo| ≤ ulp(hi)/2).
  const state_type& current_state() const { return hi_; }
  const S& current_time() const { return t_; }
  const S& current_time_step() const { return dt_; }

 private:
  static S c1() { return S(35) / S(384); }
  static S c3() { return S(500) / S(1113); }
  static S c4() { return S(125) / S(192); }
  static S c5() { return S(-2187) / S(6784); }
  static S c6() { return S(11) / S(84); }
  static S pow_of(const S& x, const S& y) {
    using std::pow;
    return pow(x, y);
  }

  /// The six stages and the new state's derivative of a step of size h from (t_, hi_ + lo_); returns
  /// the error estimate relative to the tolerance (inf-norm).
  template <class Sys> S trial(Sys& sys, const S& h) {
    using std::abs;
    const std::size_t n = hi_.size();
    for (auto& k : k_) k.resize(n);
    sys_stage(sys, {S(1) / S(5)}, h, S(1) / S(5), 1);
    sys_stage(sys, {S(3) / S(40), S(9) / S(40)}, h, S(3) / S(10), 2);
    sys_stage(sys, {S(44) / S(45), S(-56) / S(15), S(32) / S(9)}, h, S(4) / S(5), 3);
    sys_stage(sys, {S(19372) / S(6561), S(-25360) / S(2187), S(64448) / S(6561), S(-212) / S(729)}, h, S(8) / S(9), 4);
    sys_stage(sys, {S(9017) / S(3168), S(-355) / S(33), S(46732) / S(5247), S(49) / S(176), S(-5103) / S(18656)}, h, S(1), 5);
    // The order-5 solution: its increment h Σ c_i k_i, then hi + lo + increment as a TwoSum.
    new_hi_.resize(n);
    new_lo_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const S d = h * (c1() * k_[0][i] + c3() * k_[2][i] + c4() * k_[3][i] + c5() * k_[4][i] + c6() * k_[5][i]);
      const S y = lo_[i] + d;
      const S s = hi_[i] + y;
      const S bb = s - hi_[i];
      new_hi_[i] = s;
      new_lo_[i] = (hi_[i] - (s - bb)) + (y - bb);
    }
    sys(new_hi_, k_[6], S(t_ + h));
    const S e[7] = {c1() - S(5179) / S(57600), S(0), c3() - S(7571) / S(16695), c4() - S(393) / S(640),
                    c5() - S(-92097) / S(339200), c6() - S(187) / S(2100), S(-1) / S(40)};
    S worst = S(0);
    for (std::size_t i = 0; i < n; ++i) {
      S d = S(0);
      for (int j = 0; j < 7; ++j) d += e[j] * k_[j][i];
      const S r = abs(S(h * d)) / (tol_ + tol_ * (abs(hi_[i]) + abs(h) * abs(k_[0][i])));
      worst = std::max(worst, r);
    }
    return worst;
  }

  /// Stage j: k_j = f(hi + (lo + h Σ_m a_m k_m), t + c h).
  template <class Sys> void sys_stage(Sys& sys, std::initializer_list<S> a, const S& h, const S& c, int j) {
    y_.resize(hi_.size());
    for (std::size_t i = 0; i < y_.size(); ++i) {
      S d = S(0);
      int m = 0;
      for (const S& aj : a) d += aj * k_[static_cast<std::size_t>(m++)][i];
      y_[i] = hi_[i] + (lo_[i] + h * d);
    }
    sys(y_, k_[static_cast<std::size_t>(j)], S(t_ + c * h));
  }

  /// The trial becomes the step: its start and stages are kept for the dense output.
  void accept(const S& h) {
    hi_old_.swap(hi_);
    lo_old_.swap(lo_);
    hi_.swap(new_hi_);
    lo_.swap(new_lo_);
    for (std::size_t j = 0; j < 7; ++j) kold_[j] = k_[j];
    k_[0] = k_[6];  // FSAL
    t_old_ = t_;
    h_ = h;
  }

  S tol_, max_step_;
  state_type hi_, lo_, hi_old_, lo_old_, new_hi_, new_lo_, y_;
  state_type k_[7], kold_[7];
  S t_ = S(0), dt_ = S(0), t_old_ = S(0), h_ = S(1);
  bool deriv_ready_ = false;
};

}  // namespace rbhd::detail
