// rbhd — the transitions Γ (chapter eq. 2): the pairs of modes (I, J), I ≠ J, whose union I ∪ J is a
// mode — neither need contain the other (12 → 14 of the chapter). Which of them some state takes is
// achievable.hpp (Γ̃).
#pragma once

#include "rbhd/core/constraints.hpp"

#include <vector>

namespace rbhd {

struct Transition {
  Mode from, to;
  friend bool operator==(const Transition&, const Transition&) = default;
};

/// Γ = {(I, J) ∈ 𝒥² : I ≠ J, I ∪ J ∈ 𝒥} (eq. 2), ordered by I then J in the order of `modes` (𝒥's).
std::vector<Transition> transitions(const std::vector<Mode>& modes);

}  // namespace rbhd
