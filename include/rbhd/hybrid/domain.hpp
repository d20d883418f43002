// rbhd — domains D_I (chapter eq. 3): a_{K_n}(q) ≥ 0, a_{I_n}(q) = 0, A_I qd = 0.
#pragma once

#include "rbhd/model/model.hpp"

#include <vector>

namespace rbhd {

template <class S> struct DomainViolation {
  std::size_t constraint;
  enum class Kind { gap, velocity } kind;
  S value;  ///< a_k(q) (gap) or A_i qd (velocity)
};

template <class S> struct DomainReport {
  bool in_domain = true;
  std::vector<DomainViolation<S>> violations;  ///< every violated condition of (3), in K's order
};

/// Membership of the snapshot's state in D_I, with each violated condition of (3).
template <class S> DomainReport<S> domain(const Snapshot<S>& x, Mode I);

template <Model Mdl>
DomainReport<typename Mdl::Scalar> domain(const Mdl& m, Mode I, const State<typename Mdl::Scalar>& x) {
  return domain(snapshot(m, x), I);
}

namespace detail {
/// Throws not_a_mode unless α(I) ⊆ I, and state_not_in_domain (naming each violation) unless x ∈ D_I.
template <class S> void require_in_domain(const Snapshot<S>& x, Mode I);
}  // namespace detail

}  // namespace rbhd
