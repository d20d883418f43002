// Friction: tangential rows, Coulomb sliding, stick and slip, Painlevé (proofs/friction_floor.md,
// proofs/friction_corner.md, proofs/painleve.md).
#include "testing.hpp"

namespace rbhd::testing {
namespace {

/// A point mass on a floor: normal "n" (a = y), tangential "t" (row [1, 0], coefficient μ).
template <class S> PolyhedralModel<S> floor_model(const Mat<S>& M, const S& mu,
                                                  SlidingFriction sliding = SlidingFriction::coulomb) {
  ConstraintSet K;
  K.add_normal("n");
  K.add_tangential("t", "n");
  Mat<S> C(2, 2);
  C << S(0), S(1), S(1), S(0);
  Vec<S> friction(2);
  friction << S(0), mu;
  return PolyhedralModel<S>(K, M, C, Vec<S>(Vec<S>::Zero(2)), friction, {}, sliding);
}

template <class S> Mat<S> isotropic(const S& m) { return m * Mat<S>::Identity(2, 2); }

/// The Painlevé mass matrix of proofs/painleve.md: [[1, 1], [1, 2]].
template <class S> Mat<S> coupled() {
  Mat<S> M(2, 2);
  M << S(1), S(1), S(1), S(2);
  return M;
}

template <class S> std::vector<std::string> described(const ConstraintSet& K, const GuardResult<S>& g) {
  std::vector<std::string> r;
  for (const auto& c : g.admissible) {
    std::string s = K.label(c.mode);
    for (const auto& [i, sign] : c.slip) s += " " + K[i].name + (sign > 0 ? "+" : "-");
    r.push_back(s);
  }
  return r;
}

template <class S> class Friction : public ::testing::Test {};
TYPED_TEST_SUITE(Friction, Scalars);

using L = std::vector<std::string>;

// At rest on the floor, pressed down: sticks iff |u_x| ≤ μ(−u_y), else slides along u_x.
TYPED_TEST(Friction, FloorStickOrSlideAtRest) {
  using S = TypeParam;
  const S m = v<S>("3"), mu = v<S>("1/2");
  const auto model = floor_model<S>(isotropic<S>(m), mu);
  const auto& K = model.constraints();
  const auto at_rest = state<S>({"5", "0"}, {"0", "0"});
  struct Row { const char* ux; const char* uy; L expected; };
  for (const Row& r : {Row{"1", "-4", L{"nt"}}, Row{"2", "-4", L{"nt"}}, Row{"-2", "-4", L{"nt"}},
                       Row{"3", "-4", L{"n t+"}}, Row{"-5/2", "-4", L{"n t-"}}, Row{"0", "-1", L{"nt"}}}) {
    const auto g = guard(model, K.mode({"n"}), at_rest, input<S>({r.ux, r.uy}));
    EXPECT_EQ(g.kind, Case::non_impulsive);
    ASSERT_EQ(described<S>(K, g), r.expected) << r.ux << ", " << r.uy;
    const auto& c = g.admissible[0];
    const S ux = v<S>(r.ux), uy = v<S>(r.uy);
    EXPECT_TRUE(same<S>(c.force[0], S(-uy)));  // λ_n = −u_y
    if (c.slip.empty()) {
      EXPECT_TRUE(same<S>(c.force[1], S(-ux)));  // λ_t = −u_x
      EXPECT_TRUE(same<S>(c.motion, vec<S>({"0", "0"})));
    } else {
      const S s = S(c.slip.begin()->second);
      EXPECT_TRUE(same<S>(c.motion[0], S((ux + mu * s * uy) / m)));  // ẍ = (u_x + μ s u_y)/m
      EXPECT_TRUE(same<S>(c.motion[1], S(0)));
    }
  }
}

// A plastic impact on the floor sticks iff |ẋ⁻| ≤ μ|ẏ⁻|, else slides with ẋ⁺ = ẋ⁻ − μ|ẏ⁻| sign(ẋ⁻).
TYPED_TEST(Friction, FloorPlasticImpactStickOrSlide) {
  using S = TypeParam;
  const S m = v<S>("2"), mu = v<S>("1/3");
  const auto model = floor_model<S>(isotropic<S>(m), mu);
  const auto& K = model.constraints();
  struct Row { const char* xd; const char* yd; L expected; const char* xd_plus; };
  for (const Row& r : {Row{"1", "-3", L{"nt"}, "0"}, Row{"-1", "-3", L{"nt"}, "0"}, Row{"1/2", "-3", L{"nt"}, "0"},
                       Row{"2", "-3", L{"n t+"}, "1"}, Row{"-7", "-6", L{"n t-"}, "-5"}}) {
    const auto x = state<S>({"0", "0"}, {r.xd, r.yd});
    const auto g = guard(model, Mode(), x);
    EXPECT_EQ(g.kind, Case::impulsive);
    ASSERT_EQ(described<S>(K, g), r.expected) << r.xd << ", " << r.yd;
    const auto& c = g.admissible[0];
    EXPECT_TRUE(same<S>(c.motion, Vec<S>(vec<S>({r.xd_plus, "0"}))));
    EXPECT_TRUE(same<S>(c.force[0], S(-m * v<S>(r.yd))));  // P̂_n = m|ẏ⁻|
    // The reset with the guard's slip gives the same velocity.
    const auto R = reset(model, Mode(), c.mode, x, c.slip);
    EXPECT_TRUE(same<S>(R.qd, c.motion));
  }
}

// Driven into a corner whose walls both have friction: rest, sticking, unique motion, a set of impulses.
TYPED_TEST(Friction, CornerComesToRestSticking) {
  using S = TypeParam;
  ConstraintSet K;
  K.add_normal("f");
  K.add_tangential("ft", "f");
  K.add_normal("w");
  K.add_tangential("wt", "w");
  Mat<S> C(4, 2);
  C << S(0), S(1), S(1), S(0), S(1), S(0), S(0), S(1);
  Vec<S> mu(4);
  mu << S(0), v<S>("1/4"), S(0), v<S>("1/2");
  const S m = v<S>("3/2");
  const PolyhedralModel<S> model(K, isotropic<S>(m), C, Vec<S>(Vec<S>::Zero(4)), mu);
  const auto g = guard(model, Mode(), state<S>({"0", "0"}, {"-1", "-1"}));
  ASSERT_EQ(described<S>(K, g), L{"{f,ft,w,wt}"});
  const auto& c = g.admissible[0];
  EXPECT_TRUE(c.motion_unique);
  EXPECT_FALSE(c.force_unique);
  EXPECT_TRUE(same<S>(c.motion, vec<S>({"0", "0"})));
  EXPECT_TRUE(same<S>(S(c.force[0] + c.force[3]), m));  // P̂_f + P̂_wt = m
  EXPECT_TRUE(same<S>(S(c.force[1] + c.force[2]), m));  // P̂_ft + P̂_w = m
  const Vec<S> U = admissibility(snapshot(model, state<S>({"0", "0"}, {"-1", "-1"})), c.mode.indices(), c.force);
  for (Eigen::Index i = 0; i < U.size(); ++i) EXPECT_GE(U[i], S(0));
  // At rest, pushed into the corner: the same mode, q̈ = 0, forces non-unique.
  const auto rest = guard(model, g.admissible[0].mode, state<S>({"0", "0"}, {"0", "0"}), input<S>({"-1", "-2"}));
  ASSERT_EQ(described<S>(K, rest), L{"{f,ft,w,wt}"});
  EXPECT_TRUE(rest.stays);
  EXPECT_FALSE(rest.admissible[0].force_unique);
}

// Painlevé, inconsistent: sliding left (s = −1) with μ = 2 and f = (1, 0), no mode is admissible.
TYPED_TEST(Friction, PainleveInconsistent) {
  using S = TypeParam;
  const auto model = floor_model<S>(coupled<S>(), v<S>("2"));
  const auto& K = model.constraints();
  const auto x = state<S>({"0", "0"}, {"-1", "0"});
  const auto g = guard(model, K.mode({"n"}), x, input<S>({"1", "0"}));
  EXPECT_EQ(g.kind, Case::non_impulsive);
  EXPECT_TRUE(g.admissible.empty());
  EXPECT_FALSE(g.stays);
  EXPECT_TRUE(g.next.empty());
  EXPECT_TRUE(g.outlet);  // the sliding flow's λ_n = f_y − f_x < 0
  const auto f = flow(model, K.mode({"n"}), x, input<S>({"1", "0"}));
  EXPECT_TRUE(same<S>(f.lambda[0], S(-1)));
  EXPECT_EQ(f.slip.at(1), -1);
  // Sliding right (s = +1), A_n M⁻¹ B = 1 + μ = 3 > 0: exactly one answer.
  EXPECT_EQ(guard(model, K.mode({"n"}), state<S>({"0", "0"}, {"1", "0"}), input<S>({"1", "0"})).admissible.size(), 1u);
}

// Painlevé, indeterminate: the same with f = (0, 1): both liftoff and sliding are admissible.
TYPED_TEST(Friction, PainleveIndeterminate) {
  using S = TypeParam;
  const auto model = floor_model<S>(coupled<S>(), v<S>("2"));
  const auto& K = model.constraints();
  const auto g = guard(model, K.mode({"n"}), state<S>({"0", "0"}, {"-1", "0"}), input<S>({"0", "1"}));
  ASSERT_EQ(described<S>(K, g), (L{"0", "n t-"}));
  EXPECT_TRUE(same<S>(g.admissible[0].motion, vec<S>({"-1", "1"})));  // q̈ = M⁻¹ f
  EXPECT_TRUE(same<S>(g.admissible[1].force[0], S(1)));                // λ_n = f_y − f_x
  EXPECT_TRUE(same<S>(g.admissible[1].motion, vec<S>({"2", "0"})));
  EXPECT_TRUE(g.stays);
  EXPECT_EQ(g.next, std::vector<Mode>{Mode()});
}

// With 1 + μ s = 0 the sliding equations are singular: inconsistent unless f_y = f_x, and then the
// motion itself is not unique.
TYPED_TEST(Friction, PainleveSingular) {
  using S = TypeParam;
  const auto model = floor_model<S>(coupled<S>(), v<S>("1"));
  const auto& K = model.constraints();
  const auto x = state<S>({"0", "0"}, {"-1", "0"});
  EXPECT_THROW(flow(model, K.mode({"n"}), x, input<S>({"1", "0"})), Error);
  try {
    flow(model, K.mode({"n"}), x, input<S>({"1", "0"}));
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), "singular_constraints");
  }
  const auto f = flow(model, K.mode({"n"}), x, input<S>({"1", "1"}));
  EXPECT_FALSE(f.motion_unique);
  EXPECT_FALSE(f.force_unique);
}

