// rbhd — a model from a model file: a LagrangianModel (rbhd/model/lagrangian.hpp) whose functions are
// the file's expressions, evaluated in any scalar or dual; AD derives A, Ȧ qd, C qd and N.
#pragma once

#include "rbhd/io/model_file.hpp"
#include "rbhd/model/lagrangian.hpp"

namespace rbhd {

/// The functions of a LagrangianModel read from a ModelSpec (parameters read exactly in S).
template <class S> class FileFunctions {
 public:
  FileFunctions(ModelSpec spec) : spec_(std::move(spec)) {  // NOLINT: converts, so ExpressionModel(spec) reads naturally
    for (const auto& v : spec_.parameter_values) params_.push_back(parse_scalar<S>(v));
  }
  const ModelSpec& spec() const { return spec_; }
  Eigen::Index n() const { return spec_.n(); }
  Eigen::Index inputs() const { return spec_.p(); }
  const ConstraintSet& constraints() const { return spec_.K; }
  SlidingFriction sliding_friction() const { return spec_.sliding; }
  S friction(std::size_t i) const { return spec_.friction[i].template evaluate<S>(args<S>(zeros<S>(spec_.n()))); }

  template <class T> T mass(Eigen::Index i, Eigen::Index j, const std::vector<T>& q) const {
    return spec_.mass[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].template evaluate<T>(args(q));
  }
  template <class T> T potential(const std::vector<T>& q) const { return spec_.potential.template evaluate<T>(args(q)); }
  template <class T> T gap(std::size_t k, const std::vector<T>& q) const { return spec_.gap[k].template evaluate<T>(args(q)); }
  template <class T> T row(std::size_t i, Eigen::Index j, const std::vector<T>& q) const {
    return spec_.row[i][static_cast<std::size_t>(j)].template evaluate<T>(args(q));
  }
  template <class T>
  T force(Eigen::Index i, const T& t, const std::vector<T>& q, const std::vector<T>& qd, const std::vector<T>& u) const {
    return spec_.forces[static_cast<std::size_t>(i)].template evaluate<T>(args(q, &qd, &u, t));
  }

 private:
  template <class T> static std::vector<T> zeros(Eigen::Index n) { return std::vector<T>(static_cast<std::size_t>(n), lift<T>(S(0))); }
  /// The values of names(): q, qd (default 0), u (default 0), the parameters, t.
  template <class T>
  std::vector<T> args(const std::vector<T>& q, const std::vector<T>* qd = nullptr, const std::vector<T>* u = nullptr,
                      const T& t = lift<T>(S(0))) const {
    std::vector<T> v = q;
    v.reserve(static_cast<std::size_t>(2 * n() + inputs()) + params_.size() + 1);
    if (qd) v.insert(v.end(), qd->begin(), qd->end());
    else v.resize(static_cast<std::size_t>(2 * n()), lift<T>(S(0)));
    if (u) v.insert(v.end(), u->begin(), u->end());
    else v.resize(v.size() + static_cast<std::size_t>(inputs()), lift<T>(S(0)));
    for (const auto& p : params_) v.push_back(lift<T>(p));
    v.push_back(t);
    return v;
  }

  ModelSpec spec_;
  std::vector<S> params_;
};

template <class S> using ExpressionModel = LagrangianModel<S, FileFunctions<S>>;

template <class S> PolyhedralModel<S> polyhedral_model(const ModelSpec& spec) {
  RBHD_DEMAND(spec.polyhedral());
  const ExpressionModel<S> e(spec);
  const Eigen::Index n = e.n(), p = e.inputs();
  const Vec<S> zero = Vec<S>::Zero(n), u0 = Vec<S>::Zero(p);
  Vec<S> mu(static_cast<Eigen::Index>(spec.K.size()));
  for (std::size_t i = 0; i < spec.K.size(); ++i) mu[static_cast<Eigen::Index>(i)] = e.friction(i);
  const Vec<S> Y0 = e.applied_force(S(0), zero, zero, u0) - e.potential_force(zero);
  Mat<S> G(n, p);
  for (Eigen::Index j = 0; j < p; ++j)
    G.col(j) = e.applied_force(S(0), zero, zero, Vec<S>(Vec<S>::Unit(p, j))) - e.applied_force(S(0), zero, zero, u0);
  return PolyhedralModel<S>(spec.K, e.mass(zero), e.rows(zero), e.gaps(zero), mu, Y0, spec.sliding, G);
}

}  // namespace rbhd
