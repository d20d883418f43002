#include "rbhd/hybrid/contact.hpp"

namespace rbhd {

Mode sliding_rows(const ConstraintSet& K, Mode J, SlidingFriction sliding) {
  if (sliding == SlidingFriction::none) return Mode();
  Mode r;
  for (auto i : K.tangentials().minus(J).indices())
    if (J.contains(K.alpha(i))) r = r.with(i);
  return r;
}

}  // namespace rbhd
