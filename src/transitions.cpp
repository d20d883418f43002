#include "rbhd/hybrid/modes.hpp"

#include <algorithm>

namespace rbhd {

bool chapter_order(Mode a, Mode b) {
  if (a.size() != b.size()) return a.size() < b.size();
  return a.indices() < b.indices();
}

std::vector<Transition> transitions(const std::vector<Mode>& modes) {
  std::vector<Transition> r;
  for (Mode I : modes)
    for (Mode J : modes)
      if (I != J && std::find(modes.begin(), modes.end(), I | J) != modes.end()) r.push_back({I, J});
  return r;
}

}  // namespace rbhd
