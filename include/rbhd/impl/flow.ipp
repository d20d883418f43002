#pragma once

#include "rbhd/hybrid/flow.hpp"

namespace rbhd {

namespace detail {
template <class S> Slip default_slip(const Snapshot<S>& x, Mode J, const Slip& given) {
  Slip s = given;
  for (auto i : sliding_rows(x.constraints(), J, x.sliding).indices())
    if (!s.count(i)) {
      const int v = x.velocity_sign(i);
      RBHD_THROW_UNLESS(v != 0, "slip_required",
                        "tangential constraint '" << x.constraints()[i].name << "' slides with zero velocity in mode "
                                                  << x.constraints().label(J) << "; give its slip direction");
      s[i] = v;
    }
  return s;
}
}  // namespace detail

template <class S> FlowResult<S> flow(const Snapshot<S>& x, Mode J, const Slip& slip) {
  detail::require_in_domain(x, J);
  const ContactSystem<S> sys = contact_system(x, J, detail::default_slip(x, J, slip), Case::non_impulsive);
  RBHD_THROW_UNLESS(sys.force.consistent, "singular_constraints",
                    "the constraint equations of mode " << x.constraints().label(J) << " have no solution");
  FlowResult<S> r;
  r.mode = J;
  r.slip = sys.slip;
  r.lambda = admissible_witness(x, sys).first;
  r.qdd = sys.motion(r.lambda);
  r.U = admissibility(x, sys.rows, r.lambda);
  r.motion_unique = sys.motion_unique;
  r.force_unique = sys.force.unique();
  // Invariant: the motion meets A_J q̈ + Ȧ_J qd = 0.
  for (std::size_t k = 0; k < sys.rows.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(sys.rows[k]);
    const S v = x.A.row(row).dot(r.qdd) + x.Adot_qd[row];
    RBHD_ASSERT(Tolerance<S>::is_zero(v, S(dot_scale<S>(x.A.row(row).transpose(), r.qdd) +
                                            separation_scale(x, row, sys.motion_terms, x.Adot_qd[row]))));
  }
  return r;
}

}  // namespace rbhd
