// rbhd — a guard's answer, and its explanation, in another scalar (as PolyhedralModel::cast does for
// models): every number converted, every decision kept. The oracle writes an answer decided again in
// mp50 in the scalar the request asked for (docs/protocol.md §4.14).
#pragma once

#include "rbhd/hybrid/explain.hpp"
#include "rbhd/hybrid/guard.hpp"

namespace rbhd {

template <class T, class S> std::optional<T> cast_optional(const std::optional<S>& x) {
  return x ? std::optional<T>(static_cast<T>(*x)) : std::nullopt;
}

template <class T, class S> GuardResult<T> cast_answer(const GuardResult<S>& g) {
  GuardResult<T> r;
  r.mode = g.mode, r.kind = g.kind, r.touching = g.touching, r.scope = g.scope;
  for (const Candidate<S>& c : g.admissible)
    r.admissible.push_back(Candidate<T>{c.mode, c.slip, vec_cast<T>(c.force), vec_cast<T>(c.motion), c.motion_unique,
                                        c.force_unique, cast_optional<T>(c.margin)});
  r.stays = g.stays, r.next = g.next, r.outlet = g.outlet, r.trend_order = g.trend_order, r.decided = g.decided;
  return r;
}

template <class T, class S> std::vector<Condition<T>> cast_answer(const std::vector<Condition<S>>& cs) {
  std::vector<Condition<T>> r;
  for (const Condition<S>& c : cs) r.push_back(Condition<T>{c.what, cast_optional<T>(c.value), c.holds, c.strict, c.equation, c.order});
  return r;
}

template <class T, class S> GuardExplanation<T> cast_answer(const GuardExplanation<S>& e) {
  GuardExplanation<T> r{cast_answer<T>(e.result), cast_answer<T>(e.why_case), e.why_scope, {}};
  for (const CandidateExplanation<S>& c : e.candidates)
    r.candidates.push_back(CandidateExplanation<T>{c.mode, c.slip, c.admissible, c.force_unique, cast_answer<T>(c.conditions), c.note});
  return r;
}

}  // namespace rbhd