// At an impact a single planar contact has exactly one admissible element for any SPD M and μ
// (proofs/painleve.md): with M = [[1, 1], [1, 2]] and μ = 2 it sticks iff 3ẋ + 5ẏ ≤ 0, else slides
// with s = +1. A reset forced to the wrong slip is rejected by the guard, and it would gain energy.
TYPED_TEST(Friction, PainleveImpact) {
  using S = TypeParam;
  const auto model = floor_model<S>(coupled<S>(), v<S>("2"));
  const auto& K = model.constraints();
  struct Row { const char* xd; const char* yd; L expected; Vec<S> impulse, qd_plus; };
  for (const Row& r : {Row{"2", "-1", L{"n t+"}, vec<S>({"1/3"}), vec<S>({"1/3", "0"})},
                       Row{"1", "-1", L{"nt"}, vec<S>({"1", "0"}), vec<S>({"0", "0"})},
                       Row{"-1", "-1", L{"nt"}, vec<S>({"3", "2"}), vec<S>({"0", "0"})},
                       Row{"5", "-3", L{"nt"}, vec<S>({"1", "-2"}), vec<S>({"0", "0"})},  // on the cone's edge
                       Row{"1/4", "-1", L{"nt"}, vec<S>({"7/4", "3/4"}), vec<S>({"0", "0"})}}) {
    const auto g = guard(model, Mode(), state<S>({"0", "0"}, {r.xd, r.yd}));
    ASSERT_EQ(described<S>(K, g), r.expected) << r.xd << ", " << r.yd;
    EXPECT_TRUE(same<S>(g.admissible[0].force, r.impulse));
    EXPECT_TRUE(same<S>(g.admissible[0].motion, r.qd_plus));
  }
  const auto low = floor_model<S>(coupled<S>(), v<S>("1/4"));
  const auto g = guard(low, Mode(), state<S>({"0", "0"}, {"-1", "-1"}));
  ASSERT_EQ(described<S>(K, g), L{"n t-"});
  EXPECT_TRUE(same<S>(g.admissible[0].force, vec<S>({"4/3"})));
  EXPECT_TRUE(same<S>(g.admissible[0].motion, vec<S>({"-5/3", "0"})));
  // The pre-impact slip direction, forced: qd⁺ = (−17/12, 0) slides against s, energy 25/32 → 289/288.
  const auto forced = reset(model, Mode(), K.mode({"n"}), state<S>({"0", "0"}, {"1/4", "-1"}), Slip{{1, +1}});
  EXPECT_TRUE(same<S>(forced.qd, vec<S>({"-17/12", "0"})));
  const auto energy = [](const Vec<S>& qd) { return S(qd.dot(coupled<S>() * qd) / S(2)); };
  EXPECT_TRUE(same<S>(energy(vec<S>({"1/4", "-1"})), v<S>("25/32")));
  EXPECT_TRUE(same<S>(energy(forced.qd), v<S>("289/288")));
}

