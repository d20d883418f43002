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
#include "rbhd/model/model.hpp"

#include <vector>

namespace rbhd {

/// What a LagrangianModel needs from its functions F, for T = S and (nested) duals of S, with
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

  Mat<S> mass(const Vec<S>& q) const {
    const auto x = plain(q);
    Mat<S> M(n(), n());
    for (Eigen::Index i = 0; i < n(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j) M(i, j) = f_.template mass<S>(i, j, x);
    return M;
  }
  S potential(const Vec<S>& q) const { return f_.template potential<S>(plain(q)); }
  Vec<S> gaps(const Vec<S>& q) const {
    const auto x = plain(q);
    Vec<S> g(k());
    for (std::size_t i = 0; i < constraints().size(); ++i) g[idx(i)] = f_.template gap<S>(constraints().alpha(i), x);
    return g;
  }
  Mat<S> rows(const Vec<S>& q) const {
    const auto x = plain(q);
    Mat<S> A(k(), n());
    for (std::size_t i = 0; i < constraints().size(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j)
        A(idx(i), j) = constraints().is_normal(i)
                           ? along(q, unit(j), [&](const auto& y) { return f_.template gap<D1>(i, y); }).d
                           : f_.template row<S>(i, j, x);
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
        s += along(q, qd, [&](const auto& y) { return f_.template row<D1>(i, j, y); }).d * qd[j];
      r[idx(i)] = s;
    }
    return r;
  }
  Vec<S> coriolis(const Vec<S>& q, const Vec<S>& qd) const {
    Vec<S> c = Vec<S>::Zero(n());
    for (Eigen::Index i = 0; i < n(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j) {
        const S dM_along_qd = along(q, qd, [&](const auto& y) { return f_.template mass<D1>(i, j, y); }).d;
        c[i] += dM_along_qd * qd[j];  // Ṁ qd
      }
    for (Eigen::Index l = 0; l < n(); ++l)  // − ½ qdᵀ (∂M/∂q_l) qd
      for (Eigen::Index i = 0; i < n(); ++i)
        for (Eigen::Index j = 0; j < n(); ++j)
          c[l] -= qd[i] * along(q, unit(l), [&](const auto& y) { return f_.template mass<D1>(i, j, y); }).d * qd[j] / S(2);
    return c;
  }
  Vec<S> potential_force(const Vec<S>& q) const {
    Vec<S> N(n());
    for (Eigen::Index j = 0; j < n(); ++j) N[j] = along(q, unit(j), [&](const auto& y) { return f_.template potential<D1>(y); }).d;
    return N;
  }
  Vec<S> applied_force(const S& t, const Vec<S>& q, const Vec<S>& qd, const Vec<S>& u) const {
    const auto x = plain(q), v = plain(qd), w = plain(u);
    Vec<S> Y(n());
    for (Eigen::Index i = 0; i < n(); ++i) Y[i] = f_.template force<S>(i, t, x, v, w);
    return Y;
  }

 private:
  using D1 = Dual<S>;
  using D2 = Dual<Dual<S>>;
  Eigen::Index k() const { return static_cast<Eigen::Index>(constraints().size()); }
  static Eigen::Index idx(std::size_t i) { return static_cast<Eigen::Index>(i); }
  Vec<S> unit(Eigen::Index j) const { return Vec<S>::Unit(n(), j); }
  static std::vector<S> plain(const Vec<S>& v) { return std::vector<S>(v.data(), v.data() + v.size()); }
  /// g(q + ε v) as a dual: .v the value, .d the directional derivative along v.
  template <class G> D1 along(const Vec<S>& q, const Vec<S>& v, G&& g) const {
    std::vector<D1> y;
    for (Eigen::Index i = 0; i < q.size(); ++i) y.push_back(D1{q[i], v[i]});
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
