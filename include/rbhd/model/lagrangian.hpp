// rbhd — Lagrangian models: the user (or a model file) supplies M(q), V(q), the gaps a_k(q), the
// tangential rows A_i(q) and Y(t, q, qd, u) as functions templated on the number type; everything a
// model must not be trusted to supply by hand is derived by forward-mode AD (rbhd/model/dual.hpp):
//   A_k = ∂a_k/∂q (n directional derivatives),  Ȧ_k qd = qdᵀ ∇²a_k qd (one nested dual along qd),
//   Ȧ_i qd = Σ_j (∂A_ij/∂q · qd) qd_j for tangential rows,  N = ∂V/∂q,
//   C(q, qd) qd = Ṁ qd − ½ ∂/∂q (qdᵀ M qd)   (the Christoffel symbols of M, contracted twice).
// Models from files (ExpressionModel) are LagrangianModels over their expressions, so C++ and file
// models of the same system give the same answers.
#pragma once

#include "rbhd/model/dual.hpp"
#include "rbhd/model/jet.hpp"
#include "rbhd/model/model.hpp"

#include <algorithm>
#include <vector>

namespace rbhd {

/// What a LagrangianModel needs from its functions F, for T = S, Jet<S> and (nested) duals of them, with
/// q, qd, u as std::vector<T>:
///   n(), inputs(), constraints(), sliding_friction(), friction(i) → S;
///   mass<T>(i, j, q), potential<T>(q), gap<T>(k, q) (normals), row<T>(i, j, q) (tangentials),
///   force<T>(i, t, q, qd, u).
template <class S, class F> class LagrangianModel {
 public:
  using Scalar = S;
  static constexpr bool constant_along_flow = false;

  explicit LagrangianModel(F functions) : f_(std::move(functions)) {}
  const F& functions() const { return f_; }

  Eigen::Index n() const { return f_.n(); }
  Eigen::Index inputs() const { return f_.inputs(); }
  const ConstraintSet& constraints() const { return f_.constraints(); }
  SlidingFriction sliding_friction() const { return f_.sliding_friction(); }
  S friction(std::size_t i) const { return f_.friction(i); }

  // Each function below is templated on its number type T: S itself, or Jet<S> for the values along
  // a curve (`along`). One formula serves both, so the jets are the model's own derivatives.
  template <class T> Mat<T> mass(const Vec<T>& q) const {
    const auto x = plain(q);
    Mat<T> M(n(), n());
    for (Eigen::Index i = 0; i < n(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j) M(i, j) = f_.template mass<T>(i, j, x);
    return M;
  }
  S potential(const Vec<S>& q) const { return f_.template potential<S>(plain(q)); }
  template <class T> Vec<T> gaps(const Vec<T>& q) const {
    const auto x = plain(q);
    Vec<T> g(k());
    for (std::size_t i = 0; i < constraints().size(); ++i) g[idx(i)] = f_.template gap<T>(constraints().alpha(i), x);
    return g;
  }
  template <class T> Mat<T> rows(const Vec<T>& q) const {
    const auto x = plain(q);
    Mat<T> A(k(), n());
    for (std::size_t i = 0; i < constraints().size(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j)
        A(idx(i), j) = constraints().is_normal(i)
                           ? directional(q, unit<T>(j), [&](const auto& y) { return f_.template gap<Dual<T>>(i, y); }).d
                           : f_.template row<T>(i, j, x);
    return A;
  }
  Vec<S> rows_dot_qd(const Vec<S>& q, const Vec<S>& qd) const {
    Vec<S> r(k());
    for (std::size_t i = 0; i < constraints().size(); ++i) {
      if (constraints().is_normal(i)) {
        r[idx(i)] = second_along(q, qd, [&](const auto& y) { return f_.template gap<D2>(i, y); });
        continue;
      }
      S s(0);
      for (Eigen::Index j = 0; j < n(); ++j)
        s += directional(q, qd, [&](const auto& y) { return f_.template row<D1>(i, j, y); }).d * qd[j];
      r[idx(i)] = s;
    }
    return r;
  }
  template <class T> Vec<T> coriolis(const Vec<T>& q, const Vec<T>& qd) const {
    Vec<T> c(n());
    for (Eigen::Index i = 0; i < n(); ++i) c[i] = T(0);
    for (Eigen::Index i = 0; i < n(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j) {
        const T dM_along_qd = directional(q, qd, [&](const auto& y) { return f_.template mass<Dual<T>>(i, j, y); }).d;
        c[i] += dM_along_qd * qd[j];  // Ṁ qd
      }
    for (Eigen::Index l = 0; l < n(); ++l)  // − ½ qdᵀ (∂M/∂q_l) qd
      for (Eigen::Index i = 0; i < n(); ++i)
        for (Eigen::Index j = 0; j < n(); ++j)
          c[l] -= qd[i] * directional(q, unit<T>(l), [&](const auto& y) { return f_.template mass<Dual<T>>(i, j, y); }).d *
                  qd[j] / T(2);
    return c;
  }
  template <class T> Vec<T> potential_force(const Vec<T>& q) const {
    Vec<T> N(n());
    for (Eigen::Index j = 0; j < n(); ++j)
      N[j] = directional(q, unit<T>(j), [&](const auto& y) { return f_.template potential<Dual<T>>(y); }).d;
    return N;
  }
  template <class T> Vec<T> applied_force(const T& t, const Vec<T>& q, const Vec<T>& qd, const Vec<T>& u) const {
    const auto x = plain(q), v = plain(qd), w = plain(u);
    Vec<T> Y(n());
    for (Eigen::Index i = 0; i < n(); ++i) Y[i] = f_.template force<T>(i, t, x, v, w);
    return Y;
  }

  /// The model along a curve, for the trending orders of docs/conventions.md §5: the Taylor coefficients of
  /// M(q(t)), f = Y − C qd − N at (t₀ + t, q(t), qd(t), u) and A(q(t)), from jets (rbhd/model/jet.hpp).
  /// q and qd hold the curve's coefficients (q[p] the coefficient of t^p); u is held constant.
  ModelJet<S> along(const S& t0, const Vec<S>& u, const std::vector<Vec<S>>& q, const std::vector<Vec<S>>& qd) const {
    using J = Jet<S>;
    const auto curve = [this](const std::vector<Vec<S>>& c) {
      Vec<J> x(n());
      for (Eigen::Index i = 0; i < n(); ++i) {
        std::vector<S> coefficients;
        for (const auto& cp : c) coefficients.push_back(cp[i]);
        x[i] = J(std::move(coefficients));
      }
      return x;
    };
    const Vec<J> Q = curve(q), Qd = curve(qd);
    Vec<J> U(u.size());
    for (Eigen::Index i = 0; i < u.size(); ++i) U[i] = J(u[i]);
    const Mat<J> M = mass(Q), A = rows(Q);
    const Vec<J> Y = applied_force(J(std::vector<S>{t0, S(1)}), Q, Qd, U), C = coriolis(Q, Qd), N = potential_force(Q);
    const std::size_t order = std::max(q.size(), qd.size());
    ModelJet<S> m;
    for (std::size_t p = 0; p < order; ++p) {
      m.M.push_back(coefficient(M, p));
      m.A.push_back(coefficient(A, p));
      Vec<S> f(n());
      for (Eigen::Index i = 0; i < n(); ++i) f[i] = Y[i][p] - C[i][p] - N[i][p];
      m.f.push_back(std::move(f));
    }
    return m;
  }

 private:
  using D1 = Dual<S>;
  using D2 = Dual<Dual<S>>;
  Eigen::Index k() const { return static_cast<Eigen::Index>(constraints().size()); }
  static Eigen::Index idx(std::size_t i) { return static_cast<Eigen::Index>(i); }
  template <class T> Vec<T> unit(Eigen::Index j) const {
    Vec<T> e(n());
    for (Eigen::Index i = 0; i < n(); ++i) e[i] = T(i == j ? 1 : 0);
    return e;
  }
  template <class T> static std::vector<T> plain(const Vec<T>& v) { return std::vector<T>(v.data(), v.data() + v.size()); }
  template <class T> static Mat<S> coefficient(const Mat<Jet<T>>& m, std::size_t p) {
    Mat<S> c(m.rows(), m.cols());
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) c(i, j) = m(i, j)[p];
    return c;
  }
  /// g(q + ε v) as a dual: .v the value, .d the directional derivative along v.
  template <class T, class G> Dual<T> directional(const Vec<T>& q, const Vec<T>& v, G&& g) const {
    std::vector<Dual<T>> y;
    for (Eigen::Index i = 0; i < q.size(); ++i) y.push_back(Dual<T>{q[i], v[i]});
    return g(y);
  }
  /// d²/dε² g(q + ε v) at ε = 0 = vᵀ ∇²g v.
  template <class G> S second_along(const Vec<S>& q, const Vec<S>& v, G&& g) const {
    std::vector<D2> y;
    for (Eigen::Index i = 0; i < q.size(); ++i) y.push_back(D2{D1{q[i], v[i]}, D1{v[i], S(0)}});
    return g(y).d.d;
  }

  F f_;
};

}  // namespace rbhd
