// Property tests on random frictionless polyhedral systems, in exact rational arithmetic unless said.
// Each property names the proof in proofs/ that it checks.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "generators.hpp"
#include "rbhd/solve/linear.hpp"

#include <algorithm>

namespace rbhd::testing {
namespace {

using Q = rational;

Mat<Q> rows_of(const Snapshot<Q>& x, Mode J) {
  Mat<Q> A(J.size(), x.n());
  Eigen::Index r = 0;
  for (auto i : J.indices()) A.row(r++) = x.A.row(static_cast<Eigen::Index>(i));
  return A;
}

Mat<Q> kernel(const Mat<Q>& A) { return solve_affine<Q>(A, Vec<Q>::Zero(A.rows())).nullspace; }

Q energy(const Mat<Q>& M, const Vec<Q>& qd) { return qd.dot(M * qd) / 2; }

// proofs/transitions.md
RC_GTEST_PROP(Properties, TransitionsSymmetricIrreflexiveUnion, ()) {
  const auto s = *random_system();
  const auto J = modes(s.m());
  const auto Gamma = transitions(J.list());
  for (const auto& t : Gamma) {
    RC_ASSERT(t.from != t.to);
    RC_ASSERT(J.contains(t.from | t.to));
    RC_ASSERT(std::find(Gamma.begin(), Gamma.end(), Transition{t.to, t.from}) != Gamma.end());
  }
  std::size_t expected = 0;  // and nothing is missing: Γ is the whole definition (2)
  for (Mode I : J.list())
    for (Mode K : J.list()) expected += I != K && J.contains(I | K);
  RC_ASSERT(Gamma.size() == expected);
  RC_CLASSIFY(Gamma.size() > 10, "|Γ| > 10");
}

// proofs/modes_subsets.md
RC_GTEST_PROP(Properties, ModesClosedUnderSubsets, ()) {
  const auto s = *random_system();
  const auto J = modes(s.m());
  const ConstraintSet& K = s.m().constraints();
  for (const auto& w : J.modes) {
    const Vec<Q> a = s.m().gaps(w.q);  // the witness is exact
    for (std::size_t k = 0; k < K.size(); ++k) {
      RC_ASSERT(a[static_cast<Eigen::Index>(k)] >= 0);
      if (w.mode.contains(k)) RC_ASSERT(a[static_cast<Eigen::Index>(k)] == 0);
    }
    for_each_subset(w.mode, [&](Mode sub) {
      if (K.alpha_closed(sub)) RC_ASSERT(J.contains(sub));
    });
  }
  RC_ASSERT(J.contains(Mode()));
  for (const auto& e : J.excluded) {  // each exclusion's Farkas certificate is exact
    RC_ASSERT((s.m().gap_matrix().transpose() * e.farkas).isZero());
    RC_ASSERT(s.m().gap_offsets().dot(e.farkas) == -1);
    for (auto k : K.normals().minus(e.normals).indices()) RC_ASSERT(e.farkas[static_cast<Eigen::Index>(k)] >= 0);
    RC_ASSERT(!J.contains(e.normals));
  }
  RC_CLASSIFY(!J.excluded.empty(), "some set excluded");
}

// proofs/reset_projection.md
RC_GTEST_PROP(Properties, ResetProjects, ()) {
  const auto s = *random_system();
  const Mode J = *touching_mode(s);
  const auto x = snapshot(s.m(), s.x);
  const auto r = reset(x, s.I, J);
  RC_ASSERT(r.q == s.x.q);
  RC_ASSERT((rows_of(x, J) * r.qd).isZero());
  RC_ASSERT(r.motion_unique);
  const auto again = reset(s.m(), J, J, State<Q>{r.q, r.qd});  // idempotent
  RC_ASSERT(again.qd == r.qd);
}

RC_GTEST_PROP(Properties, ResetIsMOrthogonalProjection, ()) {
  const auto s = *random_system();
  const Mode J = *touching_mode(s);
  const auto x = snapshot(s.m(), s.x);
  const auto r = reset(x, s.I, J);
  // Independent formulation: qd⁺ = Z (Zᵀ M Z)⁻¹ Zᵀ M qd⁻ for a basis Z of ker A_J.
  const Mat<Q> Z = kernel(rows_of(x, J));
  const Vec<Q> expected = Z.cols() == 0 ? Vec<Q>(Vec<Q>::Zero(x.n()))
                                        : Vec<Q>(Z * inverse<Q>(Z.transpose() * x.M * Z) * Z.transpose() * x.M * x.qd);
  RC_ASSERT(r.qd == expected);
  RC_CLASSIFY(!r.force_unique, "dependent rows");
}

RC_GTEST_PROP(Properties, ResetNeverIncreasesEnergy, ()) {
  const auto s = *random_system();
  const Mode J = *touching_mode(s);
  const auto x = snapshot(s.m(), s.x);
  const auto r = reset(x, s.I, J);
  const Q before = energy(x.M, x.qd), after = energy(x.M, r.qd);
  RC_ASSERT(after <= before);
  RC_ASSERT(before - after == energy(x.M, Vec<Q>(x.qd - r.qd)));  // the loss is the jump's energy
}

// proofs/flow_gauss.md
RC_GTEST_PROP(Properties, FlowSatisfiesConstraints, ()) {
  const auto s = *random_system(2, *rc::gen::arbitrary<bool>());
  const auto x = snapshot(s.m(), s.x, Input<Q>{Q(0), s.u});
  const auto f = flow(x, s.I);
  const Mat<Q> A = rows_of(x, s.I);
  RC_ASSERT((A * f.qdd).isZero());                              // A_J q̈ + Ȧ_J qd = 0 (Ȧ = 0)
  RC_ASSERT(x.M * f.qdd == x.f + A.transpose() * f.lambda);      // M q̈ = f + A_Jᵀ λ_J
  RC_ASSERT(f.motion_unique);
}

RC_GTEST_PROP(Properties, FlowGaussPrinciple, ()) {
  const auto s = *random_system(2, *rc::gen::arbitrary<bool>());
  const auto x = snapshot(s.m(), s.x, Input<Q>{Q(0), s.u});
  const auto f = flow(x, s.I);
  // q̈ minimises ½(a − M⁻¹f)ᵀM(a − M⁻¹f) on {A_J a = 0}: the gradient is M-orthogonal to ker A_J.
  const Mat<Q> Z = kernel(rows_of(x, s.I));
  RC_ASSERT((Z.transpose() * (x.M * f.qdd - x.f)).isZero());
}

RC_GTEST_PROP(Properties, FlowBlockEqualsPseudoInverse, ()) {
  const auto s = *random_system();
  const auto x = snapshot(s.m(), s.x, Input<Q>{Q(0), s.u});
  const Mat<Q> A = rows_of(x, s.I);
  const auto n = x.n(), m = A.rows();
  // Block form [[M, −Aᵀ], [A, 0]] [q̈; λ] = [f; −Ȧ qd].
  Mat<Q> KKT = Mat<Q>::Zero(n + m, n + m);
  KKT.topLeftCorner(n, n) = x.M;
  KKT.topRightCorner(n, m) = -A.transpose();
  KKT.bottomLeftCorner(m, n) = A;
  Vec<Q> rhs(n + m);
  Vec<Q> Adot(m);
  Eigen::Index r = 0;
  for (auto i : s.I.indices()) Adot[r++] = x.Adot_qd[static_cast<Eigen::Index>(i)];
  rhs << x.f, -Adot;
  const auto block = solve_affine<Q>(KKT, rhs);
  const bool full_rank = solve_affine<Q>(A, Vec<Q>::Zero(m)).rank == m;
  RC_CLASSIFY(full_rank, "A_J full row rank");
  const auto f = flow(x, s.I);
  RC_ASSERT(block.consistent);
  if (!full_rank) {  // the motion is still unique: every block solution has the same q̈
    RC_ASSERT((block.nullspace.topRows(n)).isZero());
    RC_ASSERT(Vec<Q>(block.particular.head(n)) == f.qdd);
    return;
  }
  // Pseudo-inverse form: q̈ = M_J† f − A_J†ᵀ Ȧ_J qd with Λ = (A M⁻¹ Aᵀ)⁻¹, A† = Λ A M⁻¹.
  const Mat<Q> Lambda = inverse<Q>(A * x.Minv * A.transpose());
  const Mat<Q> MJ = x.Minv - x.Minv * A.transpose() * Lambda * A * x.Minv;
  const Vec<Q> pseudo = MJ * x.f - (Lambda * A * x.Minv).transpose() * Adot;
  RC_ASSERT(block.unique());
  RC_ASSERT(Vec<Q>(block.particular.head(n)) == pseudo);
  RC_ASSERT(f.qdd == pseudo);
  RC_ASSERT(Vec<Q>(block.particular.tail(m)) == f.lambda);
}

// proofs/frictionless_unique.md
void check_unique(const RandomSystem& s, Case expected) {
  const auto x = snapshot(s.m(), s.x, Input<Q>{Q(0), s.u});
  const auto g = guard(x, s.I);
  RC_ASSERT(g.kind == expected);
  RC_ASSERT(g.admissible.size() == 1u);
  const auto& c = g.admissible.front();
  RC_ASSERT(c.motion_unique);
  RC_ASSERT(c.mode.subset_of(g.scope));
  RC_ASSERT((rows_of(x, c.mode) * c.motion).isZero());
  RC_ASSERT(g.stays == (c.mode == s.I));
  RC_CLASSIFY(!c.force_unique, "force not unique");
  RC_CLASSIFY(c.mode != s.I, "leaves I");
}

RC_GTEST_PROP(Properties, FrictionlessImpactUniqueAdmissible, ()) {
  const auto s = *with_velocity(random_system(), Velocity::impact);
  RC_PRE(s.has_value());
  check_unique(*s, Case::impulsive);
}

RC_GTEST_PROP(Properties, FrictionlessNonImpactUniqueAdmissible, ()) {
  const auto s = *with_velocity(random_system(), Velocity::resting);
  RC_PRE(s.has_value());
  check_unique(*s, Case::non_impulsive);
}

RC_GTEST_PROP(Properties, FrictionlessRedundantUniqueAdmissible, ()) {
  const bool hit = *rc::gen::arbitrary<bool>();
  const auto s = *with_velocity(random_system(1, true), hit ? Velocity::impact : Velocity::resting);
  RC_PRE(s.has_value());
  check_unique(*s, hit ? Case::impulsive : Case::non_impulsive);
}

// proofs/achievable_exact.md: every witness of Γ̃ is in its guard, and every transition a guard
// takes at a random state is in Γ̃.
RC_GTEST_PROP(Properties, AchievableWitnessesAndCompleteness, ()) {
  achievable_agrees_with_guards(*random_system(1, false, 3));  // Γ̃ enumerates every touching set, case and scope
}

// proofs/cross_scalar.md: double, mp50 and mp100 make the same decisions as rational and agree in value.
RC_GTEST_PROP(Properties, CrossScalarAgreement, ()) {
  const auto s = *random_system();
  const auto exact = guard(s.m(), s.I, s.x, Input<Q>{Q(0), s.u});
  agrees_with<double>(s, exact);
  agrees_with<mp50>(s, exact);
  agrees_with<mp100>(s, exact);
}

}  // namespace
}  // namespace rbhd::testing
