#pragma once

#include "rbhd/hybrid/flow.hpp"
#include "rbhd/hybrid/reset.hpp"

namespace rbhd {

template <class S> ResetResult<S> reset(const Snapshot<S>& x, Mode I, Mode J, const Slip& slip) {
  const ConstraintSet& K = x.constraints();
  detail::require_in_domain(x, I);
  RBHD_THROW_UNLESS(J.subset_of(K.all()) && K.alpha_closed(J), "not_a_mode",
                    "target mode " << K.label(J) << " contains a tangential row without its normal");
  for (auto k : K.alpha(J).indices())
    RBHD_THROW_UNLESS(x.touching(k), "state_not_in_domain",
                      "reset into " << K.label(J) << " needs a_" << K[k].name << " = 0, it is " << to_string(S(x.gap[static_cast<Eigen::Index>(k)])));
  const ContactSystem<S> sys = contact_system(x, J, detail::default_slip(x, J, slip), Case::impulsive);
  RBHD_THROW_UNLESS(sys.force.consistent, "singular_constraints",
                    "the impact equations of mode " << K.label(J) << " have no solution");
  ResetResult<S> r;
  r.q = x.q;
  r.slip = sys.slip;
  r.impulse = admissible_witness(x, sys).first;
  r.qd = sys.motion(r.impulse);
  r.motion_unique = sys.motion_unique;
  r.force_unique = sys.force.unique();
  for (auto k : J.indices()) {  // invariant: A_J qd⁺ = 0
    const auto row = static_cast<Eigen::Index>(k);
    RBHD_ASSERT(Tolerance<S>::is_zero(x.A.row(row).dot(r.qd), S(dot_scale<S>(x.A.row(row).transpose(), r.qd) +
                                                                   separation_scale(x, row, sys.motion_terms, S(0)))));
  }
  return r;
}

}  // namespace rbhd
