// rbhd — Taylor-mode automatic differentiation: truncated Taylor series ("jets").
//
// Jet<T>{c} is x(t) = Σ_p c[p] t^p + O(t^{N}), N = c.size(): the Taylor coefficients of a quantity
// along a curve, c[p] = x⁽ᵖ⁾(0)/p!. Every operation returns the coefficients of the result up to the
// larger of its operands' orders (a constant is a jet with one coefficient), by the standard
// recurrences (Griewank & Walther, "Evaluating Derivatives", §13.2):
//   (a b)_p = Σ_{j≤p} a_j b_{p−j},            (a / b)_p = (a_p − Σ_{1≤j≤p} b_j (a/b)_{p−j}) / b_0,
//   e = exp x:   p e_p = Σ_{1≤j≤p} j x_j e_{p−j},
//   s = sin x, c = cos x:  p s_p = Σ j x_j c_{p−j},  p c_p = −Σ j x_j s_{p−j},
//   l = log x:   l_p = (x_p − (1/p) Σ_{1≤j<p} j l_j x_{p−j}) / x_0,
//   r = √x:      r_p = (x_p − Σ_{1≤j<p} r_j r_{p−j}) / (2 r_0).
// Only the scalar's own field operations enter the recurrences (1/p is exact), so in rational the
// coefficients of a rational function are exact.
//
// Jets compose with duals (rbhd/model/dual.hpp): Dual<Jet<S>> is a Jacobian entry along the curve,
// which is how a LagrangianModel gives A(q(t)) and the Coriolis term along a flow. The guard reads
// the trending orders of docs/conventions.md §5 from them (rbhd/hybrid/trend.hpp).
#pragma once

#include "rbhd/core/error.hpp"
#include "rbhd/model/dual.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace rbhd {

template <class T> struct Jet {
  using value_type = T;
  std::vector<T> c;  ///< Taylor coefficients, at least one

  Jet() : c{T(0)} {}
  explicit Jet(std::vector<T> coefficients) : c(std::move(coefficients)) { RBHD_DEMAND(!c.empty()); }
  explicit Jet(const T& constant) : c{constant} {}
  template <std::integral I> explicit Jet(I k) : c{T(k)} {}

  std::size_t size() const { return c.size(); }
  /// Coefficient p (0 beyond the stored ones).
  T operator[](std::size_t p) const { return p < c.size() ? c[p] : T(0); }
};

template <class T> struct BaseScalar<Jet<T>> { using type = typename BaseScalar<T>::type; };
template <class T> struct IsJet<Jet<T>> : std::true_type {};

namespace jet_detail {
/// Coefficient p of a coefficient list (0 beyond it).
template <class T> T at(const std::vector<T>& c, std::size_t p) { return p < c.size() ? c[p] : T(0); }
template <class T> std::size_t order(const Jet<T>& a, const Jet<T>& b) { return std::max(a.size(), b.size()); }
template <class T, class F> Jet<T> map(const Jet<T>& a, F&& f) {
  std::vector<T> r;
  for (const auto& x : a.c) r.push_back(T(f(x)));
  return Jet<T>(std::move(r));
}
template <class T, class F> Jet<T> zip(const Jet<T>& a, const Jet<T>& b, F&& f) {
  std::vector<T> r;
  for (std::size_t p = 0; p < order(a, b); ++p) r.push_back(T(f(a[p], b[p])));
  return Jet<T>(std::move(r));
}
/// Σ_{lo≤j≤p} w(j) a_j b_{p−j}, the convolution sums of the recurrences. A coefficient not yet
/// computed reads as 0, so a recurrence may sum up to j = p while it builds c_p.
template <class T, class W>
T convolve(const std::vector<T>& a, const std::vector<T>& b, std::size_t p, std::size_t lo, W&& w) {
  T s(0);
  for (std::size_t j = lo; j <= p; ++j) s += T(w(j) * at(a, j) * at(b, p - j));
  return s;
}
inline constexpr auto unit_weight = [](std::size_t) { return 1; };
inline constexpr auto index_weight = [](std::size_t j) { return static_cast<long>(j); };
}  // namespace jet_detail

// ---- arithmetic ----

template <class T> Jet<T> operator+(const Jet<T>& a) { return a; }
template <class T> Jet<T> operator-(const Jet<T>& a) { return jet_detail::map(a, [](const T& x) { return T(-x); }); }
template <class T> Jet<T> operator+(const Jet<T>& a, const Jet<T>& b) {
  return jet_detail::zip(a, b, [](const T& x, const T& y) { return T(x + y); });
}
template <class T> Jet<T> operator-(const Jet<T>& a, const Jet<T>& b) {
  return jet_detail::zip(a, b, [](const T& x, const T& y) { return T(x - y); });
}
template <class T> Jet<T> operator*(const Jet<T>& a, const Jet<T>& b) {
  std::vector<T> r;
  for (std::size_t p = 0; p < jet_detail::order(a, b); ++p) r.push_back(jet_detail::convolve(a.c, b.c, p, 0, jet_detail::unit_weight));
  return Jet<T>(std::move(r));
}
template <class T> Jet<T> operator/(const Jet<T>& a, const Jet<T>& b) {
  std::vector<T> r;
  for (std::size_t p = 0; p < jet_detail::order(a, b); ++p)
    r.push_back(T((a[p] - jet_detail::convolve(b.c, r, p, 1, jet_detail::unit_weight)) / b[0]));
  return Jet<T>(std::move(r));
}

