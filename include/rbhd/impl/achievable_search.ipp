#pragma once

// Γ̃ without trying every combination (proofs/achievable_exact.md, "Without trying every
// combination"): the candidates of each context — a touching set T, a case, a scope and the signs of
// the velocity — are searched by the guard's tree (impl/candidate_search.ipp) with the velocity qd
// among the partial system's variables; a non-impulsive context does not depend on the mode I, so it
// is solved once and replayed for every I it serves; an impulsive context (I, T, k) restricts
// (∅, T, k) by A_I qd = 0, so only the latter's solvable combinations are tried in it. The
// witnesses are the enumeration's: each
// solvable combination is solved by the same LP and offered in the enumeration's order.

#include "rbhd/impl/achievable.ipp"
#include "rbhd/impl/candidate_search.ipp"

#include <map>
#include <tuple>

namespace rbhd {

namespace detail {
/// A solvable combination of a context: its candidate (J, slip) and its witness.
template <class S> struct Solvable {
  Mode J;
  Slip slip;
  Witness<S> w;
};

/// The solvable combinations (J, slip) of one context, in the enumeration's order: every α-closed
/// J ⊆ scope with the slips of its sliding rows in the scope (those outside slide with σ), for a
/// velocity meeting `velocity`. Up to `enumerate_up_to` candidates are tried one by one; more are
/// searched.
template <class S, class Velocity>
std::vector<Solvable<S>> solvable_combinations(const Snapshot<S>& x, Case c, Mode scope, const Slip& sigma, const Velocity& velocity,
                                               std::size_t enumerate_up_to) {
  const ConstraintSet& K = x.constraints();
  const Eigen::Index n = x.n();
  {
    NamedSystem<S> v(n);
    velocity(v);
    if (!v.lp.solve()) return {};  // no velocity realises the context: no candidate can succeed
  }
  std::vector<std::pair<std::pair<std::uint64_t, std::uint64_t>, Solvable<S>>> found;
  const auto leaf = [&](Mode J, const Slip& inside) {
    Slip slip = inside;  // sliding rows of J outside the scope slide with their velocity's sign σ
    for (auto i : sliding_rows(K, J, x.sliding).minus(scope).indices()) slip[i] = sigma.at(i);
    const ContactSystem<S> sys = contact_system(x, J, slip, c);
    if (auto w = combination_witness(candidate_system(x, sys, c, scope, velocity, false).lp))
      found.push_back({enumeration_key(K, x.sliding, scope, J, slip), {J, slip, std::move(*w)}});
  };
  if (candidate_count(K, scope, x.sliding, enumerate_up_to) <= enumerate_up_to) {
    for_each_subset(scope, [&](Mode J) {
      if (!K.alpha_closed(J)) return;
      for_each_slip(sliding_rows(K, J, x.sliding) & scope, Slip{}, [&](const Slip& inside) { leaf(J, inside); });
    });
  } else {
    // The partial system in (qd, λ): motion qd + M⁻¹ B λ at an impact, M⁻¹ f + M⁻¹ B λ otherwise.
    const PartialMotion<S> pm{c == Case::impulsive ? Vec<S>(Vec<S>::Zero(n)) : Vec<S>(x.Minv * x.f),
                              c == Case::impulsive ? Mat<S>(Mat<S>::Identity(n, n)) : Mat<S>(Mat<S>::Zero(n, n)),
                              Vec<S>::Zero(x.A.rows()),
                              c == Case::impulsive ? Vec<S>(Vec<S>::Zero(n)) : Vec<S>(inverse_terms<S>(x.Minv) * abs_values(x.f))};
    const auto feasible = [&](const std::vector<Choice>& choice) {
      NamedSystem<S> ns(0);
      ns.lp = partial_system(x, scope, choice, sigma, pm, true);
      velocity(ns);
      return ns.lp.solve().has_value();
    };
    search_candidates(x, scope, true, pm.d, feasible, leaf);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Solvable<S>> r;
  for (auto& f : found) r.push_back(std::move(f.second));
  return r;
}
}  // namespace detail

template <class S> AchievableSet<S> achievable_by_search(const PolyhedralModel<S>& m, const Input<S>& in, std::size_t enumerate_up_to) {
  const ConstraintSet& K = m.constraints();
  const Eigen::Index n = m.n();
  const ModeSet<S> J_all = modes(m);
  AchievableSet<S> r;
  r.exact = ScalarTraits<S>::is_exact;
  const auto touch = detail::touching_configurations(m, J_all);
  const Snapshot<S> x = snapshot(m, State<S>{J_all.modes.front().q, Vec<S>::Zero(n)}, in);
  // The impulsive combinations of (touching set, impacting wall) with no other velocity condition,
  // and the non-impulsive contexts by (touching set, scope, σ's position among the sign patterns).
  std::map<std::pair<std::size_t, std::size_t>, std::vector<detail::Solvable<S>>> impacting;
  std::map<std::tuple<std::size_t, std::uint64_t, std::size_t>, std::vector<detail::Solvable<S>>> flowing;
  for (const auto& wI : J_all.modes) {
    const Mode I = wI.mode;
    detail::TargetWitnesses<S> targets{r.transitions, {}, {}};
    const auto offer = [&](const std::vector<detail::Solvable<S>>& found, Case c, const Vec<S>& qT) {
      for (const auto& f : found)
        if (f.J != I) targets.offer({I, f.J, c, qT, f.w.x.head(n), f.w.margin}, f.w.positive);
    };
    for (std::size_t t = 0; t < touch.size(); ++t) {
      const auto& [T, qT] = touch[t];
      if (!K.alpha(I).subset_of(T)) continue;
      const Mode iv = K.over_normals(T);
      for (auto k : T.minus(I).indices()) {  // impulsive: some k ∈ T∖I_n with A_k qd < 0; J ⊆ I_IV
        const auto key = std::make_pair(t, k);
        auto it = impacting.find(key);
        if (it == impacting.end())
          it = impacting.emplace(key, detail::solvable_combinations(x, Case::impulsive, iv, Slip{}, detail::impact_velocity(x, Mode(), k),
                                                                    enumerate_up_to)).first;
        if (I.empty()) {
          offer(it->second, Case::impulsive, qT);
          continue;
        }
        // A_I qd = 0 only adds rows: the context's solvable combinations are among those of (T, k).
        const auto velocity = detail::impact_velocity(x, I, k);
        detail::NamedSystem<S> v(n);
        velocity(v);
        if (!v.lp.solve()) continue;
        for (const auto& f : it->second) {
          if (f.J == I || targets.done(f.J)) continue;
          const ContactSystem<S> sys = contact_system(x, f.J, f.slip, Case::impulsive);
          if (auto w = detail::combination_witness(detail::candidate_system(x, sys, Case::impulsive, iv, velocity, false).lp))
            targets.offer({I, f.J, Case::impulsive, qT, w->x.head(n), w->margin}, w->positive);
        }
      }
      for_each_subset(iv, [&](Mode Sc) {  // non-impulsive: the scope S = I_FA, I ⊆ S ⊆ I_IV, α(S) ⊆ S; J ⊆ S
        if (!I.subset_of(Sc) || !K.alpha_closed(Sc)) return;
        std::size_t pattern = 0;
        detail::for_each_slip(K.over_normals(K.alpha(Sc)).minus(Sc), {}, [&](const Slip& sigma) {
          const auto key = std::make_tuple(t, Sc.bits(), pattern++);
          auto it = flowing.find(key);
          if (it == flowing.end())
            it = flowing.emplace(key, detail::solvable_combinations(x, Case::non_impulsive, Sc, sigma, detail::scope_velocity(x, T, Sc, sigma),
                                                                    enumerate_up_to)).first;
          offer(it->second, Case::non_impulsive, qT);
        });
      });
    }
  }
  detail::sort_in_gamma_order(r.transitions, J_all);
  return r;
}

template <class S> AchievableSet<S> achievable(const PolyhedralModel<S>& m, const Input<S>& in, bool why) {
  // With `why` every combination's refutation is reported, so every combination is tried. Contexts
  // of few candidates are cheaper to try than to search (as for the guard, impl/guard_search.ipp).
  return why ? achievable_by_enumeration(m, in, true) : achievable_by_search(m, in, 16);
}

}  // namespace rbhd
