// rbhd — scalars: the four supported types, their traits, Eigen glue and the one tolerance policy.
//
// Every component is templated on the scalar S and explicitly instantiated (src/instantiate_*.cpp)
// for double, mp50, mp100 and rational. rational is exact: the instantiation compiling proves that
// no component needs sqrt or another transcendental (docs/conventions.md §7).
#pragma once

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/cpp_int.hpp>
#include <boost/math/special_functions/detail/unchecked_factorial.hpp>
#include <boost/math/constants/constants.hpp>
#include <Eigen/Core>
#include <boost/multiprecision/eigen.hpp>

#include <limits>
#include <string>
#include <type_traits>

// docs/platform.md pitfall 1: Boost 1.74's is_byte_container inspects C::const_iterator, which Eigen 3.4
// declares as void for non-vector expressions; treat those as non-byte containers.
namespace boost::multiprecision::detail {
template <class C>
  requires std::is_void_v<typename C::const_iterator>
struct is_byte_container_imp<C, true> : boost::false_type {};
}  // namespace boost::multiprecision::detail

// docs/platform.md pitfall 9: Boost.Math fills its table of factorials for every multiprecision type
// it is instantiated for before main, parsing 100 decimal strings per type in every run, however short
// (measured in docs/performance.md §7). The table is a function-local static, initialised on first use and
// thread-safe in C++11, so the eager initialiser is left out for the two floating scalars.
namespace boost::math {
#define RBHD_LAZY_FACTORIALS(T)                   \
  template <> struct unchecked_factorial_initializer<T> { \
    static void force_instantiate() {}            \
  };
RBHD_LAZY_FACTORIALS(boost::multiprecision::cpp_bin_float_50)
RBHD_LAZY_FACTORIALS(boost::multiprecision::cpp_bin_float_100)
#undef RBHD_LAZY_FACTORIALS
}  // namespace boost::math

// docs/platform.md pitfall 10: the same for Boost.Math's constants (pi, e, …): each one a floating scalar
// is instantiated for is parsed from its decimal string before main, in every run (measured in
// docs/performance.md §7). The value is again a function-local static (get_from_string,
// get_from_compute), initialised on first use and thread-safely, so the eager initialisers are left out.
namespace boost::math::constants::detail {
#define RBHD_LAZY_CONSTANTS(T)                                                 \
  template <const T& (*F)()> struct constant_initializer<T, F> {               \
    static void force_instantiate() {}                                         \
  };                                                                           \
  template <int N, const T& (*F)()> struct constant_initializer2<T, N, F> {    \
    static void force_instantiate() {}                                         \
  };
RBHD_LAZY_CONSTANTS(boost::multiprecision::cpp_bin_float_50)
RBHD_LAZY_CONSTANTS(boost::multiprecision::cpp_bin_float_100)
#undef RBHD_LAZY_CONSTANTS
}  // namespace boost::math::constants::detail

namespace rbhd {

using mp50 = boost::multiprecision::cpp_bin_float_50;
using mp100 = boost::multiprecision::cpp_bin_float_100;
using rational = boost::multiprecision::cpp_rational;

template <class S> using Vec = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S> using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

/// What a scalar supports (Eigen's NumTraits habit).
template <class S> struct ScalarTraits;
template <> struct ScalarTraits<double> {
  static constexpr bool is_exact = false;
  static constexpr const char* name = "double";
};
template <> struct ScalarTraits<mp50> {
  static constexpr bool is_exact = false;
  static constexpr const char* name = "mp50";
};
template <> struct ScalarTraits<mp100> {
  static constexpr bool is_exact = false;
  static constexpr const char* name = "mp100";
};
template <> struct ScalarTraits<rational> {
  static constexpr bool is_exact = true;
  static constexpr const char* name = "rational";
};

template <class S>
concept Scalar = requires { ScalarTraits<S>::is_exact; };

template <class S> S abs_value(const S& x) { return x < S(0) ? S(-x) : x; }

/// The tolerance policy, in one place (docs/conventions.md §7). A quantity x computed from terms whose absolute
/// values sum to `scale` is zero iff |x| ≤ relative() · scale. For rational, relative() = 0, so every
/// test is exact. For a floating scalar, relative() = 2¹⁰ ε: rounding in the short computations of
/// the core (a few eliminations of size ≤ |K|+n) stays far below it away from ill-conditioning.
template <class S> struct Tolerance {
  static S relative() {
    if constexpr (ScalarTraits<S>::is_exact) {
      return S(0);
    } else {
      return S(std::numeric_limits<S>::epsilon()) * S(1024);
    }
  }
  static S absolute(const S& scale) { return relative() * scale; }
  static bool is_zero(const S& x, const S& scale) { return abs_value(x) <= absolute(scale); }
  /// −1, 0 or +1 under the policy.
  static int sign(const S& x, const S& scale) {
    if (is_zero(x, scale)) return 0;
    return x > S(0) ? 1 : -1;
  }
};

/// Converts between supported scalars (rational → floating rounds to nearest).
template <class T, class S> T scalar_cast(const S& x) {
  if constexpr (std::is_same_v<T, S>) {
    return x;
  } else if constexpr (std::is_same_v<T, double>) {
    return static_cast<double>(x);
  } else {
    return static_cast<T>(x);
  }
}

template <class T, class S> Vec<T> vec_cast(const Vec<S>& v) {
  Vec<T> r(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) r[i] = scalar_cast<T>(v[i]);
  return r;
}
template <class T, class S> Mat<T> mat_cast(const Mat<S>& m) {
  Mat<T> r(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = scalar_cast<T>(m(i, j));
  return r;
}

/// True for NaN or ±∞ (never for rational).
template <class S> bool is_not_finite(const S& x) {
  if constexpr (ScalarTraits<S>::is_exact) {
    return false;
  } else {
    using std::isfinite;
    using boost::multiprecision::isfinite;
    return !isfinite(x);
  }
}

/// Text of a scalar: shortest round-trip for double, all digits for mp50/mp100, "p/q" for rational.
template <class S> std::string to_string(const S& x);

/// Parses "1/3", "0.1", "-2.5e-3", "7"; exact for rational (decimals are exact decimals).
/// Throws Error("not_a_number") naming the text.
template <class S> S parse_scalar(const std::string& text);

/// Σ|a_i b_i|: the scale of the dot product a·b for Tolerance. a and b may be any vector
/// expressions (a row of A, transposed), read in place without a temporary copy.
template <class S, class A, class B> S dot_scale(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  S s(0);
  for (Eigen::Index i = 0; i < a.size(); ++i) s += abs_value(S(a[i] * b[i]));
  return s;
}
template <class S> S max_abs(const Mat<S>& m) {
  S s(0);
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      S a = abs_value(S(m(i, j)));
      if (a > s) s = a;
    }
  return s;
}

}  // namespace rbhd
