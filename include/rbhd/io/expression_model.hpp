// rbhd — a model from a model file: a LagrangianModel (rbhd/model/lagrangian.hpp) whose functions are
// the file's expressions, evaluated in any scalar or dual; AD derives A, Ȧ qd, C qd and N, and the
// tangential rows of a contact given by a point (docs/model-format.md §9.1).
#pragma once

#include "rbhd/io/model_file.hpp"
#include "rbhd/model/lagrangian.hpp"
#include "rbhd/model/surface.hpp"

namespace rbhd {

/// The functions of a LagrangianModel read from a ModelSpec (parameters read exactly in S).
template <class S> class FileFunctions {
 public:
  FileFunctions(ModelSpec spec) : spec_(std::move(spec)) {  // NOLINT: converts, so ExpressionModel(spec) reads naturally
    for (const auto& v : spec_.parameter_values) params_.push_back(parse_scalar<S>(v));
    for (std::size_t c = 0; c < spec_.point_contacts.size(); ++c) {
      const PointContact& p = spec_.point_contacts[c];
      const auto at = args<S>(zeros<S>(spec_.n()));
      std::vector<S> normal;
      for (const auto& e : p.normal) normal.push_back(e.template evaluate<S>(at));
      frames_.push_back(surface_frame<S>(normal, p.offset.template evaluate<S>(at), p.axis, spec_.source + ": " + p.field + ".surface.normal"));
    }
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
  /// a_k(q); from a point p: ν·p(q) + offset/|n| (the signed distance to the surface, surface.hpp).
  template <class T> T gap(std::size_t k, const std::vector<T>& q) const {
    if (const auto& from = spec_.from_point[k]) {
      const SurfaceFrame<S>& f = frames_[from->contact];
      return T(along(f.normal, spec_.point_contacts[from->contact], q) + lift<T>(f.offset));
    }
    return spec_.gap[k].template evaluate<T>(args(q));
  }
  /// A_ij(q); from a point p: τ_rᵀ ∂p/∂q_j, one directional derivative of τ_r·p along e_j (AD).
  template <class T> T row(std::size_t i, Eigen::Index j, const std::vector<T>& q) const {
    if (const auto& from = spec_.from_point[i]) {
      std::vector<Dual<T>> y;
      for (std::size_t m = 0; m < q.size(); ++m) y.push_back(Dual<T>{q[m], lift<T>(S(static_cast<Eigen::Index>(m) == j ? 1 : 0))});
      return along(frames_[from->contact].tangents[from->tangent - 1], spec_.point_contacts[from->contact], y).d;
    }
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

  /// v·p(q) for a constant vector v (entries that are exactly 0 are skipped).
  template <class T> T along(const std::vector<S>& v, const PointContact& p, const std::vector<T>& q) const {
    const auto a = args(q);
    T s = lift<T>(S(0));
    for (std::size_t d = 0; d < v.size(); ++d)
      if (v[d] != S(0)) s = T(s + lift<T>(v[d]) * p.point[d].template evaluate<T>(a));
    return s;
  }

  ModelSpec spec_;
  std::vector<S> params_;
  std::vector<SurfaceFrame<S>> frames_;  ///< per point contact: ν, τ_r, offset/|n| in S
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
