#pragma once

#include "rbhd/hybrid/scope.hpp"

namespace rbhd {

template <class S> Mode touching(const Snapshot<S>& x) {
  Mode T;
  for (auto k : x.constraints().normals().indices())
    if (x.touching(k)) T = T.with(k);
  return T;
}

template <class S> bool impact(const Snapshot<S>& x) {
  for (auto k : touching(x).indices())
    if (x.velocity_sign(k) < 0) return true;
  return false;
}

template <class S> Mode scope_iv(const Snapshot<S>& x) { return x.constraints().over_normals(touching(x)); }

template <class S> Mode scope_fa(const Snapshot<S>& x) {
  const ConstraintSet& K = x.constraints();
  Mode s;
  for (auto i : scope_iv(x).indices())
    if (x.velocity_sign(i) == 0 && x.velocity_sign(K.alpha(i)) == 0) s = s.with(i);
  return s;
}

}  // namespace rbhd
