#pragma once

#include "rbhd/hybrid/explain.hpp"
#include "rbhd/impl/guard.ipp"
#include "rbhd/impl/trend.ipp"

#include <algorithm>

namespace rbhd {

namespace detail {
/// A value in an explanation's text: a zero is "0", never "-0" (in double −0.0 arises as 0·(−1)).
template <class S> std::string shown(const S& x) { return to_string(x == S(0) ? S(0) : S(x)); }

/// A condition "quantity > 0" (strict) or "≥ 0" at its value, decided as the guard's LP decides its
/// rows: the sign under the tolerance of the terms that formed it (docs/conventions.md §7).
template <class S> Condition<S> condition(std::string what, const S& value, const S& scale, bool strict, const char* equation) {
  const int s = Tolerance<S>::sign(value, scale);
  return {std::move(what), value, strict ? s > 0 : s >= 0, strict, equation, 0};
}

/// Reads a condition that is zero at order 0 from its trend (coefficients c_p with their scales):
/// the first non-zero coefficient decides, as decide_by_trends reads it.
template <class S> void read_trend(Condition<S>& c, const std::vector<S>& coefficients, const std::vector<S>& scales) {
  const auto [sign, p] = first_sign(coefficients, scales);
  c.order = p;
  c.holds = c.strict ? sign > 0 : sign >= 0;
  if (sign == 0) c.what += "  (zero to the last order read: counts as ⪰ 0, not ≻ 0)";
}

/// One candidate (J, s) of the guard with every condition of (5) it must meet. `g` is the guard's
/// result under construction: the candidate is decided by decide_candidate, which records it there.
template <class S>
CandidateExplanation<S> explain_candidate(const Snapshot<S>& x, GuardResult<S>& g, Mode J, const Slip& slip, int max_trend_order) {
  const ConstraintSet& K = x.constraints();
  const bool iv = g.kind == Case::impulsive;
  CandidateExplanation<S> e;
  e.mode = J;
  const auto admitted = decide_candidate(x, g, J, slip, max_trend_order);
  e.admissible = admitted.has_value();
  const ContactSystem<S> sys = contact_system(x, J, slip, g.kind);
  e.slip = sys.slip;
  if (admitted) g.admissible.push_back(*admitted);
  if (!sys.force.consistent) {
    e.force_unique = false;
    e.conditions.push_back({std::string("the equations of ") + K.label(J) + (iv ? " (9)" : " (4)") + " have a solution",
                            std::nullopt, false, false, iv ? "(9)" : "(4)", 0});
    return e;
  }
  e.force_unique = sys.force.unique();
  const Vec<S> force = admitted ? admitted->force : sys.force.particular;
  const Vec<S> motion = admitted ? admitted->motion : sys.motion(sys.force.particular);
  if (!e.force_unique)
    e.note = admitted ? "the force is not unique: the values are at the witness the guard's exact LP found"
                      : "the force is not unique: no force of the set meets every condition (one exact LP); the values are at one force of the set";
  // The trends, for a model that varies along the flow and a condition zero at order 0.
  const bool trends = !iv && !x.constant_along_flow && x.along && max_trend_order > 0 && sys.force.unique();
  std::optional<FlowJet<S>> jet;
  const auto P = static_cast<std::size_t>(max_trend_order);
  const std::string F = std::string(iv ? "P̂_" : "λ_") + K.label(J);
  for_each_face(x, sys.rows, [&](Eigen::Index a, const S& ca, Eigen::Index r, const S& cr) {
    const std::string& n = K[sys.rows[static_cast<std::size_t>(r)]].name;
    const S value = cr == S(0) ? S(force[a]) : S(ca * force[a] + cr * force[r]);
    const std::string what = cr == S(0) ? "U_" + n + "(" + F + ") ≥ 0"
                                        : "U_" + n + "(" + F + "): μ_" + n + "·" + F + "[" + K[sys.rows[static_cast<std::size_t>(a)]].name +
                                              "]" + (cr > S(0) ? " + " : " − ") + F + "[" + n + "] ≥ 0";
    Condition<S> c = condition(what, value, S((ca + abs_value(cr)) * sys.force_scale), false, "(5)");
    if (trends && Tolerance<S>::sign(value, S((ca + abs_value(cr)) * sys.force_scale)) == 0) {
      if (!jet) jet = flow_jet(x, sys, max_trend_order);
      std::vector<S> co, sc;
      for (std::size_t p = 0; p <= P; ++p) {
        co.push_back(ca * jet->force[p][a] + cr * jet->force[p][r]);
        sc.push_back((ca + abs_value(cr)) * jet->force_scale[p]);
      }
      read_trend(c, co, sc);
    }
    e.conditions.push_back(std::move(c));
  });
  const Vec<S> d = separation_offset(x, g.kind);
  for_each_separating_row(x, g.scope, J, sys.slip, [&](Eigen::Index k, const S& sigma) {
    const S value = sigma * (x.A.row(k).dot(motion) + d[k]), scale = separation_scale(x, k, sys.motion_terms, d[k]);
    const std::string& n = K[static_cast<std::size_t>(k)].name;
    const std::string what = std::string(sigma < S(0) ? "−" : "") + (iv ? "A_" + n + " qd⁺" : "(A_" + n + " q̈ + Ȧ_" + n + " qd)") + " > 0";
    Condition<S> c = condition(what, value, scale, true, "(5)");
    if (trends && Tolerance<S>::sign(value, scale) == 0) {
      if (!jet) jet = flow_jet(x, sys, max_trend_order);
      std::vector<S> co, sc;
      for (std::size_t p = 1; p <= P + 1; ++p) {
        co.push_back(sigma * jet->velocity[p][k]);
        sc.push_back(jet->velocity_scale[p][k]);
      }
      read_trend(c, co, sc);
    }
    e.conditions.push_back(std::move(c));
  });
  if (!iv && !x.constant_along_flow && !trends && e.force_unique &&
      std::any_of(e.conditions.begin(), e.conditions.end(), [](const auto& c) { return c.value && *c.value == S(0); }))
    e.note = "a quantity is zero at order 0 and its trend is not read here (max_trend_order 0 or no jet): provisional";
  return e;
}
}  // namespace detail

template <class S> GuardExplanation<S> explain_guard(const Snapshot<S>& x, Mode I, int max_trend_order) {
  const ConstraintSet& K = x.constraints();
  GuardExplanation<S> e;
  GuardResult<S> g = detail::guard_start(x, I);  // not_a_mode, state_not_in_domain
  std::size_t count = 0;
  for_each_subset(g.scope, [&](Mode J) {
    if (K.alpha_closed(J)) count += std::size_t{1} << std::min<std::size_t>((sliding_rows(K, J, x.sliding) & g.scope).size(), 40);
  });
  RBHD_THROW_UNLESS(count <= max_explained_candidates, "not_supported",
                    "explain lists every candidate of the scope {" << K.label(g.scope) << "}: it has " << count
                        << ", more than " << max_explained_candidates << "; ask the guard without explain");
  // The case: the impact test of (5) on each touching normal.
  for (auto k : g.touching.indices())
    e.why_case.push_back(detail::condition("A_" + K[k].name + " qd < 0 (a_" + K[k].name + " = 0: a new impact)",
                                           S(-x.velocity(k)), x.velocity_scale(k), true, "(5)"));
  for (auto& c : e.why_case) c.value = -*c.value;  // report A_k qd itself; `holds` is A_k qd < 0
  // The scope: (6) for an impact, (7) otherwise.
  for (std::size_t i = 0; i < K.size(); ++i) {
    const std::size_t a = K.alpha(i);
    const auto gap = "a_" + K[a].name + " = " + detail::shown(S(x.gap[static_cast<Eigen::Index>(a)]));
    ScopeRow r{i, g.scope.contains(i), "", g.kind == Case::impulsive ? "(6)" : "(7)"};
    if (!x.touching(a)) {
      r.reason = gap + " ≠ 0";
    } else if (g.kind == Case::impulsive) {
      r.reason = "a_" + K[a].name + " = 0";
    } else {
      r.reason = "a_" + K[a].name + " = 0, A_" + K[i].name + " qd = " + detail::shown(S(x.velocity(i)));
      if (a != i) r.reason += ", A_" + K[a].name + " qd = " + detail::shown(S(x.velocity(a)));
    }
    e.why_scope.push_back(std::move(r));
  }
  // Every candidate (J, s) of the scope, in guard_by_enumeration's order.
  for_each_subset(g.scope, [&](Mode J) {
    if (!K.alpha_closed(J)) return;
    const Mode choose = sliding_rows(K, J, x.sliding) & g.scope;
    detail::for_each_slip(choose, detail::slip_outside(x, J, g.scope),
                          [&](const Slip& slip) { e.candidates.push_back(detail::explain_candidate(x, g, J, slip, max_trend_order)); });
  });
  detail::guard_finish(x, g, max_trend_order);
  e.result = std::move(g);
  return e;
}

template <class S> std::vector<Condition<S>> explain_domain(const Snapshot<S>& x, Mode I) {
  const ConstraintSet& K = x.constraints();
  (void)domain(x, I);  // not_a_mode for a set outside K
  std::vector<Condition<S>> r;
  for (std::size_t k = 0; k < K.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const std::string& n = K[k].name;
    if (K.is_normal(k)) {
      const S a = x.gap[kk];
      if (I.contains(k)) r.push_back({"a_" + n + " = 0", a, x.touching(k), false, "(3)", 0});
      else r.push_back({"a_" + n + " ≥ 0", a, !(a < S(0)) || x.touching(k), false, "(3)", 0});
    }
    if (I.contains(k)) r.push_back({"A_" + n + " qd = 0", x.velocity(k), x.velocity_sign(k) == 0, false, "(3)", 0});
  }
  return r;
}

template <class S> ResetExplanation<S> explain_reset(const Snapshot<S>& x, Mode I, Mode J) {
  const ConstraintSet& K = x.constraints();
  ResetExplanation<S> e;
  e.preconditions = explain_domain(x, I);
  for (auto k : K.alpha(J).minus(I).indices())
    e.preconditions.push_back({"a_" + K[k].name + " = 0 (a normal of the target mode " + K.label(J) + ")", S(x.gap[static_cast<Eigen::Index>(k)]),
                               x.touching(k), false, "(9)", 0});
  if (!std::all_of(e.preconditions.begin(), e.preconditions.end(), [](const auto& c) { return c.holds; })) {
    e.warning = "the preconditions of R_" + K.label(I) + "," + K.label(J) + " fail";
    return e;
  }
  if (I == J) {
    e.warning = "I = J: (" + K.label(I) + "," + K.label(J) + ") is not a transition of Γ";
    return e;
  }
  const GuardResult<S> g = guard(x, I);
  e.in_guard = std::find(g.next.begin(), g.next.end(), J) != g.next.end();
  if (e.in_guard) return e;
  e.warning = "this state is not in G_" + K.label(I) + "," + K.label(J) + ": the guard of " + K.label(I) + " (" +
              (g.kind == Case::impulsive ? "impulsive" : "non-impulsive") + ") ";
  if (g.admissible.empty()) {
    e.warning += "admits no mode here";
  } else if (g.next.empty()) {
    e.warning += "keeps it in " + K.label(I);
  } else {
    e.warning += "sends it to";
    for (Mode M : g.next) e.warning += " " + K.label(M);
  }
  return e;
}

template <class S> std::string farkas_sentence(const PolyhedralModel<S>& m, const ModeExclusion<S>& e) {
  const ConstraintSet& K = m.constraints();
  // Σ y_k a_k(q) = Σ y_k d_k = −1 for every q; written with −y so that the constant is +1.
  std::string walls, sum;
  const auto normals = e.normals.indices();
  for (std::size_t i = 0; i < normals.size(); ++i)
    walls += (i == 0 ? "" : i + 1 == normals.size() ? " and " : ", ") + K[normals[i]].name;
  std::string off;  // the gaps off N with a (non-positive) weight in the sum
  for (std::size_t k = 0; k < K.size(); ++k) {
    const S w = -e.farkas[static_cast<Eigen::Index>(k)];
    if (w == S(0)) continue;
    const bool neg = w < S(0);
    const S aw = neg ? S(-w) : w;
    sum += (sum.empty() ? (neg ? "−" : "") : (neg ? " − " : " + ")) + (aw == S(1) ? "" : to_string(aw) + "·") + "a_" + K[k].name + "(q)";
    if (!e.normals.contains(k)) off += (off.empty() ? "" : ", ") + ("a_" + K[k].name);
  }
  std::string s = (normals.size() == 1 ? "constraint " : "constraints ") + walls +
                  (normals.size() == 1 ? " can never touch" : " cannot touch at once") + ": " + sum + " = 1 for every q, but with ";
  for (std::size_t i = 0; i < normals.size(); ++i) s += (i ? " = " : "") + ("a_" + K[normals[i]].name);
  s += " = 0";
  if (off.empty()) return s + " the left-hand side is 0 (a Farkas certificate, (1))";
  return s + " and " + off + " ≥ 0 (weights ≤ 0) the left-hand side is ≤ 0 (a Farkas certificate, (1))";
}

template <class S> std::string not_achievable_reason(const ConstraintSet& K, const NotAchievable<S>& na) {
  std::string s = "no state of D_" + K.label(na.from) + " is in G_" + K.label(na.from) + "," + K.label(na.to);
  if (na.tried.empty()) return s + ": no configuration touches exactly the normals of " + K.label(na.to) + " with the others apart";
  s += ":";
  for (std::size_t t = 0; t < na.tried.size(); ++t) {
    const Refutation<S>& f = na.tried[t];
    s += std::string(t ? ";" : "") + " " + (f.kind == Case::impulsive ? "impulsive" : "non-impulsive") + " at touching {" +
         K.label(f.touching) + "}, scope {" + K.label(f.scope) + "}" + (f.candidate ? ", candidate " + K.label(*f.candidate) : ", no velocity") +
         ": ";
    std::string rows;
    std::size_t count = 0;
    for (Eigen::Index i = 0; i < f.certificate.size(); ++i)
      if (f.certificate[i] != S(0)) rows += (count++ ? ", " : "") + f.rows[static_cast<std::size_t>(i)];
    s += count == 0 ? "no certificate found" : count == 1 ? rows + " is false there (its left-hand side is a constant)" : rows + " cannot hold together";
  }
  return s;
}

}  // namespace rbhd
