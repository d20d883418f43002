// Property tests on random frictional systems: a point mass in random convex polygons with Coulomb
// friction (proofs/friction_properties.md, proofs/painleve.md, proofs/cross_scalar.md). Exact in
// rational unless said.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "generators.hpp"

#include <algorithm>

namespace rbhd::testing {
namespace {

using Q = rational;

/// B_J written out independently of the library: A_Jᵀ − Σ_i μ_i s_i A_iᵀ e_{α(i)}ᵀ (docs/conventions.md §4).
Mat<Q> B_of(const Snapshot<Q>& x, Mode J, const Slip& slip) {
  const auto rows = J.indices();
  Mat<Q> B(x.n(), static_cast<Eigen::Index>(rows.size()));
  for (std::size_t c = 0; c < rows.size(); ++c) B.col(static_cast<Eigen::Index>(c)) = x.A.row(static_cast<Eigen::Index>(rows[c])).transpose();
  for (const auto& [i, s] : slip) {
    const auto col = std::find(rows.begin(), rows.end(), x.constraints().alpha(i)) - rows.begin();
    B.col(col) -= x.mu[static_cast<Eigen::Index>(i)] * Q(s) * x.A.row(static_cast<Eigen::Index>(i)).transpose();
  }
  return B;
}

Q energy(const Mat<Q>& M, const Vec<Q>& qd) { return qd.dot(M * qd) / 2; }

/// A system with its snapshot and guard; the snapshot refers to `s`'s model, so it is made in place.
struct Decided {
  explicit Decided(RandomSystem system)
      : s(std::move(system)), x(snapshot(s.m(), s.x, Input<Q>{Q(0), s.u})), g(guard(x, s.I)) {
    RC_CLASSIFY(g.kind == Case::impulsive, "impulsive");
    RC_CLASSIFY(g.admissible.empty(), "no admissible mode");
    RC_CLASSIFY(g.admissible.size() > 1, "several admissible");
  }
  Decided(const Decided&) = delete;
  RandomSystem s;
  Snapshot<Q> x;
  GuardResult<Q> g;
};

RC_GTEST_PROP(FrictionProperties, WitnessesSatisfyEquations, ()) {
  const Decided d(*random_friction_system());
  const auto& x = d.x;
  for (const auto& c : d.g.admissible) {
    const Mat<Q> B = B_of(x, c.mode, c.slip);
    const bool iv = d.g.kind == Case::impulsive;
    // M (qd⁺ − qd⁻) = B P̂  or  M q̈ = f + B λ.
    RC_ASSERT(x.M * c.motion == (iv ? Vec<Q>(x.M * x.qd) : x.f) + B * c.force);
    const auto rows = c.mode.indices();
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto i = rows[r];
      const Q force = c.force[static_cast<Eigen::Index>(r)];
      if (x.constraints().is_normal(i)) {
        RC_ASSERT(force >= 0);
      } else {
        const auto a = std::find(rows.begin(), rows.end(), x.constraints().alpha(i)) - rows.begin();
        RC_ASSERT(abs_value(force) <= x.mu[static_cast<Eigen::Index>(i)] * c.force[a]);  // inside the cone
      }
    }
    for (auto k : d.g.scope.minus(c.mode).indices())  // scope normals outside J separate strictly
      if (x.constraints().is_normal(k)) RC_ASSERT(x.A.row(static_cast<Eigen::Index>(k)).dot(c.motion) > 0);
  }
}

RC_GTEST_PROP(FrictionProperties, StickingLeavesZeroVelocity, ()) {
  const Decided d(*random_friction_system());
  for (const auto& c : d.g.admissible)
    for (auto i : c.mode.indices()) RC_ASSERT(d.x.A.row(static_cast<Eigen::Index>(i)).dot(c.motion) == 0);
}

RC_GTEST_PROP(FrictionProperties, SlipMatchesSign, ()) {
  const Decided d(*random_friction_system());
  for (const auto& c : d.g.admissible)
    for (const auto& [i, s] : c.slip) {
      const Q v = d.x.A.row(static_cast<Eigen::Index>(i)).dot(c.motion);  // A_i qd⁺ or A_i q̈
      if (d.g.kind == Case::impulsive || d.g.scope.contains(i)) RC_ASSERT(Q(s) * v > 0);
      else RC_ASSERT(s == d.x.velocity_sign(i));
    }
}

RC_GTEST_PROP(FrictionProperties, StickingImpactNeverGainsEnergy, ()) {
  const auto s = *with_velocity(random_friction_system(), Velocity::impact);
  RC_PRE(s.has_value());
  const Decided d(*s);
  for (const auto& c : d.g.admissible)
    if (c.slip.empty()) RC_ASSERT(energy(d.x.M, c.motion) <= energy(d.x.M, d.x.qd));
}

// Across every admissible impact, sliding or not, the energy falls (proofs/painleve.md §energy):
// ΔT = P̂ᵀ B_Jᵀ (qd⁻ + qd⁺)/2 = −Σ_i μ_i P̂_{α(i)} |A_i qd⁺| − ½ ΔᵀMΔ ≤ 0, Δ = qd⁺ − qd⁻. The
// measurement the issue asked for found no gain; a gain needs a slip the guard rejects
// (Friction/*.PainleveImpact).
RC_GTEST_PROP(FrictionProperties, SlidingImpactEnergy, ()) {
  const auto s = *with_velocity(random_friction_system(), Velocity::impact);
  RC_PRE(s.has_value());
  const Decided d(*s);
  for (const auto& c : d.g.admissible) {
    const Q gain = energy(d.x.M, c.motion) - energy(d.x.M, d.x.qd);
    const Mat<Q> B = B_of(d.x, c.mode, c.slip);
    RC_ASSERT(gain == c.force.dot(B.transpose() * (d.x.qd + c.motion)) / 2);
    const Vec<Q> jump = c.motion - d.x.qd;
    Q dissipated = energy(d.x.M, jump);
    const auto rows = c.mode.indices();
    for (const auto& [i, s] : c.slip) {
      const auto a = std::find(rows.begin(), rows.end(), d.x.constraints().alpha(i)) - rows.begin();
      dissipated += d.x.mu[static_cast<Eigen::Index>(i)] * c.force[a] * abs_value(Q(d.x.A.row(static_cast<Eigen::Index>(i)).dot(c.motion)));
    }
    RC_ASSERT(gain == -dissipated);
    RC_ASSERT(gain <= 0);
    RC_CLASSIFY(!c.slip.empty(), "sliding impact");
  }
}

RC_GTEST_PROP(FrictionProperties, CrossScalarAgreement, ()) {
  const auto s = *random_friction_system();
  const auto exact = guard(s.m(), s.I, s.x, Input<Q>{Q(0), s.u});
  agrees_with<double>(s, exact);
  agrees_with<mp50>(s, exact);
}

RC_GTEST_PROP(FrictionProperties, AchievableWitnessesAndCompleteness, ()) {
  achievable_agrees_with_guards(*random_friction_system(0));  // a triangle: touching sets, scopes and slips
}

}  // namespace
}  // namespace rbhd::testing
