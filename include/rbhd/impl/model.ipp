#pragma once

#include "rbhd/model/model.hpp"
#include "rbhd/solve/linear.hpp"

namespace rbhd::detail {

template <class S> Mat<S> checked_mass_inverse(const Mat<S>& M, const Vec<S>& q) {
  if (const std::string why = spd_failure<S>(M); !why.empty()) {
    std::ostringstream s;
    s << "mass matrix is not symmetric positive definite (" << why << ") at q = (";
    for (Eigen::Index i = 0; i < q.size(); ++i) s << (i ? ", " : "") << to_string<S>(q[i]);
    s << ")";
    throw Error("model_invalid", s.str());
  }
  return spd_inverse<S>(M);
}

}  // namespace rbhd::detail
