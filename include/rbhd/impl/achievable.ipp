#pragma once

#include "rbhd/hybrid/achievable.hpp"
#include "rbhd/impl/modes.ipp"

#include <algorithm>

namespace rbhd {

namespace detail {
/// Embeds a vector of the n velocity variables into the LP's variables (qd, x).
template <class S> Vec<S> on_qd(const Vec<S>& row, Eigen::Index vars) {
  Vec<S> a = Vec<S>::Zero(vars);
  a.head(row.size()) = row;
  return a;
}
}  // namespace detail

template <class S> AchievableSet<S> achievable(const PolyhedralModel<S>& m, const Input<S>& in) {
  const ConstraintSet& K = m.constraints();
  const Eigen::Index n = m.n();
  const ModeSet<S> J_all = modes(m);
  AchievableSet<S> r;
  r.exact = ScalarTraits<S>::is_exact;
  // Configurations where exactly T touches, for each realisable normal set T.
  std::vector<std::pair<Mode, Vec<S>>> touch;
  for (const auto& w : J_all.modes) {
    if (!(w.mode & K.tangentials()).empty()) continue;  // normal sets only
    if (const auto q = detail::touching_lp(m, w.mode, true).solve()) touch.push_back({w.mode, q->x});
  }
  const Snapshot<S> x = snapshot(m, State<S>{J_all.modes.front().q, Vec<S>::Zero(n)}, in);
  const auto row = [&](std::size_t k) -> Vec<S> { return x.A.row(static_cast<Eigen::Index>(k)).transpose(); };
  const Vec<S> no_d = Vec<S>::Zero(x.A.rows());

  for (const auto& wI : J_all.modes) {
    const Mode I = wI.mode;
    std::vector<Mode> found;  // targets J with a witness already
    // Tries one candidate (J, slip) at configuration qT under the velocity conditions `velocity`.
    const auto attempt = [&](Mode J, const Slip& slip, Case c, Mode scope, const Vec<S>& qT,
                             const auto& velocity) {
      if (std::find(found.begin(), found.end(), J) != found.end()) return;
      const ContactSystem<S> sys = contact_system(x, J, slip, c);
      const auto nJ = static_cast<Eigen::Index>(sys.rows.size());
      const Eigen::Index vars = n + nJ;  // (qd, P̂ or λ)
      LinearSystem<S> lp(vars);
      velocity(lp);
      Affine<S> F{Mat<S>::Zero(nJ, vars), Vec<S>::Zero(nJ)};
      F.L.rightCols(nJ) = Mat<S>::Identity(nJ, nJ);
      Affine<S> Mo{Mat<S>::Zero(n, vars), Vec<S>::Zero(n)};
      Mo.L.rightCols(nJ) = sys.W;
      if (c == Case::impulsive) Mo.L.leftCols(n) = Mat<S>::Identity(n, n);  // qd⁺ = qd + W P̂
      else Mo.c = sys.base;                                                  // q̈ = M⁻¹ f + W λ
      for (auto k : sys.rows)  // A_J · motion = 0 (Ȧ = 0 for polyhedral models)
        lp.equal((row(k).transpose() * Mo.L).transpose(), row(k).dot(Mo.c));
      add_admissibility_rows(lp, x, sys.rows, F, S(0));  // variables, not computed values: entries are the scale
      add_separation_rows(lp, x, scope, J, sys.slip, Mo, no_d, S(0));
      if (const auto w = lp.solve()) {
        found.push_back(J);
        r.transitions.push_back({I, J, c, qT, w->x.head(n)});
      }
    };
    for (const auto& [T, qT] : touch) {
      if (!K.alpha(I).subset_of(T)) continue;
      const Mode iv = K.over_normals(T);
      // Impulsive: A_I qd = 0 and some k ∈ T∖I_n with A_k qd < 0; candidates J ⊆ I_IV.
      for (auto k : T.minus(I).indices()) {
        const auto impacting = [&](LinearSystem<S>& lp) {
          for (auto i : I.indices()) lp.equal(detail::on_qd<S>(row(i), lp.variables()), S(0));
          lp.greater(detail::on_qd<S>(Vec<S>(-row(k)), lp.variables()), S(0));
        };
        LinearSystem<S> velocities(n);  // no candidate can succeed if no velocity impacts k
        impacting(velocities);
        if (!velocities.solve()) continue;
        for_each_subset(iv, [&](Mode J) {
          if (J == I || !K.alpha_closed(J)) return;
          detail::for_each_slip(sliding_rows(K, J, x.sliding), {}, [&](const Slip& slip) {
            attempt(J, slip, Case::impulsive, iv, qT, impacting);
          });
        });
      }
      // Non-impulsive: the scope S = I_FA, I ⊆ S ⊆ I_IV, α(S) ⊆ S; candidates J ⊆ S.
      for_each_subset(iv, [&](Mode Sc) {
        if (!I.subset_of(Sc) || !K.alpha_closed(Sc)) return;
        // Tangential rows of S's normals outside S have non-zero velocity of sign σ.
        const Mode signed_rows = K.over_normals(K.alpha(Sc)).minus(Sc);
        detail::for_each_slip(signed_rows, {}, [&](const Slip& sigma) {
          const auto velocity = [&](LinearSystem<S>& lp) {
            for (auto i : Sc.indices()) lp.equal(detail::on_qd<S>(row(i), lp.variables()), S(0));
            for (auto k : T.minus(Sc).indices()) lp.greater(detail::on_qd<S>(row(k), lp.variables()), S(0));
            for (const auto& [i, s] : sigma) lp.greater(detail::on_qd<S>(Vec<S>(S(s) * row(i)), lp.variables()), S(0));
          };
          LinearSystem<S> velocities(n);  // is this scope with these signs realised by some qd?
          velocity(velocities);
          if (!velocities.solve()) return;
          for_each_subset(Sc, [&](Mode J) {
            if (J == I || !K.alpha_closed(J)) return;
            Slip outside;  // sliding rows of J outside S slide with their velocity's sign σ
            for (auto i : sliding_rows(K, J, x.sliding).minus(Sc).indices()) outside[i] = sigma.at(i);
            detail::for_each_slip(sliding_rows(K, J, x.sliding) & Sc, outside, [&](const Slip& slip) {
              attempt(J, slip, Case::non_impulsive, Sc, qT, velocity);
            });
          });
        });
      });
    }
  }
  // Γ's order: by I, then J in 𝒥's order.
  const auto pos = [&](Mode M) { return *J_all.find(M); };
  std::sort(r.transitions.begin(), r.transitions.end(), [&](const auto& a, const auto& b) {
    return pos(a.from) != pos(b.from) ? pos(a.from) < pos(b.from) : pos(a.to) < pos(b.to);
  });
  return r;
}

}  // namespace rbhd
