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

/// The velocity conditions of an impact on k ∈ T∖I in mode I: A_I qd = 0, A_k qd < 0.
template <class S> auto impact_velocity(const Snapshot<S>& x, Mode I, std::size_t k) {
  return [&x, I, k](NamedSystem<S>& ns) {
    const ConstraintSet& K = x.constraints();
    const Eigen::Index vars = ns.lp.variables();
    for (auto i : I.indices()) {
      ns.lp.equal(on_qd<S>(x.A.row(static_cast<Eigen::Index>(i)).transpose(), vars), S(0));
      ns.name("A_" + K[i].name + " qd = 0");
    }
    ns.lp.greater(on_qd<S>(Vec<S>(-x.A.row(static_cast<Eigen::Index>(k)).transpose()), vars), S(0));
    ns.name("A_" + K[k].name + " qd < 0");
  };
}

/// The velocity conditions of no impact with I_FA = S at touching set T: A_S qd = 0, A_k qd > 0 for
/// k ∈ T∖S, and σ_i A_i qd > 0 for the tangential rows of S's normals outside S.
template <class S> auto scope_velocity(const Snapshot<S>& x, Mode T, Mode Sc, Slip sigma) {
  return [&x, T, Sc, sigma = std::move(sigma)](NamedSystem<S>& ns) {
    const ConstraintSet& K = x.constraints();
    const Eigen::Index vars = ns.lp.variables();
    const auto row = [&](std::size_t k) -> Vec<S> { return x.A.row(static_cast<Eigen::Index>(k)).transpose(); };
    for (auto i : Sc.indices()) ns.lp.equal(on_qd<S>(row(i), vars), S(0)), ns.name("A_" + K[i].name + " qd = 0");
    for (auto k : T.minus(Sc).indices()) ns.lp.greater(on_qd<S>(row(k), vars), S(0)), ns.name("A_" + K[k].name + " qd > 0");
    for (const auto& [i, s] : sigma) {
      ns.lp.greater(on_qd<S>(Vec<S>(S(s) * row(i)), vars), S(0));
      ns.name(std::string(s < 0 ? "−" : "") + "A_" + K[i].name + " qd > 0");
    }
  };
}

/// The LP of one combination (proofs/achievable_exact.md), in (qd, P̂ or λ): the velocity conditions
/// of its case, A_J · motion = 0, U_J ≥ 0 and the strict separation rows of `scope`.
template <class S, class Velocity>
NamedSystem<S> candidate_system(const Snapshot<S>& x, const ContactSystem<S>& sys, Case c, Mode scope, const Velocity& velocity, bool why) {
  const ConstraintSet& K = x.constraints();
  const Eigen::Index n = x.n();
  const auto nJ = static_cast<Eigen::Index>(sys.rows.size());
  const Eigen::Index vars = n + nJ;  // (qd, P̂ or λ)
  NamedSystem<S> ns(vars);
  velocity(ns);
  Affine<S> F{Mat<S>::Zero(nJ, vars), Vec<S>::Zero(nJ)};
  F.L.rightCols(nJ) = Mat<S>::Identity(nJ, nJ);
  Affine<S> Mo{Mat<S>::Zero(n, vars), Vec<S>::Zero(n)};
  Mo.L.rightCols(nJ) = sys.W;
  if (c == Case::impulsive) Mo.L.leftCols(n) = Mat<S>::Identity(n, n);  // qd⁺ = qd + W P̂
  else Mo.c = sys.base;                                                  // q̈ = M⁻¹ f + W λ
  for (auto k : sys.rows) {  // A_J · motion = 0 (Ȧ = 0 for polyhedral models)
    const Vec<S> a = x.A.row(static_cast<Eigen::Index>(k)).transpose();
    ns.lp.equal((a.transpose() * Mo.L).transpose(), a.dot(Mo.c));
    ns.name("A_" + K[k].name + (c == Case::impulsive ? " qd⁺ = 0" : " q̈ = 0"));
  }
  add_admissibility_rows(ns.lp, x, sys.rows, F, S(0));  // variables, not computed values: entries are the scale
  add_separation_rows(ns.lp, x, scope, sys.J, sys.slip, Mo, Vec<S>(Vec<S>::Zero(x.A.rows())), Vec<S>(Vec<S>::Zero(x.n())));
  if (why) name_candidate_rows(ns, x, sys, c, scope);
  return ns;
}

