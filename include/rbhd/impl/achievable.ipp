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

/// An LP of achievable() with each row named as the condition it states (for the reasons of `why`).
template <class S> struct NamedSystem {
  LinearSystem<S> lp;
  std::vector<std::string> rows;
  explicit NamedSystem(Eigen::Index vars) : lp(vars) {}
  void name(std::string r) { rows.push_back(std::move(r)); }
};

/// The names of the rows add_admissibility_rows and add_separation_rows add, in their order.
template <class S> void name_candidate_rows(NamedSystem<S>& ns, const Snapshot<S>& x, const ContactSystem<S>& sys, Case c, Mode scope) {
  const ConstraintSet& K = x.constraints();
  const std::string force = std::string(c == Case::impulsive ? "P̂_" : "λ_") + K.label(sys.J);
  for_each_face(x, sys.rows, [&](Eigen::Index a, const S&, Eigen::Index r, const S& cr) {
    const std::string& n = K[sys.rows[static_cast<std::size_t>(r)]].name;
    if (cr == S(0)) ns.name("U_" + n + "(" + force + ") ≥ 0");
    else ns.name("μ_" + n + "·" + K[sys.rows[static_cast<std::size_t>(a)]].name + (cr > S(0) ? " + " : " − ") + n + " of " + force + " ≥ 0");
  });
  for_each_separating_row(x, scope, sys.J, sys.slip, [&](Eigen::Index k, const S& sigma) {
    ns.name(std::string(sigma < S(0) ? "−" : "") + "A_" + K[static_cast<std::size_t>(k)].name +
            (c == Case::impulsive ? " qd⁺" : " q̈") + " > 0");
  });
}
}  // namespace detail

