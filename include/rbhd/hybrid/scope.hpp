// rbhd — scopes of the guard (chapter eqs. 6–7; docs/conventions.md §5).
#pragma once

#include "rbhd/model/model.hpp"

namespace rbhd {

/// T = {k ∈ K_n : a_k(q) = 0}, the touching normals.
template <class S> Mode touching(const Snapshot<S>& x);

/// Impact iff some k ∈ T has A_k qd < 0 (the "new impact" test of eq. 5).
template <class S> bool impact(const Snapshot<S>& x);

/// I_IV = {i ∈ K : a_{α(i)}(q) = 0} (eq. 6).
template <class S> Mode scope_iv(const Snapshot<S>& x);

/// I_FA = {i ∈ K : a_{α(i)}(q) = 0, A_i qd = 0, A_{α(i)} qd = 0} (eq. 7).
template <class S> Mode scope_fa(const Snapshot<S>& x);

}  // namespace rbhd