/// A solution of a combination's LP and its margin: one with every inequality > 0 where there is one.
template <class S> struct Witness {
  Vec<S> x;
  std::optional<S> margin;
  bool positive;
};
template <class S> std::optional<Witness<S>> combination_witness(const LinearSystem<S>& lp) {
  auto w = lp.solve();
  if (!w) return std::nullopt;
  std::optional<S> margin = lp.smallest_inequality(w->x);
  const std::optional<S> relative = lp.relative_margin(w->x);
  bool positive = !relative || *relative > Tolerance<S>::relative();
  if (!positive) {  // on a boundary: a witness with every inequality > 0, if there is one
    if (auto inside = lp.strictly().solve()) {
      w = std::move(inside);
      margin = lp.smallest_inequality(w->x);
      positive = true;
    }
  }
  return Witness<S>{std::move(w->x), std::move(margin), positive};
}

/// The witnesses of one mode I as combinations are offered in the enumeration's order: the first
/// with a positive margin for each J, else the first with margin 0.
template <class S> struct TargetWitnesses {
  std::vector<AchievableTransition<S>>& out;
  std::vector<Mode> found;                             // targets J with a witness of positive margin already
  std::vector<std::pair<Mode, std::size_t>> boundary;  // targets J with a witness of margin 0 only
  bool done(Mode J) const { return std::find(found.begin(), found.end(), J) != found.end(); }
  void offer(AchievableTransition<S> t, bool positive) {
    if (done(t.to)) return;
    const auto b = std::find_if(boundary.begin(), boundary.end(), [&](const auto& e) { return e.first == t.to; });
    if (!positive && b != boundary.end()) return;  // a margin-0 witness is kept only until a better one
    const Mode J = t.to;
    if (b != boundary.end()) {
      out[b->second] = std::move(t);
      boundary.erase(b);
    } else {
      if (!positive) boundary.push_back({J, out.size()});
      out.push_back(std::move(t));
    }
    if (positive) found.push_back(J);
  }
};

/// Γ's order: by I, then J in 𝒥's order.
template <class S> void sort_in_gamma_order(std::vector<AchievableTransition<S>>& t, const ModeSet<S>& J_all) {
  const auto pos = [&](Mode M) { return *J_all.find(M); };
  std::sort(t.begin(), t.end(), [&](const auto& a, const auto& b) {
    return pos(a.from) != pos(b.from) ? pos(a.from) < pos(b.from) : pos(a.to) < pos(b.to);
  });
}

/// Configurations where exactly T touches, for each realisable normal set T.
template <class S> std::vector<std::pair<Mode, Vec<S>>> touching_configurations(const PolyhedralModel<S>& m, const ModeSet<S>& J_all) {
  std::vector<std::pair<Mode, Vec<S>>> touch;
  for (const auto& w : J_all.modes) {
    if (!(w.mode & m.constraints().tangentials()).empty()) continue;  // normal sets only
    if (const auto q = touching_lp(m, w.mode, true).solve()) touch.push_back({w.mode, q->x});
  }
  return touch;
}
}  // namespace detail

template <class S> AchievableSet<S> achievable_by_enumeration(const PolyhedralModel<S>& m, const Input<S>& in, bool why) {
  const ConstraintSet& K = m.constraints();
  const Eigen::Index n = m.n();
  const ModeSet<S> J_all = modes_by_enumeration(m);
  AchievableSet<S> r;
  r.exact = ScalarTraits<S>::is_exact;
  const auto touch = detail::touching_configurations(m, J_all);
  const Snapshot<S> x = snapshot(m, State<S>{J_all.modes.front().q, Vec<S>::Zero(n)}, in);
  std::vector<Refutation<S>> refuted;  // with `why`: every combination without a solution

  for (const auto& wI : J_all.modes) {
    const Mode I = wI.mode;
    detail::TargetWitnesses<S> targets{r.transitions, {}, {}};
    // Tries one candidate (J, slip) at configuration qT under the velocity conditions `velocity`.
    const auto attempt = [&](Mode J, const Slip& slip, Case c, Mode T, Mode scope, const Vec<S>& qT, const auto& velocity) {
      if (targets.done(J)) return;
      const ContactSystem<S> sys = contact_system(x, J, slip, c);
      detail::NamedSystem<S> ns = detail::candidate_system(x, sys, c, scope, velocity, why);
      auto w = detail::combination_witness(ns.lp);
      if (!w) {
        if (why) refuted.push_back({c, T, scope, J, sys.slip, std::move(ns.rows), ns.lp.farkas().value_or(Vec<S>())});
        return;
      }
      targets.offer({I, J, c, qT, w->x.head(n), w->margin}, w->positive);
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
        const auto impacting = detail::impact_velocity(x, I, k);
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
          const auto velocity = detail::scope_velocity(x, T, Sc, sigma);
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
  detail::sort_in_gamma_order(r.transitions, J_all);
  return r;
}

}  // namespace rbhd
