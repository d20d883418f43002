// rbhd — a model from a model file's expressions, for any floating or exact scalar. Everything a model
// must not be trusted to supply by hand is derived by forward-mode AD (rbhd/model/dual.hpp):
//   A_k = ∂a_k/∂q (n directional derivatives), Ȧ_k qd = qdᵀ ∇²a_k qd (one nested dual along qd),
//   Ȧ_i qd = Σ_j (∂A_ij/∂q · qd) qd_j for tangential rows, N = ∂V/∂q, and the Coriolis term
//   C(q, qd) qd = Ṁ qd − ½ ∂/∂q (qdᵀ M qd)   (from the Christoffel symbols of M).
#pragma once

#include "rbhd/io/model_file.hpp"
#include "rbhd/model/dual.hpp"

namespace rbhd {

template <class S> class ExpressionModel {
 public:
  using Scalar = S;
  static constexpr bool constant_along_flow = false;

  explicit ExpressionModel(ModelSpec spec) : spec_(std::move(spec)) {
    for (const auto& v : spec_.parameter_values) params_.push_back(parse_scalar<S>(v));
  }

  const ModelSpec& spec() const { return spec_; }
  Eigen::Index n() const { return spec_.n(); }
  Eigen::Index inputs() const { return spec_.p(); }
  const ConstraintSet& constraints() const { return spec_.K; }
  SlidingFriction sliding_friction() const { return spec_.sliding; }
  S friction(std::size_t i) const { return spec_.friction[i].template evaluate<S>(at(zero(), zero(), zero_u(), S(0))); }

  Mat<S> mass(const Vec<S>& q) const {
    const auto a = at(q, zero(), zero_u(), S(0));
    Mat<S> M(n(), n());
    for (Eigen::Index i = 0; i < n(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j) M(i, j) = entry(i, j).template evaluate<S>(a);
    return M;
  }
  Vec<S> gaps(const Vec<S>& q) const {
    const auto a = at(q, zero(), zero_u(), S(0));
    Vec<S> g(k());
    for (std::size_t i = 0; i < spec_.K.size(); ++i) g[idx(i)] = spec_.gap[spec_.K.alpha(i)].template evaluate<S>(a);
    return g;
  }
  Mat<S> rows(const Vec<S>& q) const {
    Mat<S> A(k(), n());
    const auto a = at(q, zero(), zero_u(), S(0));
    for (std::size_t i = 0; i < spec_.K.size(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j)
        A(idx(i), j) = spec_.K.is_normal(i) ? along(spec_.gap[i], q, unit(j)).d
                                            : spec_.row[i][static_cast<std::size_t>(j)].template evaluate<S>(a);
    return A;
  }
  Vec<S> rows_dot_qd(const Vec<S>& q, const Vec<S>& qd) const {
    Vec<S> r(k());
    for (std::size_t i = 0; i < spec_.K.size(); ++i) {
      if (spec_.K.is_normal(i)) {
        r[idx(i)] = second_along(spec_.gap[i], q, qd);
        continue;
      }
      S s(0);
      for (Eigen::Index j = 0; j < n(); ++j) s += along(spec_.row[i][static_cast<std::size_t>(j)], q, qd).d * qd[j];
      r[idx(i)] = s;
    }
    return r;
  }
  Vec<S> coriolis(const Vec<S>& q, const Vec<S>& qd) const {
    Mat<S> Mdot(n(), n());
    for (Eigen::Index i = 0; i < n(); ++i)
      for (Eigen::Index j = 0; j < n(); ++j) Mdot(i, j) = along(entry(i, j), q, qd).d;
    Vec<S> c = Mdot * qd;
    for (Eigen::Index l = 0; l < n(); ++l) {  // ½ qdᵀ (∂M/∂q_l) qd
      S s(0);
      for (Eigen::Index i = 0; i < n(); ++i)
        for (Eigen::Index j = 0; j < n(); ++j) s += qd[i] * along(entry(i, j), q, unit(l)).d * qd[j];
      c[l] -= s / S(2);
    }
    return c;
  }
  S potential(const Vec<S>& q) const { return spec_.potential.template evaluate<S>(at(q, zero(), zero_u(), S(0))); }
  Vec<S> potential_force(const Vec<S>& q) const {
    Vec<S> N(n());
    for (Eigen::Index j = 0; j < n(); ++j) N[j] = along(spec_.potential, q, unit(j)).d;
    return N;
  }
  Vec<S> applied_force(const S& t, const Vec<S>& q, const Vec<S>& qd, const Vec<S>& u) const {
    const auto a = at(q, qd, u, t);
    Vec<S> Y(n());
    for (Eigen::Index i = 0; i < n(); ++i) Y[i] = spec_.forces[static_cast<std::size_t>(i)].template evaluate<S>(a);
    return Y;
  }

 private:
  using D1 = Dual<S>;
  using D2 = Dual<Dual<S>>;
  Eigen::Index k() const { return static_cast<Eigen::Index>(spec_.K.size()); }
  static Eigen::Index idx(std::size_t i) { return static_cast<Eigen::Index>(i); }
  const Expression& entry(Eigen::Index i, Eigen::Index j) const {
    return spec_.mass[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  }
  Vec<S> zero() const { return Vec<S>::Zero(n()); }
  Vec<S> zero_u() const { return Vec<S>::Zero(inputs()); }
  Vec<S> unit(Eigen::Index j) const { return Vec<S>::Unit(n(), j); }

  /// The arguments of names() for (q, qd, u, t); parameters are constants.
  std::vector<S> at(const Vec<S>& q, const Vec<S>& qd, const Vec<S>& u, const S& t) const {
    std::vector<S> v;
    v.reserve(static_cast<std::size_t>(2 * n() + inputs()) + params_.size() + 1);
    for (Eigen::Index i = 0; i < q.size(); ++i) v.push_back(q[i]);
    for (Eigen::Index i = 0; i < qd.size(); ++i) v.push_back(qd[i]);
    for (Eigen::Index i = 0; i < u.size(); ++i) v.push_back(u[i]);
    v.insert(v.end(), params_.begin(), params_.end());
    v.push_back(t);
    return v;
  }
  /// The arguments as T with q perturbed: q_i ↦ seed(i), every other argument constant.
  template <class T, class Seed> std::vector<T> perturbed(const Seed& seed) const {
    std::vector<T> v;
    v.reserve(static_cast<std::size_t>(2 * n() + inputs()) + params_.size() + 1);
    for (Eigen::Index i = 0; i < n(); ++i) v.push_back(seed(i));
    for (Eigen::Index i = 0; i < n() + inputs(); ++i) v.push_back(lift<T>(S(0)));
    for (const auto& p : params_) v.push_back(lift<T>(p));
    v.push_back(lift<T>(S(0)));
    return v;
  }
  /// e(q + ε v) as a dual: .v the value, .d the directional derivative along v.
  D1 along(const Expression& e, const Vec<S>& q, const Vec<S>& v) const {
    return e.template evaluate<D1>(perturbed<D1>([&](Eigen::Index i) { return D1{q[i], v[i]}; }));
  }
  /// d²/dε² e(q + ε v) at ε = 0 = vᵀ ∇²e v.
  S second_along(const Expression& e, const Vec<S>& q, const Vec<S>& v) const {
    return e.template evaluate<D2>(perturbed<D2>([&](Eigen::Index i) { return D2{D1{q[i], v[i]}, D1{v[i], S(0)}}; })).d.d;
  }

  ModelSpec spec_;
  std::vector<S> params_;
};

template <class S> PolyhedralModel<S> polyhedral_model(const ModelSpec& spec) {
  RBHD_DEMAND(spec.polyhedral());
  const ExpressionModel<S> e(spec);
  const Eigen::Index n = e.n(), p = e.inputs();
  const Vec<S> zero = Vec<S>::Zero(n), u0 = Vec<S>::Zero(p);
  Mat<S> C = e.rows(zero);
  Vec<S> d = e.gaps(zero);
  Vec<S> mu(C.rows());
  for (std::size_t i = 0; i < spec.K.size(); ++i) mu[static_cast<Eigen::Index>(i)] = e.friction(i);
  const Vec<S> Y0 = e.applied_force(S(0), zero, zero, u0) - e.potential_force(zero);
  Mat<S> G(n, p);
  for (Eigen::Index j = 0; j < p; ++j)
    G.col(j) = e.applied_force(S(0), zero, zero, Vec<S>(Vec<S>::Unit(p, j))) - e.applied_force(S(0), zero, zero, u0);
  return PolyhedralModel<S>(spec.K, e.mass(zero), C, d, mu, Y0, spec.sliding, G);
}

}  // namespace rbhd
