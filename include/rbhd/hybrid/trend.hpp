// rbhd — trending orders from Taylor jets (docs/conventions.md §5), for models that vary along the flow.
//
// The non-impulsive guard tests quantities g(t) along a candidate's flow with ⪰ and ≻: g ≻ 0 iff
// the first non-zero of (g, ġ, g̈, …) is positive, g ⪰ 0 iff not −g ≻ 0. The Taylor coefficients
// g_p = g⁽ᵖ⁾(0)/p! have the derivatives' signs, so the tests read the coefficients. The quantities:
//   - U_J(λ_J(t)) ⪰ 0, face by face (rbhd/hybrid/contact.hpp, for_each_face): coefficient p is the
//     face at λ_p;
//   - σ_k w_k(t) ≻ 0 for the separating rows, w(t) = A(q(t)) qd(t): w_k(0) = 0 for the rows of I_FA,
//     so the order-p trend is coefficient p + 1 (p = 0: A_k q̈ + Ȧ_k qd, the order-0 test).
//
// The jet of the flow of (J, s) solves, order by order, with a = q̈, v = qd and the model's Taylor
// coefficients M_j, f_j, A_j, B_j along the curve (Snapshot::along):
//   Σ_{j≤p} M_j a_{p−j} = f_p + Σ_{j≤p} B_j λ_{p−j}                   (M q̈ = f + B_J λ_J),
//   A_{J,0} a_p = −(p + 1) Σ_{1≤j≤p+1} A_{J,j} v_{p+1−j}               (coefficient p + 1 of A_J qd ≡ 0),
//   v_{p+1} = a_p / (p + 1),  q_{p+2} = v_{p+1} / (p + 2).
// Every order is the order-0 contact system (M_0, A_{J,0}, B_0) with another right-hand side, so it
// is solved by the same matrix and tolerance rule (detail::solve_forces), and it needs the force of
// order 0 to be unique. Order 0 is the contact system of the snapshot itself, so the jet's first
// entries are the guard's order-0 values.
#pragma once

#include "rbhd/hybrid/contact.hpp"

#include <vector>

namespace rbhd {

/// The order to which the guard reads trends unless told otherwise.
inline constexpr int default_trend_order = 6;

/// The Taylor jet of the flow of a contact system, to order P.
template <class S> struct FlowJet {
  std::vector<Vec<S>> q;               ///< q_p, p = 0 … P + 2: the motion q(t) = Σ q_p tᵖ + O(t^{P+3})
  std::vector<Vec<S>> qd;              ///< v_p, p = 0 … P + 1
  std::vector<Vec<S>> force;           ///< λ_p, p = 0 … P (J's order)
  std::vector<S> force_scale;          ///< the tolerance scale of λ_p
  std::vector<Vec<S>> velocity;        ///< w_p, p = 0 … P + 1: A(q(t)) qd(t), one entry per constraint
  std::vector<Vec<S>> velocity_scale;  ///< the tolerance scale of each entry of w_p
};

/// The jet of the flow of `sys` (non-impulsive, with a unique force) from the snapshot, to `order`.
/// Requires x.along (a model that varies along the flow).
template <class S> FlowJet<S> flow_jet(const Snapshot<S>& x, const ContactSystem<S>& sys, int order);

/// What the ⪰ / ≻ tests of one candidate give when read to a stated order.
struct TrendDecision {
  bool holds = true;    ///< every ⪰ quantity ⪰ 0 and every ≻ quantity ≻ 0
  bool decided = true;  ///< false iff that hinges on a quantity that is still zero at `order`
  int order = 0;        ///< the highest order read (where the last deciding quantity became non-zero)
};

/// The trends along the flow of `sys` of U_J(λ_J) ⪰ 0 and, for the separating rows (k, σ), of
/// σ w_k ≻ 0 (`strict`) or σ w_k ⪰ 0 (`weak`), read to `order` (docs/conventions.md §5). A quantity zero to the
/// last order counts as ⪰ 0 and not ≻ 0, and makes the decision `decided = false` unless another
/// quantity already fails.
template <class S>
TrendDecision decide_by_trends(const Snapshot<S>& x, const ContactSystem<S>& sys,
                               const std::vector<std::pair<Eigen::Index, S>>& strict,
                               const std::vector<std::pair<Eigen::Index, S>>& weak, int order);

}  // namespace rbhd
