// rbhd — Boost.Odeint glue: the value types of the multiprecision scalars (docs/platform.md §2) and the
// dense-output stepper of each scalar, which the executions integrate with (rbhd/hybrid/simulate.hpp).
#pragma once

#include "rbhd/core/dormand_prince.hpp"
#include "rbhd/core/extrapolation.hpp"
#include "rbhd/core/scalar.hpp"

#include <boost/numeric/odeint.hpp>

#include <type_traits>
#include <utility>
#include <vector>

// docs/platform.md §2: in Boost 1.74 number<>::value_type is the number itself, so odeint's value-type
// chain recurses; name the value type of each multiprecision scalar explicitly.
namespace boost::numeric::odeint::detail {
template <> struct extract_value_type<rbhd::mp50, void> { using type = rbhd::mp50; };
template <> struct extract_value_type<rbhd::mp100, void> { using type = rbhd::mp100; };
}  // namespace boost::numeric::odeint::detail

namespace rbhd::detail {

/// The integration tolerance of an execution when the caller gives none (docs/accuracy.md §2):
/// 4.5ε in double (the tightest at which Dormand–Prince converges there) and about 1,800ε in mp50 and
/// mp100 (where the extrapolation still uses its high columns), so the event times carry the
/// arithmetic's error and not the integration's.
template <class S> S default_simulation_tolerance() {
  if constexpr (std::is_same_v<S, double>) return 1e-15;
  else if constexpr (std::is_same_v<S, mp50>) return S("1e-47");
  else return S("1e-97");
}

/// The state (q, qd) as odeint's state vector (q, then qd), and back.
template <class S> std::vector<S> odeint_join(const Vec<S>& q, const Vec<S>& qd) {
  std::vector<S> v(static_cast<std::size_t>(2 * q.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    v[static_cast<std::size_t>(i)] = q[i];
    v[static_cast<std::size_t>(i + q.size())] = qd[i];
  }
  return v;
}
template <class S> std::pair<Vec<S>, Vec<S>> odeint_split(const std::vector<S>& v) {
  const auto n = static_cast<Eigen::Index>(v.size() / 2);
  std::pair<Vec<S>, Vec<S>> x{Vec<S>(n), Vec<S>(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    x.first[i] = v[static_cast<std::size_t>(i)];
    x.second[i] = v[static_cast<std::size_t>(i + n)];
  }
  return x;
}

/// Calls `f` with a dense-output stepper for the state type std::vector<S>: Dormand–Prince 5(4) in
/// double, with compensated accumulation of the state and exact step ends (rbhd/core/dormand_prince.hpp);
/// Gragg–Bulirsch–Stoer extrapolation with up to 16 columns (order 32) in mp50 and mp100
/// (rbhd/core/extrapolation.hpp), where an order-5 method would need millions of steps for tolerances
/// of 1e-30 and below. `max_step` 0 means no limit.
template <class S, class F> void with_dense_stepper(const S& tol, const S& max_step, F&& f) {
  if constexpr (std::is_same_v<S, double>) {
    f(CompensatedDormandPrince<S>(tol, max_step));
  } else {
    f(Extrapolation<S>(tol, max_step));
  }
}

}  // namespace rbhd::detail
