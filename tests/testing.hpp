// Shared test helpers: the scalar lists and comparisons whose tolerance comes from the scalar
// (exact for rational).
#pragma once

#include <gtest/gtest.h>

#include "rbhd/model/chapter.hpp"
#include "rbhd/rbhd.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace rbhd::testing {

using Scalars = ::testing::Types<double, mp50, rational>;

/// An exact literal in scalar S ("1/3", "0.1", "-2").
template <class S> S v(const std::string& text) { return parse_scalar<S>(text); }

template <class S> Vec<S> vec(std::initializer_list<const char*> xs) {
  Vec<S> r(static_cast<Eigen::Index>(xs.size()));
  Eigen::Index i = 0;
  for (const char* x : xs) r[i++] = v<S>(x);
  return r;
}

/// a equals b: exactly for rational, within Tolerance<S> at the values' scale (at least 1) otherwise.
template <class S> ::testing::AssertionResult same(const S& a, const S& b) {
  S scale = std::max<S>(S(1), std::max<S>(abs_value(a), abs_value(b)));
  if (Tolerance<S>::is_zero(S(a - b), scale)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << to_string(a) << " != " << to_string(b);
}

template <class S> ::testing::AssertionResult same(const Vec<S>& a, const Vec<S>& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << "sizes " << a.size() << " != " << b.size();
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (auto r = same<S>(a[i], b[i]); !r) return r << " at entry " << i;
  return ::testing::AssertionSuccess();
}

/// The mode named by its chapter label ("0", "1", "12") in a model whose names are one character.
inline Mode mode(const ConstraintSet& K, const std::string& label) {
  if (label == "0") return Mode();
  std::vector<std::string> names;
  for (char c : label) names.push_back(std::string(1, c));
  return K.mode(names);
}

template <class S> std::vector<std::string> labels(const ConstraintSet& K, const std::vector<Mode>& modes) {
  std::vector<std::string> r;
  for (Mode m : modes) r.push_back(K.label(m));
  return r;
}

template <class S> std::vector<std::string> admissible_labels(const ConstraintSet& K, const GuardResult<S>& g) {
  std::vector<std::string> r;
  for (const auto& c : g.admissible) r.push_back(K.label(c.mode));
  return r;
}

template <class S> State<S> state(std::initializer_list<const char*> q, std::initializer_list<const char*> qd) {
  return {vec<S>(q), vec<S>(qd)};
}

template <class S> Input<S> input(std::initializer_list<const char*> u) { return {S(0), vec<S>(u)}; }

}  // namespace rbhd::testing