// In 3-D two tangential rows per contact form a friction pyramid (docs/conventions.md §2): a point on the floor
// z = 0 sticks iff |u_x| ≤ μ(−u_z) and |u_y| ≤ μ(−u_z); otherwise each violated row slides.
TYPED_TEST(Friction, PyramidIn3D) {
  using S = TypeParam;
  ConstraintSet K;
  K.add_normal("n");
  K.add_tangential("x", "n");
  K.add_tangential("y", "n");
  Mat<S> C(3, 3);
  C << S(0), S(0), S(1), S(1), S(0), S(0), S(0), S(1), S(0);
  Vec<S> mu(3);
  mu << S(0), S(1), S(1);
  const PolyhedralModel<S> model(K, Mat<S>(Mat<S>::Identity(3, 3)), C, Vec<S>(Vec<S>::Zero(3)), mu);
  const auto rest = state<S>({"0", "0", "0"}, {"0", "0", "0"});
  const auto decide = [&](std::initializer_list<const char*> u) { return described<S>(K, guard(model, K.mode({"n"}), rest, input<S>(u))); };
  EXPECT_EQ(decide({"1", "-1", "-2"}), L{"nxy"});     // inside the pyramid (a cone would say the same)
  EXPECT_EQ(decide({"3/2", "3/2", "-2"}), L{"nxy"});  // inside the pyramid, outside the cone |u_t| ≤ μ(−u_z)
  EXPECT_EQ(decide({"3", "1", "-2"}), L{"ny x+"});    // x slides, y sticks
  EXPECT_EQ(decide({"-3", "-5", "-2"}), L{"n x- y-"});
}

// sliding_friction "none": the chapter's literal flow (4), no sliding force.
TYPED_TEST(Friction, SlidingNoneIsChapterFlow) {
  using S = TypeParam;
  const auto model = floor_model<S>(isotropic<S>(S(2)), v<S>("1/2"), SlidingFriction::none);
  const auto& K = model.constraints();
  const auto g = guard(model, K.mode({"n"}), state<S>({"0", "0"}, {"0", "0"}), input<S>({"3", "-4"}));
  ASSERT_EQ(described<S>(K, g), L{"n"});
  EXPECT_TRUE(same<S>(g.admissible[0].motion, vec<S>({"3/2", "0"})));
  const auto f = flow(model, K.mode({"n"}), state<S>({"0", "0"}, {"1", "0"}), input<S>({"3", "-4"}));
  EXPECT_TRUE(same<S>(f.qdd, vec<S>({"3/2", "0"})));
  EXPECT_TRUE(f.slip.empty());
}

}  // namespace
}  // namespace rbhd::testing
