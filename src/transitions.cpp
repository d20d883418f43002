// Γ (chapter eq. 2), rbhd/hybrid/transitions.hpp.
#include "rbhd/hybrid/transitions.hpp"

#include <algorithm>

namespace rbhd {

std::vector<Transition> transitions(const std::vector<Mode>& modes) {
  std::vector<Transition> r;
  for (Mode I : modes)
    for (Mode J : modes)
      if (I != J && std::find(modes.begin(), modes.end(), I | J) != modes.end()) r.push_back({I, J});
  return r;
}

}  // namespace rbhd
