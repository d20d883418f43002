// rbhd — forward-mode automatic differentiation: dual numbers.
//
// Dual<T>{v, d} carries a value v and one directional derivative d = ∂v/∂s along a chosen direction
// s. Every operation applies the chain rule to d, so evaluating an expression on
// variable(x, e_i) returns its value and its partial derivative in x_i.
//
// Why forward mode: the model derives Jacobians, Coriolis terms and ∂V/∂q from small expressions
// (a mass-matrix entry, a gap) in a handful of directions; one pass per direction costs a small
// constant times the expression, needs no tape, and works for every scalar (double, mp50, mp100,
// rational) because it only uses the scalar's own arithmetic — in rational the derivatives of
// field operations and integer powers stay exact.
//
// Second order: duals nest. Dual<Dual<double>> seeded as
//   variable(variable(x, a), variable(b, 0.0))
// gives v.v = f(x), v.d = f'(x)·a, d.v = f'(x)·b and d.d = f''(x)·a·b (a mixed second directional
// derivative; with a = b = 1 it is f''). BaseScalar<T> names the innermost scalar and lift<T>(c)
// makes a constant (all derivative parts zero).
#pragma once

#include <cmath>
#include <concepts>
#include <type_traits>

namespace rbhd {

template <class T> struct Dual {
  using value_type = T;
  T v;  ///< value
  T d;  ///< directional derivative
};

template <class T> struct BaseScalar { using type = T; };
template <class T> struct BaseScalar<Dual<T>> { using type = typename BaseScalar<T>::type; };

template <class T> struct IsDual : std::false_type {};
template <class T> struct IsDual<Dual<T>> : std::true_type {};
template <class T> inline constexpr bool is_dual_v = IsDual<T>::value;

/// Jets (rbhd/model/jet.hpp) are the other layer of the number tower: S, Jet<S>, Dual<Jet<S>>, …
template <class T> struct IsJet : std::false_type {};
template <class T> inline constexpr bool is_jet_v = IsJet<T>::value;

/// A constant of type T (a base scalar, a jet or a nested dual): every derivative part is zero.
template <class T> T lift(const typename BaseScalar<T>::type& c) {
  if constexpr (is_dual_v<T>) {
    using U = typename T::value_type;
    using B = typename BaseScalar<T>::type;
    return T{lift<U>(c), lift<U>(B(0))};
  } else if constexpr (is_jet_v<T>) {
    return T(lift<typename T::value_type>(c));
  } else {
    return T(c);
  }
}

/// The variable with value v, moving with speed d along the differentiation direction.
template <class T> Dual<T> variable(T v, T d) { return Dual<T>{std::move(v), std::move(d)}; }

/// The innermost value (Dual<Dual<double>> → double).
template <class T> const typename BaseScalar<T>::type& base_value(const T& x) {
  if constexpr (is_dual_v<T>) {
    return base_value(x.v);
  } else if constexpr (is_jet_v<T>) {
    return base_value(x.c.front());
  } else {
    return x;
  }
}

// ---- arithmetic (T(…) materialises Boost.Multiprecision expression templates) ----

template <class T> Dual<T> operator+(const Dual<T>& a) { return a; }
template <class T> Dual<T> operator-(const Dual<T>& a) { return {T(-a.v), T(-a.d)}; }

template <class T> Dual<T> operator+(const Dual<T>& a, const Dual<T>& b) { return {T(a.v + b.v), T(a.d + b.d)}; }
template <class T> Dual<T> operator-(const Dual<T>& a, const Dual<T>& b) { return {T(a.v - b.v), T(a.d - b.d)}; }
template <class T> Dual<T> operator*(const Dual<T>& a, const Dual<T>& b) {
  return {T(a.v * b.v), T(a.d * b.v + a.v * b.d)};
}
template <class T> Dual<T> operator/(const Dual<T>& a, const Dual<T>& b) {
  const T q = a.v / b.v;
  return {q, T((a.d - q * b.d) / b.v)};
}

template <class T> Dual<T> operator+(const Dual<T>& a, const T& c) { return {T(a.v + c), a.d}; }
template <class T> Dual<T> operator+(const T& c, const Dual<T>& a) { return {T(c + a.v), a.d}; }
template <class T> Dual<T> operator-(const Dual<T>& a, const T& c) { return {T(a.v - c), a.d}; }
template <class T> Dual<T> operator-(const T& c, const Dual<T>& a) { return {T(c - a.v), T(-a.d)}; }
template <class T> Dual<T> operator*(const Dual<T>& a, const T& c) { return {T(a.v * c), T(a.d * c)}; }
template <class T> Dual<T> operator*(const T& c, const Dual<T>& a) { return {T(c * a.v), T(c * a.d)}; }
template <class T> Dual<T> operator/(const Dual<T>& a, const T& c) { return {T(a.v / c), T(a.d / c)}; }
template <class T> Dual<T> operator/(const T& c, const Dual<T>& a) {
  const T q = c / a.v;
  return {q, T(-(q * a.d) / a.v)};
}

// Integers (any std::integral, so a floating literal never converts silently to int).
template <class T, std::integral I> Dual<T> operator+(const Dual<T>& a, I k) { return {T(a.v + k), a.d}; }
template <class T, std::integral I> Dual<T> operator+(I k, const Dual<T>& a) { return {T(k + a.v), a.d}; }
template <class T, std::integral I> Dual<T> operator-(const Dual<T>& a, I k) { return {T(a.v - k), a.d}; }
template <class T, std::integral I> Dual<T> operator-(I k, const Dual<T>& a) { return {T(k - a.v), T(-a.d)}; }
template <class T, std::integral I> Dual<T> operator*(const Dual<T>& a, I k) { return {T(a.v * k), T(a.d * k)}; }
template <class T, std::integral I> Dual<T> operator*(I k, const Dual<T>& a) { return {T(k * a.v), T(k * a.d)}; }
template <class T, std::integral I> Dual<T> operator/(const Dual<T>& a, I k) { return {T(a.v / k), T(a.d / k)}; }
template <class T, std::integral I> Dual<T> operator/(I k, const Dual<T>& a) {
  const T q = k / a.v;
  return {q, T(-(q * a.d) / a.v)};
}

template <class T> Dual<T>& operator+=(Dual<T>& a, const Dual<T>& b) { return a = a + b; }
template <class T> Dual<T>& operator-=(Dual<T>& a, const Dual<T>& b) { return a = a - b; }
template <class T> Dual<T>& operator*=(Dual<T>& a, const Dual<T>& b) { return a = a * b; }
template <class T> Dual<T>& operator/=(Dual<T>& a, const Dual<T>& b) { return a = a / b; }

// ---- comparisons: by value ----

#define RBHD_DUAL_COMPARISON(op)                                                                   \
  template <class T> bool operator op(const Dual<T>& a, const Dual<T>& b) { return a.v op b.v; }   \
  template <class T> bool operator op(const Dual<T>& a, const T& c) { return a.v op c; }           \
  template <class T> bool operator op(const T& c, const Dual<T>& a) { return c op a.v; }           \
  template <class T, std::integral I> bool operator op(const Dual<T>& a, I k) { return a.v op k; } \
  template <class T, std::integral I> bool operator op(I k, const Dual<T>& a) { return k op a.v; }
RBHD_DUAL_COMPARISON(==)
RBHD_DUAL_COMPARISON(!=)
RBHD_DUAL_COMPARISON(<)
RBHD_DUAL_COMPARISON(<=)
RBHD_DUAL_COMPARISON(>)
RBHD_DUAL_COMPARISON(>=)
#undef RBHD_DUAL_COMPARISON

// ---- elementary functions (found by ADL; `using std::…` serves T = double) ----

template <class T> Dual<T> sin(const Dual<T>& x) {
  using std::cos;
  using std::sin;
  return {T(sin(x.v)), T(cos(x.v) * x.d)};
}
template <class T> Dual<T> cos(const Dual<T>& x) {
  using std::cos;
  using std::sin;
  return {T(cos(x.v)), T(-(sin(x.v) * x.d))};
}
template <class T> Dual<T> tan(const Dual<T>& x) {
  using std::tan;
  const T t = tan(x.v);
  return {t, T((1 + t * t) * x.d)};  // tan' = 1 + tan²
}
template <class T> Dual<T> exp(const Dual<T>& x) {
  using std::exp;
  const T e = exp(x.v);
  return {e, T(e * x.d)};
}
template <class T> Dual<T> log(const Dual<T>& x) {
  using std::log;
  return {T(log(x.v)), T(x.d / x.v)};
}
template <class T> Dual<T> sqrt(const Dual<T>& x) {
  using std::sqrt;
  const T s = sqrt(x.v);
  return {s, T(x.d / (2 * s))};
}

/// x^n by repeated squaring: only multiplications (and one division for n < 0), so it is exact in
/// rational and differentiates correctly for duals. Works for base scalars and duals alike.
template <class T> T pow_int(const T& x, int n) {
  using B = typename BaseScalar<T>::type;
  unsigned long long k = n < 0 ? 0ULL - static_cast<unsigned long long>(static_cast<long long>(n))
                               : static_cast<unsigned long long>(n);
  T result = lift<T>(B(1));
  T square = x;
  while (k != 0) {
    if (k & 1ULL) result = T(result * square);
    k >>= 1;
    if (k != 0) square = T(square * square);
  }
  if (n < 0) return T(lift<T>(B(1)) / result);
  return result;
}

}  // namespace rbhd
