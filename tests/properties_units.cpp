// Every decision is the same in any units (docs/conventions.md §8, proofs/scale_invariance.md): a
// random polyhedral system (frictionless, planar and spatial friction), its masses multiplied by
// α ∈ 10^[−15, 15] and its lengths by β ∈ 10^[−9, 9] (each coordinate a length, × β, or an angle, × 1;
// time unchanged), is asked in double and answers as the original does in rational — the same case,
// scope, admissible modes and slips, outlet, domain and mass-matrix test — with the motion (qd⁺, q̈) and
// the force (P̂, λ) the original's in the new units, to a relative 1e-12.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "generators.hpp"

namespace rbhd::testing {
namespace {

using Q = rational;

/// A change of units: masses × α, lengths × β; coordinate j × D_j (β or 1).
struct Units {
  Q alpha, beta;
  Vec<Q> D;
};

void showValue(const Units& u, std::ostream& os) {
  os << "α = " << u.alpha << ", β = " << u.beta << ", D = (";
  for (Eigen::Index j = 0; j < u.D.size(); ++j) os << (j ? ", " : "") << u.D[j];
  os << ")";
}

Q power_of_ten(int e) {
  Q r(1);
  for (int i = 0; i < (e < 0 ? -e : e); ++i) r *= Q(10);
  return e < 0 ? Q(Q(1) / r) : r;
}

/// Masses × 10^[−mass, mass], lengths × 10^[−length, length].
rc::Gen<Units> units(Eigen::Index n, int mass, int length) {
  return rc::gen::exec([n, mass, length] {
    Units u{power_of_ten(*rc::gen::inRange(-mass, mass + 1)), power_of_ten(*rc::gen::inRange(-length, length + 1)), Vec<Q>(n)};
    for (Eigen::Index j = 0; j < n; ++j) u.D[j] = *rc::gen::inRange(0, 2) ? u.beta : Q(1);
    return u;
  });
}

/// The system in the new units, exactly: energy × c = αβ², so M → c D⁻¹ M D⁻¹ and every generalized
/// force (Y₀, G) → c D⁻¹ ·; every constraint row (a length, or a velocity along a surface) → β C D⁻¹ and
/// its offset → β d; the state → D q, D qd. Forces and impulses on the contacts are then × c/β = αβ.
RandomSystem in_units(const RandomSystem& s, const Units& u) {
  const PolyhedralModel<Q>& m = s.m();
  const Eigen::Index n = m.n();
  const Q c = u.alpha * u.beta * u.beta;
  Mat<Q> Dinv = Mat<Q>::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) Dinv(j, j) = Q(1) / u.D[j];
  Vec<Q> mu(static_cast<Eigen::Index>(m.constraints().size()));
  for (std::size_t i = 0; i < m.constraints().size(); ++i) mu[static_cast<Eigen::Index>(i)] = m.friction(i);
  const Vec<Q> Y0 = m.constant_force().size() ? Vec<Q>(c * Dinv * m.constant_force()) : Vec<Q>();
  RandomSystem r = s;
  r.model.emplace(m.constraints(), Mat<Q>(c * Dinv * m.mass(s.x.q) * Dinv), Mat<Q>(u.beta * m.gap_matrix() * Dinv),
                  Vec<Q>(u.beta * m.gap_offsets()), mu, Y0, m.sliding_friction(), Mat<Q>(c * Dinv * m.input_matrix()));
  r.x.q = u.D.cwiseProduct(s.x.q);
  r.x.qd = u.D.cwiseProduct(s.x.qd);
  return r;
}

/// |a_j − b_j·factor_j| ≤ 1e-12 · max(|b_j·factor_j|, least_j) (the new units' value against the
/// original's; `least_j` is the size of the terms that formed entry j, for an answer that is 0).
void same_up_to(const Vec<double>& a, const Vec<Q>& b, const Vec<Q>& factor, const Vec<Q>& least) {
  RC_ASSERT(a.size() == b.size());
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    const double want = static_cast<double>(Q(b[j] * factor[j]));
    const double scale = std::max(std::abs(want), static_cast<double>(Q(least[j] * factor[j])));
    RC_ASSERT(std::abs(a[j] - want) <= 1e-12 * scale);
  }
}

