#pragma once

#include "rbhd/hybrid/domain.hpp"

namespace rbhd {

template <class S> DomainReport<S> domain(const Snapshot<S>& x, Mode I) {
  const ConstraintSet& K = x.constraints();
  RBHD_THROW_UNLESS(I.subset_of(K.all()), "not_a_mode", "mode names a constraint outside K");
  DomainReport<S> r;
  for (std::size_t k = 0; k < K.size(); ++k) {
    const S a = x.gap[static_cast<Eigen::Index>(k)];
    if (K.is_normal(k) && (I.contains(k) ? !x.touching(k) : (a < S(0) && !x.touching(k))))
      r.violations.push_back({k, DomainViolation<S>::Kind::gap, a});
    if (I.contains(k) && x.velocity_sign(k) != 0)
      r.violations.push_back({k, DomainViolation<S>::Kind::velocity, x.velocity(k)});
  }
  r.in_domain = r.violations.empty();
  return r;
}

namespace detail {
template <class S> void require_in_domain(const Snapshot<S>& x, Mode I) {
  const ConstraintSet& K = x.constraints();
  RBHD_THROW_UNLESS(I.subset_of(K.all()) && K.alpha_closed(I), "not_a_mode",
                    "mode " << K.label(I) << " contains a tangential row without its normal (α(I) ⊄ I)");
  const DomainReport<S> d = domain(x, I);
  if (d.in_domain) return;
  std::ostringstream s;
  s << "state is not in D_" << K.label(I) << ":";
  for (const auto& v : d.violations)
    s << " " << (v.kind == DomainViolation<S>::Kind::gap ? "a_" : "A qd of ") << K[v.constraint].name << " = "
      << to_string(v.value) << ";";
  throw Error("state_not_in_domain", s.str());
}
}  // namespace detail

}  // namespace rbhd
