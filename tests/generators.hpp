// RapidCheck generators of random frictionless polyhedral systems, valid by construction:
// rational SPD mass matrices, bounded polytopes containing the origin, and states in domains.
#pragma once

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include "rbhd/rbhd.hpp"

#include <algorithm>
#include <iosfwd>
#include <optional>

namespace rbhd::testing {

struct RandomSystem {
  std::optional<PolyhedralModel<rational>> model;
  Mode I;                  ///< a mode whose domain holds x
  State<rational> x;
  Vec<rational> u;
  const PolyhedralModel<rational>& m() const { return *model; }
};
std::ostream& operator<<(std::ostream& os, const RandomSystem& s);

/// n ∈ [1, max_n]; M = L Lᵀ with L unit-free integer lower triangular (non-zero diagonal), so SPD;
/// the first n gap normals are independent and the (n+1)-th is a negative positive combination of
/// them, so {a ≥ 0} is a bounded simplex around the origin (d_k > 0); up to `extra` more random walls.
/// With `redundant` (n ≥ 2, no extra walls), one more wall c_i + c_j, d_i + d_j is added through the
/// face a_i = a_j = 0 and the state is put on it, so A_J has dependent rows there.
rc::Gen<RandomSystem> random_system(int max_extra = 2, bool redundant = false, int max_n = 4);

/// A point mass (n = 2) in a random convex polygon (a triangle around the origin and up to max_extra
/// more walls), random SPD M, each wall with probability 3/4 frictional: a tangential row ⊥ its normal
/// declared right after it, μ ∈ {0, 1/3, 1/2, 1, 2}; Coulomb sliding. The state is on a random face,
/// I a random α-closed set of touching rows, qd random in ker A_I (zero with probability 1/4).
rc::Gen<RandomSystem> random_friction_system(int max_extra = 2);

/// A point mass in 3-D (random SPD M) in a random tetrahedron, with probability 1/2 a second copy of
/// its first wall (dependent rows at one contact, as a box's corners on a floor); each wall with
/// probability 3/4 frictional with two tangential rows ⊥ its normal, μ ∈ {0, 1/3, 1/2, 1, 2};
/// Coulomb sliding, or none with probability 1/4. The state touches at most two walls (and the copy),
/// I is a random α-closed set of touching rows, qd random in ker A_I (zero with probability 1/4).
rc::Gen<RandomSystem> random_spatial_friction_system();

/// Puts s, whose model has the rows C and offsets d, on a face: the normals of N touch (N shrunk from
/// its last row until some configuration realises it) and the other normals hold — strictly when
/// `strict`; I is a random α-closed set of the touching rows, qd random in ker A_I (zero with
/// probability 1/4) and u random. Shared by the generators above.
void place_on_face(RandomSystem& s, const Mat<rational>& C, const Vec<rational>& d, Mode N, bool strict);

/// Velocity choices: `Kind::impact` makes some touching normal outside I approach (A_k qd < 0),
/// `Kind::resting` makes none approach, `Kind::any` leaves qd random in ker A_I.
enum class Velocity { any, impact, resting };
/// A system whose state meets the velocity choice (or nothing when the geometry forbids it).
rc::Gen<std::optional<RandomSystem>> with_velocity(rc::Gen<RandomSystem> g, Velocity v);

/// A random α-closed mode touching at x (the target of a reset).
rc::Gen<Mode> touching_mode(const RandomSystem& s);

/// The guard of `s` in S decides as `exact` (rational) does — case, scope, stays, outlet, the
/// admissible modes and their slips — and its unique motions agree within the scalar's tolerance
/// (proofs/cross_scalar.md). A witness of a non-unique motion need not coincide.
template <class S> void agrees_with(const RandomSystem& s, const GuardResult<rational>& exact) {
  const auto model = s.m().template cast<S>();
  const auto g = guard(model, s.I, State<S>{vec_cast<S>(s.x.q), vec_cast<S>(s.x.qd)}, Input<S>{S(0), vec_cast<S>(s.u)});
  RC_ASSERT(g.kind == exact.kind);
  RC_ASSERT(g.scope == exact.scope);
  RC_ASSERT(g.stays == exact.stays);
  RC_ASSERT(g.outlet == exact.outlet);
  RC_ASSERT(g.admissible.size() == exact.admissible.size());
  for (std::size_t i = 0; i < g.admissible.size(); ++i) {
    RC_ASSERT(g.admissible[i].mode == exact.admissible[i].mode);
    RC_ASSERT(g.admissible[i].slip == exact.admissible[i].slip);
    if (!exact.admissible[i].motion_unique) continue;
    const Vec<S> m = vec_cast<S>(exact.admissible[i].motion);
    const S scale = std::max<S>(S(1), max_abs<S>(Mat<S>(m)));
    for (Eigen::Index j = 0; j < m.size(); ++j)
      RC_ASSERT(abs_value(S(g.admissible[i].motion[j] - m[j])) <= S(1024) * Tolerance<S>::absolute(scale));
  }
}

/// Γ̃ of `s` is consistent with its guards (proofs/achievable_exact.md): every witness of Γ̃ lies in
/// its guard, and every transition the guard takes at `s`'s state is in Γ̃.
inline void achievable_agrees_with_guards(const RandomSystem& s) {
  const Input<rational> in{rational(0), s.u};
  const auto A = achievable(s.m(), in);
  for (const auto& t : A.transitions) {
    const auto g = guard(s.m(), t.from, State<rational>{t.q, t.qd}, in);
    RC_ASSERT(std::find(g.next.begin(), g.next.end(), t.to) != g.next.end());
  }
  const auto g = guard(s.m(), s.I, s.x, in);
  for (Mode J : g.next) RC_ASSERT(A.find(s.I, J).has_value());
  RC_CLASSIFY(!g.next.empty(), "the state leaves I");
}

}  // namespace rbhd::testing
