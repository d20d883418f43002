// The extrapolation stepper of mp50 and mp100 (rbhd/core/extrapolation.hpp; proofs/simulate_method.md
// (k)) on the harmonic oscillator, whose solution is known: the end and the dense output meet the
// tolerance, the step ends are exact, and at mp100's default tolerance the steps are long.
#include "rbhd/core/extrapolation.hpp"
#include "rbhd/core/scalar.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rbhd::testing {
namespace {

struct Integration {
  std::size_t steps = 0;
  double end_error = 0;    ///< max |x(T) − exact| / tol, over both components
  double dense_error = 0;  ///< the same at 7 points inside every step, over the whole run
  bool ends_exact = true;  ///< every step starts where the last one ended, bit for bit
};

/// x'' = −x from (1, 0) until T: x = cos t, ẋ = −sin t.
template <class S> Integration oscillator(const S& tol, const S& T) {
  using V = std::vector<S>;
  detail::Extrapolation<S> st(tol, S(0));
  const auto rhs = [](const V& x, V& d, const S&) {
    d.resize(2);
    d[0] = x[1];
    d[1] = -x[0];
  };
  const auto error = [&](const S& t, const V& x) {
    using std::cos;
    using std::sin;
    return static_cast<double>(S(std::max(S(abs(x[0] - cos(t))), S(abs(x[1] + sin(t)))) / tol));
  };
  st.initialize(V{S(1), S(0)}, S(0), S(T / S(16)));
  Integration r;
  S t = 0;
  while (t < T) {
    const auto [a, b] = st.do_step(rhs);
    r.ends_exact = r.ends_exact && a == t;
    t = b;
    ++r.steps;
    for (int k = 1; k < 8; ++k) {
      const S s = a + (b - a) * S(k) / S(8);
      V x;
      st.calc_state(s, x);
      r.dense_error = std::max(r.dense_error, error(s, x));
    }
    V end;
    st.calc_state(b, end);
    r.ends_exact = r.ends_exact && end == st.current_state();
  }
  r.end_error = error(t, st.current_state());
  return r;
}

/// Over a period at each of `tolerances`: the step ends exact, the error within 10 tol at the end and at
/// 7 points inside every step (measured at most 5.4 tol at mp100's 1e-97 over three periods; the error
/// per step is controlled, so it adds up over the steps). Returns the steps at the last tolerance.
template <class S> std::size_t expect_tolerances_met(const std::vector<const char*>& tolerances) {
  std::size_t steps = 0;
  for (const char* tol : tolerances) {
    const Integration r = oscillator<S>(S(tol), S(7));
    EXPECT_TRUE(r.ends_exact) << ScalarTraits<S>::name << " tol " << tol;
    EXPECT_LT(r.end_error, 10) << ScalarTraits<S>::name << " tol " << tol;
    EXPECT_LT(r.dense_error, 10) << ScalarTraits<S>::name << " tol " << tol;
    steps = r.steps;
  }
  return steps;
}

// Every tolerance a user may ask for in each scalar, the defaults (1e-47, 1e-97) last.
TEST(Extrapolation, OscillatorMeetsTheToleranceInMp50) { expect_tolerances_met<mp50>({"1e-20", "1e-30", "1e-40", "1e-47"}); }

// The same in mp100, and the reason for the stepper: at the default 1e-97 a period takes fewer than
// 1,500 steps (measured 847; at order 16, Boost.Odeint's limit, the error estimate of
// proofs/simulate_method.md (k) asks for steps several hundred times shorter).
TEST(Extrapolation, OscillatorMeetsTheToleranceInMp100WithLongSteps) {
  const std::size_t steps = expect_tolerances_met<mp100>({"1e-30", "1e-60", "1e-80", "1e-97"});
  EXPECT_LT(steps, 1500u);
  RecordProperty("steps", std::to_string(steps));
}

}  // namespace
}  // namespace rbhd::testing