// Mixed with the coefficient type and with integers: the other operand is a constant jet.
#define RBHD_JET_MIXED(op)                                                                                   \
  template <class T> Jet<T> operator op(const Jet<T>& a, const T& k) { return a op Jet<T>(k); }              \
  template <class T> Jet<T> operator op(const T& k, const Jet<T>& a) { return Jet<T>(k) op a; }              \
  template <class T, std::integral I> Jet<T> operator op(const Jet<T>& a, I k) { return a op Jet<T>(T(k)); } \
  template <class T, std::integral I> Jet<T> operator op(I k, const Jet<T>& a) { return Jet<T>(T(k)) op a; }
RBHD_JET_MIXED(+)
RBHD_JET_MIXED(-)
RBHD_JET_MIXED(*)
RBHD_JET_MIXED(/)
#undef RBHD_JET_MIXED

template <class T> Jet<T>& operator+=(Jet<T>& a, const Jet<T>& b) { return a = a + b; }
template <class T> Jet<T>& operator-=(Jet<T>& a, const Jet<T>& b) { return a = a - b; }
template <class T> Jet<T>& operator*=(Jet<T>& a, const Jet<T>& b) { return a = a * b; }
template <class T> Jet<T>& operator/=(Jet<T>& a, const Jet<T>& b) { return a = a / b; }

// ---- comparisons: by value (the coefficient of t⁰), as for duals ----

#define RBHD_JET_COMPARISON(op)                                                                  \
  template <class T> bool operator op(const Jet<T>& a, const Jet<T>& b) { return a[0] op b[0]; } \
  template <class T> bool operator op(const Jet<T>& a, const T& k) { return a[0] op k; }         \
  template <class T> bool operator op(const T& k, const Jet<T>& a) { return k op a[0]; }         \
  template <class T, std::integral I> bool operator op(const Jet<T>& a, I k) { return a[0] op T(k); } \
  template <class T, std::integral I> bool operator op(I k, const Jet<T>& a) { return T(k) op a[0]; }
RBHD_JET_COMPARISON(==)
RBHD_JET_COMPARISON(!=)
RBHD_JET_COMPARISON(<)
RBHD_JET_COMPARISON(<=)
RBHD_JET_COMPARISON(>)
RBHD_JET_COMPARISON(>=)
#undef RBHD_JET_COMPARISON

// ---- elementary functions (found by ADL; `using std::…` serves T = double) ----

template <class T> Jet<T> exp(const Jet<T>& x) {
  using std::exp;
  std::vector<T> e{T(exp(x[0]))};
  for (std::size_t p = 1; p < x.size(); ++p) e.push_back(T(jet_detail::convolve(x.c, e, p, 1, jet_detail::index_weight) / T(p)));
  return Jet<T>(std::move(e));
}

namespace jet_detail {
/// sin x and cos x together (each recurrence reads the other).
template <class T> std::pair<Jet<T>, Jet<T>> sin_cos(const Jet<T>& x) {
  using std::cos;
  using std::sin;
  std::vector<T> s{T(sin(x[0]))}, c{T(cos(x[0]))};
  for (std::size_t p = 1; p < x.size(); ++p) {
    const T sp = T(convolve(x.c, c, p, 1, index_weight) / T(p)), cp = T(-convolve(x.c, s, p, 1, index_weight) / T(p));
    s.push_back(sp);
    c.push_back(cp);
  }
  return {Jet<T>(std::move(s)), Jet<T>(std::move(c))};
}
}  // namespace jet_detail

template <class T> Jet<T> sin(const Jet<T>& x) { return jet_detail::sin_cos(x).first; }
template <class T> Jet<T> cos(const Jet<T>& x) { return jet_detail::sin_cos(x).second; }
template <class T> Jet<T> tan(const Jet<T>& x) {
  const auto [s, c] = jet_detail::sin_cos(x);
  return s / c;
}
template <class T> Jet<T> log(const Jet<T>& x) {
  using std::log;
  std::vector<T> l{T(log(x[0]))};
  for (std::size_t p = 1; p < x.size(); ++p)  // l_p is not in l yet, so the sum stops at j = p − 1
    l.push_back(T((x[p] - jet_detail::convolve(l, x.c, p, 1, jet_detail::index_weight) / T(p)) / x[0]));
  return Jet<T>(std::move(l));
}
template <class T> Jet<T> sqrt(const Jet<T>& x) {
  using std::sqrt;
  std::vector<T> r{T(sqrt(x[0]))};
  for (std::size_t p = 1; p < x.size(); ++p)  // r_p is not in r yet, so the sum runs over 1 ≤ j < p
    r.push_back(T((x[p] - jet_detail::convolve(r, r, p, 1, jet_detail::unit_weight)) / T(2 * r[0])));
  return Jet<T>(std::move(r));
}

}  // namespace rbhd

/// Eigen matrices of jets (a LagrangianModel's M(q(t)) and A(q(t))): element access only.
template <class T> struct Eigen::NumTraits<rbhd::Jet<T>> : Eigen::GenericNumTraits<rbhd::Jet<T>> {
  using Real = rbhd::Jet<T>;
  using NonInteger = rbhd::Jet<T>;
  using Nested = rbhd::Jet<T>;
  using Literal = rbhd::Jet<T>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 4, AddCost = 8, MulCost = 16 };
};