/// Masses × 10^±mass, lengths × 10^±length (by default the range, 10^±15 and 10^±9).
void same_in_units(const RandomSystem& s, int mass = 15, int length = 9) {
  const Units u = *units(s.m().n(), mass, length);
  const RandomSystem t = in_units(s, u);
  const Snapshot<Q> exact = snapshot(s.m(), s.x, Input<Q>{Q(0), s.u});
  const auto model = t.m().cast<double>();
  const Snapshot<double> x = snapshot(model, State<double>{vec_cast<double>(t.x.q), vec_cast<double>(t.x.qd)},
                                      Input<double>{0.0, vec_cast<double>(t.u)});
  RC_ASSERT(is_symmetric_positive_definite<double>(x.M));
  RC_ASSERT(domain(x, s.I).violations.empty());
  const GuardResult<Q> e = guard(exact, s.I);
  const GuardResult<double> g = guard(x, s.I);
  RC_ASSERT(g.kind == e.kind);
  RC_ASSERT(g.touching == e.touching);
  RC_ASSERT(g.scope == e.scope);
  RC_ASSERT(g.stays == e.stays);
  RC_ASSERT(g.outlet == e.outlet);
  RC_ASSERT(g.admissible.size() == e.admissible.size());
  const Q force_unit = u.alpha * u.beta;
  for (std::size_t i = 0; i < g.admissible.size(); ++i) {
    const Candidate<double>& a = g.admissible[i];
    const Candidate<Q>& b = e.admissible[i];
    RC_ASSERT(a.mode == b.mode);
    RC_ASSERT(a.slip == b.slip);
    RC_ASSERT(a.motion_unique == b.motion_unique);
    RC_ASSERT(a.force_unique == b.force_unique);
    // The terms of a force: the largest of the candidate's forces (rows of one contact share a unit),
    // and the size of f and M qd⁻ (the generators' rows A are of size 1).
    Q largest = detail::abs_values(exact.f).maxCoeff() + detail::abs_values(Vec<Q>(exact.M * exact.qd)).maxCoeff();
    if (b.force.size()) largest += detail::abs_values(b.force).maxCoeff();
    // The terms of the motion, in the original units: |qd⁻| (an impact) or |M⁻¹||f|, and |M⁻¹||Aᵀ|
    // times the largest force (a witness of a set of forces may use any row).
    const Vec<Q> force_terms = detail::abs_values(exact.Minv) * (detail::abs_values(Mat<Q>(exact.A.transpose())) * Vec<Q>::Constant(exact.A.rows(), largest));
    const Vec<Q> base_terms = e.kind == Case::impulsive ? detail::abs_values(exact.qd) : Vec<Q>(detail::abs_values(exact.Minv) * detail::abs_values(exact.f));
    if (b.motion_unique) same_up_to(a.motion, b.motion, u.D, Vec<Q>(base_terms + force_terms));
    if (b.force_unique)
      same_up_to(a.force, b.force, Vec<Q>(Vec<Q>::Constant(b.force.size(), force_unit)), Vec<Q>(Vec<Q>::Constant(b.force.size(), largest)));
  }
  RC_CLASSIFY(e.kind == Case::impulsive, "impact");
  RC_CLASSIFY(e.admissible.size() != 1, "empty or several");
  RC_CLASSIFY(u.alpha > Q(1000) || u.alpha < Q(1) / Q(1000), "|log α| > 3");
}

/// An impact of `g`'s systems, asked in any units.
void impact_in_units(rc::Gen<RandomSystem> g) {
  const auto s = *with_velocity(std::move(g), Velocity::impact);
  RC_PRE(s.has_value());
  RC_LOG() << *s;
  same_in_units(*s);
}

RC_GTEST_PROP(Units, FrictionlessGuardInAnyUnits, ()) { same_in_units(*random_system(2)); }
RC_GTEST_PROP(Units, FrictionlessImpactInAnyUnits, ()) { impact_in_units(random_system(2)); }
RC_GTEST_PROP(Units, PlanarFrictionGuardInAnyUnits, ()) { same_in_units(*random_friction_system(2)); }
RC_GTEST_PROP(Units, PlanarFrictionImpactInAnyUnits, ()) { impact_in_units(random_friction_system(2)); }
RC_GTEST_PROP(Units, SpatialFrictionGuardInAnyUnits, ()) { same_in_units(*random_spatial_friction_system()); }

}  // namespace
}  // namespace rbhd::testing
