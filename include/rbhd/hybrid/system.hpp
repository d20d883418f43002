// rbhd — the hybrid system H = (𝒥, Γ, D, F, G, R) of a polyhedral model (chapter §1), in one object:
// 𝒥 and Γ are computed once; D, F, G and R are the free functions of the component headers.
#pragma once

#include "rbhd/hybrid/achievable.hpp"
#include "rbhd/hybrid/domain.hpp"
#include "rbhd/hybrid/flow.hpp"
#include "rbhd/hybrid/guard.hpp"
#include "rbhd/hybrid/modes.hpp"
#include "rbhd/hybrid/reset.hpp"
#include "rbhd/hybrid/scope.hpp"
#include "rbhd/hybrid/transitions.hpp"

namespace rbhd {

template <class S> struct HybridSystem {
  explicit HybridSystem(PolyhedralModel<S> m) : model(std::move(m)), J(modes(model)), Gamma(transitions(J.list())) {}

  PolyhedralModel<S> model;
  ModeSet<S> J;                    ///< 𝒥 (1)
  std::vector<Transition> Gamma;   ///< Γ (2)

  DomainReport<S> D(Mode I, const State<S>& x) const { return domain(model, I, x); }                            ///< (3)
  FlowResult<S> F(Mode I, const State<S>& x, const Input<S>& in = {}) const { return flow(model, I, x, in); }    ///< (4)
  GuardResult<S> G(Mode I, const State<S>& x, const Input<S>& in = {}) const { return guard(model, I, x, in); } ///< (5)–(8)
  ResetResult<S> R(Mode I, Mode Jn, const State<S>& x) const { return reset(model, I, Jn, x); }                 ///< (9)
  AchievableSet<S> achievable_transitions(const Input<S>& in = {}) const { return achievable(model, in); }      ///< Γ̃
};

}  // namespace rbhd
