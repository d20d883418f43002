#pragma once

#include "rbhd/model/polyhedral.hpp"
#include "rbhd/solve/linear.hpp"

namespace rbhd {

template <class S>
PolyhedralModel<S>::PolyhedralModel(ConstraintSet K, Mat<S> mass, Mat<S> rows, Vec<S> offsets,
                                    Vec<S> friction, Vec<S> force, SlidingFriction sliding, Mat<S> input)
    : K_(std::move(K)), M_(std::move(mass)), C_(std::move(rows)), G_(std::move(input)), d_(std::move(offsets)),
      mu_(std::move(friction)), Y0_(std::move(force)), sliding_(sliding) {
  const auto n = M_.rows();
  const auto k = static_cast<Eigen::Index>(K_.size());
  RBHD_THROW_UNLESS(n > 0 && M_.cols() == n, "dimension_mismatch",
                    "mass matrix is " << M_.rows() << "×" << M_.cols() << ", it must be square and non-empty");
  RBHD_THROW_UNLESS(C_.rows() == k && C_.cols() == n, "dimension_mismatch",
                    "constraint rows are " << C_.rows() << "×" << C_.cols() << ", expected " << k << "×" << n);
  RBHD_THROW_UNLESS(d_.size() == k, "dimension_mismatch", "gap offsets have " << d_.size() << " entries, expected " << k);
  if (mu_.size() == 0) mu_ = Vec<S>::Zero(k);
  if (Y0_.size() == 0) Y0_ = Vec<S>::Zero(n);
  if (G_.rows() == 0 && G_.cols() == 0) G_ = Mat<S>::Identity(n, n);
  RBHD_THROW_UNLESS(G_.rows() == n, "dimension_mismatch", "input matrix has " << G_.rows() << " rows, expected " << n);
  RBHD_THROW_UNLESS(mu_.size() == k, "dimension_mismatch", "friction has " << mu_.size() << " entries, expected " << k);
  RBHD_THROW_UNLESS(Y0_.size() == n, "dimension_mismatch", "force has " << Y0_.size() << " entries, expected " << n);
  RBHD_THROW_UNLESS(is_symmetric_positive_definite<S>(M_), "model_invalid",
                    "mass matrix is not symmetric positive definite");
  Minv_ = spd_inverse<S>(M_);
  for (std::size_t i = 0; i < K_.size(); ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    RBHD_THROW_UNLESS(!(mu_[ii] < S(0)), "model_invalid",
                      "constraint '" << K_[i].name << "' has a negative friction coefficient " << to_string(mu_[ii]));
    if (K_.is_normal(i)) {
      RBHD_THROW_UNLESS(mu_[ii] == S(0), "model_invalid",
                        "normal constraint '" << K_[i].name << "' carries a friction coefficient; give it to a tangential row");
    }
    bool zero_row = true;
    for (Eigen::Index j = 0; j < n; ++j) {
      RBHD_THROW_UNLESS(!is_not_finite(S(C_(ii, j))), "not_a_number", "row of '" << K_[i].name << "' is not finite");
      zero_row = zero_row && C_(ii, j) == S(0);
    }
    RBHD_THROW_UNLESS(!zero_row, "model_invalid", "constraint '" << K_[i].name << "' has a zero row");
  }
}

template <class S> Vec<S> PolyhedralModel<S>::gaps(const Vec<S>& q) const {
  Vec<S> a(C_.rows());
  for (std::size_t i = 0; i < K_.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(K_.alpha(i));
    a[static_cast<Eigen::Index>(i)] = C_.row(k).dot(q) + d_[k];
  }
  return a;
}

}  // namespace rbhd
