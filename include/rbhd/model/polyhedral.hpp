// rbhd — polyhedral models: constant SPD M, affine gaps a_k(q) = c_k·q + d_k, constant velocity rows
// for tangential constraints, and the applied force Y = Y₀ + G u (u ∈ Rᵖ, constant along a flow).
// C = 0, N = 0, Ȧ = 0, so every quantity a guard decides is constant along a flow (docs/conventions.md §5).
#pragma once

#include "rbhd/model/model.hpp"

namespace rbhd {

template <class S> class PolyhedralModel {
 public:
  using Scalar = S;
  static constexpr bool constant_along_flow = true;

  /// `rows` is |K| × n: row k is c_k for a normal (its gap is c_k·q + d_k) and the velocity row A_i
  /// for a tangential. `offsets` holds d_k (ignored for tangentials), `friction` μ_i (|K|, 0 for
  /// normals). `force` is Y₀ (empty: 0), `input` the n × p matrix G (empty: the identity, p = n).
  /// Throws model_invalid or dimension_mismatch with the values.
  PolyhedralModel(ConstraintSet K, Mat<S> mass, Mat<S> rows, Vec<S> offsets, Vec<S> friction = {},
                  Vec<S> force = {}, SlidingFriction sliding = SlidingFriction::coulomb, Mat<S> input = {});

  Eigen::Index n() const { return M_.rows(); }
  Eigen::Index inputs() const { return G_.cols(); }
  const ConstraintSet& constraints() const { return K_; }
  Mat<S> mass(const Vec<S>&) const { return M_; }
  const Mat<S>& mass_inverse(const Vec<S>&) const { return Minv_; }
  Vec<S> coriolis(const Vec<S>&, const Vec<S>&) const { return Vec<S>::Zero(n()); }
  Vec<S> potential_force(const Vec<S>&) const { return Vec<S>::Zero(n()); }
  Vec<S> applied_force(const S&, const Vec<S>&, const Vec<S>&, const Vec<S>& u) const { return Y0_ + G_ * u; }
  Vec<S> gaps(const Vec<S>& q) const;
  Mat<S> rows(const Vec<S>&) const { return C_; }
  Vec<S> rows_dot_qd(const Vec<S>&, const Vec<S>&) const { return Vec<S>::Zero(C_.rows()); }
  S friction(std::size_t i) const { return mu_[static_cast<Eigen::Index>(i)]; }
  SlidingFriction sliding_friction() const { return sliding_; }

  const Mat<S>& gap_matrix() const { return C_; }
  const Vec<S>& gap_offsets() const { return d_; }
  const Vec<S>& constant_force() const { return Y0_; }
  const Mat<S>& input_matrix() const { return G_; }

  /// The same model in another scalar (Pinocchio's cast habit).
  template <class T> PolyhedralModel<T> cast() const {
    return PolyhedralModel<T>(K_, mat_cast<T>(M_), mat_cast<T>(C_), vec_cast<T>(d_), vec_cast<T>(mu_),
                              vec_cast<T>(Y0_), sliding_, mat_cast<T>(G_));
  }

 private:
  ConstraintSet K_;
  Mat<S> M_, C_, G_, Minv_;
  Vec<S> d_, mu_, Y0_;
  SlidingFriction sliding_;
};

}  // namespace rbhd