template <class S> AchievableSet<S> achievable(const PolyhedralModel<S>& m, const Input<S>& in, bool why) {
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
  const auto A = [&](std::size_t k) { return "A_" + K[k].name + " qd"; };
  const Vec<S> no_d = Vec<S>::Zero(x.A.rows());
  std::vector<Refutation<S>> refuted;  // with `why`: every combination without a solution

  for (const auto& wI : J_all.modes) {
    const Mode I = wI.mode;
    std::vector<Mode> found;  // targets J with a witness of positive margin already
    std::vector<std::pair<Mode, std::size_t>> boundary;  // targets J with a witness of margin 0 only
    // Tries one candidate (J, slip) at configuration qT under the velocity conditions `velocity`.
    const auto attempt = [&](Mode J, const Slip& slip, Case c, Mode T, Mode scope, const Vec<S>& qT, const auto& velocity) {
      if (std::find(found.begin(), found.end(), J) != found.end()) return;
      const ContactSystem<S> sys = contact_system(x, J, slip, c);
      const auto nJ = static_cast<Eigen::Index>(sys.rows.size());
      const Eigen::Index vars = n + nJ;  // (qd, P̂ or λ)
      detail::NamedSystem<S> ns(vars);
      velocity(ns);
      Affine<S> F{Mat<S>::Zero(nJ, vars), Vec<S>::Zero(nJ)};
      F.L.rightCols(nJ) = Mat<S>::Identity(nJ, nJ);
      Affine<S> Mo{Mat<S>::Zero(n, vars), Vec<S>::Zero(n)};
      Mo.L.rightCols(nJ) = sys.W;
      if (c == Case::impulsive) Mo.L.leftCols(n) = Mat<S>::Identity(n, n);  // qd⁺ = qd + W P̂
      else Mo.c = sys.base;                                                  // q̈ = M⁻¹ f + W λ
      for (auto k : sys.rows) {  // A_J · motion = 0 (Ȧ = 0 for polyhedral models)
        ns.lp.equal((row(k).transpose() * Mo.L).transpose(), row(k).dot(Mo.c));
        ns.name("A_" + K[k].name + (c == Case::impulsive ? " qd⁺ = 0" : " q̈ = 0"));
      }
      add_admissibility_rows(ns.lp, x, sys.rows, F, S(0));  // variables, not computed values: entries are the scale
      add_separation_rows(ns.lp, x, scope, J, sys.slip, Mo, no_d, S(0));
      if (why) detail::name_candidate_rows(ns, x, sys, c, scope);
      auto w = ns.lp.solve();
      if (!w) {
        if (why) refuted.push_back({c, T, scope, J, sys.slip, std::move(ns.rows), ns.lp.farkas().value_or(Vec<S>())});
        return;
      }
      std::optional<S> margin = ns.lp.smallest_inequality(w->x);
      bool positive = !margin || Tolerance<S>::sign(*margin, S(1)) > 0;
      if (!positive) {  // on a boundary: a witness with every inequality > 0, if there is one
        if (auto inside = ns.lp.strictly().solve()) {
          w = std::move(inside);
          margin = ns.lp.smallest_inequality(w->x);
          positive = true;
        }
      }
      const auto b = std::find_if(boundary.begin(), boundary.end(), [&](const auto& e) { return e.first == J; });
      if (!positive && b != boundary.end()) return;  // a margin-0 witness is kept only until a better one
      AchievableTransition<S> t{I, J, c, qT, w->x.head(n), margin};
      if (b != boundary.end()) {
        r.transitions[b->second] = std::move(t);
        boundary.erase(b);
      } else {
        if (!positive) boundary.push_back({J, r.transitions.size()});
        r.transitions.push_back(std::move(t));
      }
      if (positive) found.push_back(J);
    };
    // When no velocity realises a case, no candidate of it can succeed: recorded once, for every J.
    const auto no_velocity = [&](Case c, Mode T, Mode scope, const auto& velocity) {
      detail::NamedSystem<S> ns(n);
      velocity(ns);
      if (ns.lp.solve()) return false;
      if (why) refuted.push_back({c, T, scope, std::nullopt, {}, std::move(ns.rows), ns.lp.farkas().value_or(Vec<S>())});
      return true;
    };
    for (const auto& [T, qT] : touch) {
      if (!K.alpha(I).subset_of(T)) continue;
      const Mode iv = K.over_normals(T);
      // Impulsive: A_I qd = 0 and some k ∈ T∖I_n with A_k qd < 0; candidates J ⊆ I_IV.
      for (auto k : T.minus(I).indices()) {
        const auto impacting = [&](detail::NamedSystem<S>& ns) {
          for (auto i : I.indices()) ns.lp.equal(detail::on_qd<S>(row(i), ns.lp.variables()), S(0)), ns.name(A(i) + " = 0");
          ns.lp.greater(detail::on_qd<S>(Vec<S>(-row(k)), ns.lp.variables()), S(0)), ns.name(A(k) + " < 0");
        };
        if (no_velocity(Case::impulsive, T, iv, impacting)) continue;
        for_each_subset(iv, [&](Mode J) {
          if (J == I || !K.alpha_closed(J)) return;
          detail::for_each_slip(sliding_rows(K, J, x.sliding), {}, [&](const Slip& slip) {
            attempt(J, slip, Case::impulsive, T, iv, qT, impacting);
          });
        });
      }
      // Non-impulsive: the scope S = I_FA, I ⊆ S ⊆ I_IV, α(S) ⊆ S; candidates J ⊆ S.
      for_each_subset(iv, [&](Mode Sc) {
        if (!I.subset_of(Sc) || !K.alpha_closed(Sc)) return;
        // Tangential rows of S's normals outside S have non-zero velocity of sign σ.
        const Mode signed_rows = K.over_normals(K.alpha(Sc)).minus(Sc);
        detail::for_each_slip(signed_rows, {}, [&](const Slip& sigma) {
          const auto velocity = [&](detail::NamedSystem<S>& ns) {
            for (auto i : Sc.indices()) ns.lp.equal(detail::on_qd<S>(row(i), ns.lp.variables()), S(0)), ns.name(A(i) + " = 0");
            for (auto k : T.minus(Sc).indices()) ns.lp.greater(detail::on_qd<S>(row(k), ns.lp.variables()), S(0)), ns.name(A(k) + " > 0");
            for (const auto& [i, s] : sigma) {
              ns.lp.greater(detail::on_qd<S>(Vec<S>(S(s) * row(i)), ns.lp.variables()), S(0));
              ns.name((s < 0 ? "−" : "") + A(i) + " > 0");
            }
          };
          if (no_velocity(Case::non_impulsive, T, Sc, velocity)) return;
          for_each_subset(Sc, [&](Mode J) {
            if (J == I || !K.alpha_closed(J)) return;
            Slip outside;  // sliding rows of J outside S slide with their velocity's sign σ
            for (auto i : sliding_rows(K, J, x.sliding).minus(Sc).indices()) outside[i] = sigma.at(i);
            detail::for_each_slip(sliding_rows(K, J, x.sliding) & Sc, outside, [&](const Slip& slip) {
              attempt(J, slip, Case::non_impulsive, T, Sc, qT, velocity);
            });
          });
        });
      });
    }
    if (!why) continue;
    for (const Transition& t : transitions(J_all.list())) {  // the pairs (I, J) of Γ without a witness
      if (t.from != I || std::any_of(r.transitions.begin(), r.transitions.end(),
                                     [&](const auto& a) { return a.from == I && a.to == t.to; }))
        continue;
      NotAchievable<S> na{I, t.to, {}};
      for (const auto& f : refuted)
        if (f.candidate ? *f.candidate == t.to : t.to.subset_of(f.scope) && K.alpha(t.to).subset_of(f.touching)) na.tried.push_back(f);
      r.not_achievable.push_back(std::move(na));
    }
    refuted.clear();
  }
  // Γ's order: by I, then J in 𝒥's order.
  const auto pos = [&](Mode M) { return *J_all.find(M); };
  std::sort(r.transitions.begin(), r.transitions.end(), [&](const auto& a, const auto& b) {
    return pos(a.from) != pos(b.from) ? pos(a.from) < pos(b.from) : pos(a.to) < pos(b.to);
  });
  return r;
}

}  // namespace rbhd
