// Golden tests of the chapter's Section 2 example, one per equation (proofs/chapter_example.md):
// exact in rational, within the scalar's tolerance in double and mp50.
#include "testing.hpp"

namespace rbhd::testing {
namespace {

template <class S> class Chapter : public ::testing::Test {
 protected:
  const S m = v<S>("3/2");
  const PolyhedralModel<S> model = chapter_example<S>(m);
  const ConstraintSet& K = model.constraints();
  Mode M(const std::string& label) const { return mode(K, label); }
  GuardResult<S> G(const std::string& I, State<S> x, std::initializer_list<const char*> u = {"0", "0"}) const {
    return guard(model, M(I), x, input<S>(u));
  }
};
TYPED_TEST_SUITE(Chapter, Scalars);

// (12) 𝒥 = {0, 1, 2, 3, 4, 12, 14, 23, 34}, each with a witness configuration in its position set.
TYPED_TEST(Chapter, Eq12_Modes) {
  using S = TypeParam;
  const ModeSet<S> J = modes(this->model);
  EXPECT_EQ(labels<S>(this->K, J.list()),
            (std::vector<std::string>{"0", "1", "2", "3", "4", "12", "14", "23", "34"}));
  EXPECT_EQ(J.exact, ScalarTraits<S>::is_exact);
  for (const auto& w : J.modes) {
    const Vec<S> a = this->model.gaps(w.q);
    for (std::size_t k = 0; k < 4; ++k) {
      const S ak = a[static_cast<Eigen::Index>(k)];
      EXPECT_TRUE(ak >= S(0) || same<S>(ak, S(0))) << this->K.label(w.mode);
      if (w.mode.contains(k)) {
        EXPECT_TRUE(same<S>(ak, S(0))) << this->K.label(w.mode);
      }
    }
  }
  for (const char* excluded : {"13", "24", "123", "124", "134", "234", "1234"})
    EXPECT_FALSE(J.contains(this->M(excluded))) << excluded;
  // The minimal excluded sets are 13 and 24, each with a Farkas certificate: Σ y_k a_k(q) ≡ −1.
  ASSERT_EQ(J.excluded.size(), 2u);
  EXPECT_EQ(this->K.label(J.excluded[0].normals), "13");
  EXPECT_EQ(this->K.label(J.excluded[1].normals), "24");
  for (const auto& e : J.excluded) {
    EXPECT_TRUE(same<S>(Vec<S>(this->model.gap_matrix().transpose() * e.farkas), vec<S>({"0", "0"})));
    EXPECT_TRUE(same<S>(S(this->model.gap_offsets().dot(e.farkas)), S(-1)));
    for (std::size_t k = 0; k < 4; ++k)
      if (!e.normals.contains(k)) {
        EXPECT_GE(e.farkas[static_cast<Eigen::Index>(k)], S(0));
      }
  }
}

// (13) Γ is exactly the 40 pairs listed.
TYPED_TEST(Chapter, Eq13_Transitions) {
  const auto Gamma = transitions(modes(this->model).list());
  std::set<std::pair<std::string, std::string>> got;
  for (const auto& t : Gamma) got.insert({this->K.label(t.from), this->K.label(t.to)});
  const std::set<std::pair<std::string, std::string>> expected = {
      {"0", "1"},   {"0", "2"},   {"0", "3"},  {"0", "4"},  {"0", "12"}, {"0", "14"}, {"0", "23"}, {"0", "34"},
      {"1", "0"},   {"1", "2"},   {"1", "4"},  {"1", "12"}, {"1", "14"}, {"12", "0"}, {"12", "1"}, {"12", "2"},
      {"2", "0"},   {"2", "1"},   {"2", "3"},  {"2", "12"}, {"2", "23"}, {"14", "0"}, {"14", "1"}, {"14", "4"},
      {"3", "0"},   {"3", "2"},   {"3", "4"},  {"3", "23"}, {"3", "34"}, {"23", "0"}, {"23", "2"}, {"23", "3"},
      {"4", "0"},   {"4", "1"},   {"4", "3"},  {"4", "14"}, {"4", "34"}, {"34", "0"}, {"34", "3"}, {"34", "4"}};
  EXPECT_EQ(Gamma.size(), 40u);
  EXPECT_EQ(got, expected);
}

// (14)–(18) domains: interior, boundary, corner and outside states.
TYPED_TEST(Chapter, Eq14to18_Domains) {
  using S = TypeParam;
  const auto in = [&](const std::string& I, State<S> x) { return domain(this->model, this->M(I), x).in_domain; };
  EXPECT_TRUE(in("0", state<S>({"0", "0"}, {"5", "-7"})));
  EXPECT_TRUE(in("0", state<S>({"2", "1"}, {"1", "1"})));       // a corner belongs to D_0 too (14)
  EXPECT_FALSE(in("0", state<S>({"3", "0"}, {"0", "0"})));      // a_2 = −3
  EXPECT_TRUE(in("1", state<S>({"-1", "1"}, {"4", "0"})));      // −1 ≤ x ≤ 2, y = 1, ẏ = 0 (15)
  EXPECT_FALSE(in("1", state<S>({"1/2", "1"}, {"4", "1/3"})));  // ẏ ≠ 0
  EXPECT_FALSE(in("1", state<S>({"5/2", "1"}, {"0", "0"})));    // x > 2 violates a_2
  EXPECT_TRUE(in("2", state<S>({"3/2", "0"}, {"1", "2"})));     // y = 2x − 3, ẏ = 2ẋ (15)
  EXPECT_FALSE(in("2", state<S>({"3/2", "0"}, {"1", "1"})));
  EXPECT_TRUE(in("3", state<S>({"-2", "-1"}, {"1", "0"})));     // (16)
  EXPECT_TRUE(in("4", state<S>({"-3/2", "0"}, {"1", "2"})));    // y = 2x + 3 (16)
  EXPECT_FALSE(in("4", state<S>({"-1/2", "0"}, {"1", "2"})));
  EXPECT_TRUE(in("12", state<S>({"2", "1"}, {"0", "0"})));      // (17)
  EXPECT_TRUE(in("14", state<S>({"-1", "1"}, {"0", "0"})));
  EXPECT_TRUE(in("23", state<S>({"1", "-1"}, {"0", "0"})));     // (18)
  EXPECT_TRUE(in("34", state<S>({"-2", "-1"}, {"0", "0"})));
  EXPECT_FALSE(in("12", state<S>({"2", "1"}, {"1", "0"})));
  // The report names each violated condition.
  const auto r = domain(this->model, this->M("12"), state<S>({"2", "1"}, {"1", "0"}));
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(this->K[r.violations[0].constraint].name, "2");
  EXPECT_EQ(r.violations[0].kind, DomainViolation<S>::Kind::velocity);
  EXPECT_TRUE(same<S>(r.violations[0].value, v<S>("-2")));
}

// (19) every flow at several rational m, u, with the multipliers λ_J (docs/conventions.md §2's sign convention).
TYPED_TEST(Chapter, Eq19_Flows) {
  using S = TypeParam;
  for (const char* mass : {"1", "3/2", "7"}) {
    const S m = v<S>(mass);
    const auto model = chapter_example<S>(m);
    for (auto [sx, sy] : {std::pair{"2", "-5/3"}, std::pair{"-1/4", "3"}, std::pair{"0", "0"}}) {
      const S ux = v<S>(sx), uy = v<S>(sy);
      const Input<S> in{S(0), vec<S>({sx, sy})};
      const auto F = [&](const std::string& I, State<S> x) { return flow(model, this->M(I), x, in); };
      const auto q2 = [&](const S& a, const S& b) { Vec<S> r(2); r << a, b; return r; };
      const auto l1 = [&](const S& a) { Vec<S> r(1); r << a; return r; };
      EXPECT_TRUE(same<S>(F("0", state<S>({"0", "0"}, {"1", "2"})).qdd, q2(ux / m, uy / m)));
      for (const char* I : {"1", "3"}) {
        const auto f = F(I, state<S>({"0", I == std::string("1") ? "1" : "-1"}, {"3", "0"}));
        EXPECT_TRUE(same<S>(f.qdd, q2(ux / m, S(0)))) << I;
        EXPECT_TRUE(same<S>(f.lambda, l1(I == std::string("1") ? uy : S(-uy)))) << I;
      }
      const Vec<S> f24 = q2(ux / (S(5) * m) + S(2) * uy / (S(5) * m), S(2) * ux / (S(5) * m) + S(4) * uy / (S(5) * m));
      const auto f2 = F("2", state<S>({"3/2", "0"}, {"1", "2"}));
      const auto f4 = F("4", state<S>({"-3/2", "0"}, {"1", "2"}));
      EXPECT_TRUE(same<S>(f2.qdd, f24));
      EXPECT_TRUE(same<S>(f4.qdd, f24));
      EXPECT_TRUE(same<S>(f2.lambda, l1((S(2) * ux - uy) / S(5))));
      EXPECT_TRUE(same<S>(f4.lambda, l1((uy - S(2) * ux) / S(5))));
      // Corners: q̈ = 0 and the two multipliers (proofs/chapter_example.md).
      const S h = ux / S(2);
      struct Corner { const char* I; const char* x; const char* y; S first, second; };
      for (const Corner& c : {Corner{"12", "2", "1", S(uy + h), h}, Corner{"14", "-1", "1", S(uy + h), S(-h)},
                              Corner{"23", "1", "-1", h, S(-uy - h)}, Corner{"34", "-2", "-1", S(-uy - h), S(-h)}}) {
        const auto f = F(c.I, state<S>({c.x, c.y}, {"0", "0"}));
        EXPECT_TRUE(same<S>(f.qdd, q2(S(0), S(0)))) << c.I;
        EXPECT_TRUE(same<S>(f.lambda, q2(c.first, c.second))) << c.I;
        EXPECT_TRUE(f.motion_unique && f.force_unique);
      }
    }
  }
}

// (27) G_{0,1} ≈ {y = 1, ẏ > 0}: the impulse always satisfies U_1(P̂_1) = m ẏ > 0 (21); the corner
// cases (22) (never into 1 at corner 12) and (23) (into 1 at corner 14 iff ẋ⁻ > 0).
TYPED_TEST(Chapter, Eq27_Guard_0_1) {
  using S = TypeParam;
  const auto g = this->G("0", state<S>({"1/2", "1"}, {"3/7", "2"}));
  EXPECT_EQ(g.kind, Case::impulsive);
  EXPECT_EQ(admissible_labels<S>(this->K, g), std::vector<std::string>{"1"});
  EXPECT_TRUE(same<S>(g.admissible[0].force[0], S(this->m * S(2))));  // P̂_1 = m ẏ
  EXPECT_TRUE(same<S>(g.admissible[0].motion, vec<S>({"3/7", "0"})));
  EXPECT_FALSE(g.stays);
  EXPECT_TRUE(g.outlet);
  // Leaving the wall (ẏ < 0) is no impact: D_0 continues.
  const auto away = this->G("0", state<S>({"1/2", "1"}, {"3/7", "-2"}));
  EXPECT_EQ(away.kind, Case::non_impulsive);
  EXPECT_EQ(admissible_labels<S>(this->K, away), std::vector<std::string>{"0"});
  EXPECT_TRUE(away.stays);
  EXPECT_FALSE(away.outlet);
  // (22): at the corner (2, 1), no velocity into both walls ends in mode 1.
  for (auto [sx, sy] : {std::pair{"1", "1"}, std::pair{"1/2", "1/2"}, std::pair{"3", "1/10"}, std::pair{"2", "3"}}) {
    const auto c = this->G("0", state<S>({"2", "1"}, {sx, sy}));
    const auto got = admissible_labels<S>(this->K, c);
    EXPECT_EQ(got.size(), 1u);
    EXPECT_TRUE(std::find(got.begin(), got.end(), "1") == got.end()) << sx << "," << sy;
  }
  // (23): at (−1, 1) with A_1 qd < 0 and A_4 qd < 0, mode 1 iff ẋ⁻ > 0.
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("0", state<S>({"-1", "1"}, {"1", "3"}))), std::vector<std::string>{"1"});
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("0", state<S>({"-1", "1"}, {"-1", "3"}))), std::vector<std::string>{"14"});
  // (24): arriving at rest, mode 1 iff the input pushes onto the wall.
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("0", state<S>({"0", "1"}, {"1", "0"}), {"0", "1"})),
            std::vector<std::string>{"1"});
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("0", state<S>({"0", "1"}, {"1", "0"}), {"0", "-1"})),
            std::vector<std::string>{"0"});
}

// (31) G_{1,12} ≈ {x = 2, y = 1, ẋ > 0, ẏ = 0}: the impulse P̂_12 = (m ẋ/2, m ẋ/2) ≥ 0, qd⁺ = 0.
TYPED_TEST(Chapter, Eq31_Guard_1_12) {
  using S = TypeParam;
  const auto g = this->G("1", state<S>({"2", "1"}, {"4/3", "0"}));
  EXPECT_EQ(g.kind, Case::impulsive);
  EXPECT_EQ(admissible_labels<S>(this->K, g), std::vector<std::string>{"12"});
  const S p = this->m * v<S>("4/3") / S(2);
  EXPECT_TRUE(same<S>(g.admissible[0].force, vec<S>({"0", "0"}) + Vec<S>::Constant(2, p)));
  EXPECT_TRUE(same<S>(g.admissible[0].motion, vec<S>({"0", "0"})));
  // (30): arriving at rest, 12 iff both multipliers are non-negative.
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("1", state<S>({"2", "1"}, {"0", "0"}), {"1", "1"})),
            std::vector<std::string>{"12"});
}

// (35) G_{1,14} ≈ ∅: impacting 4 from mode 1, P̂_1 of the corner impulse is negative; only the
// non-impulsive case (at rest, λ_14 ≥ 0) reaches 14.
TYPED_TEST(Chapter, Eq35_Guard_1_14) {
  using S = TypeParam;
  for (const char* xd : {"-1", "-3/7", "-20"}) {
    const auto g = this->G("1", state<S>({"-1", "1"}, {xd, "0"}));
    EXPECT_EQ(g.kind, Case::impulsive);
    EXPECT_EQ(admissible_labels<S>(this->K, g), std::vector<std::string>{"4"}) << xd;
  }
  // P̂ of J = 14 alone: P̂_4 = −m ẋ/2 > 0 but P̂_1 = m ẋ/2 < 0.
  const auto sys = contact_system(snapshot(this->model, state<S>({"-1", "1"}, {"-1", "0"})), this->M("14"), {},
                                  Case::impulsive);
  ASSERT_TRUE(sys.force.unique());
  EXPECT_TRUE(same<S>(sys.force.particular, Vec<S>(Vec<S>::Constant(2, this->m / S(2)).cwiseProduct(vec<S>({"-1", "1"})))));
  const auto rest = this->G("1", state<S>({"-1", "1"}, {"0", "0"}), {"-2", "3"});
  EXPECT_EQ(rest.kind, Case::non_impulsive);
  EXPECT_EQ(admissible_labels<S>(this->K, rest), std::vector<std::string>{"14"});
}

// (39) G_{1,4} ≈ {x = −1, y = 1, ẋ < 0, ẏ = 0}, and the non-impulsive case (38).
TYPED_TEST(Chapter, Eq39_Guard_1_4) {
  using S = TypeParam;
  const auto g = this->G("1", state<S>({"-1", "1"}, {"-5", "0"}));
  ASSERT_EQ(admissible_labels<S>(this->K, g), std::vector<std::string>{"4"});
  EXPECT_TRUE(same<S>(g.admissible[0].motion, vec<S>({"-1", "-2"})));        // (ẋ/5, 2ẋ/5)
  EXPECT_TRUE(same<S>(g.admissible[0].force[0], S(S(2) * this->m)));        // P̂_4 = −2mẋ/5
  EXPECT_EQ(g.next, std::vector<Mode>{this->M("4")});
  const auto rest = this->G("1", state<S>({"-1", "1"}, {"0", "0"}), {"-2", "0"});
  EXPECT_EQ(admissible_labels<S>(this->K, rest), std::vector<std::string>{"4"});
  EXPECT_TRUE(same<S>(rest.admissible[0].force[0], v<S>("4/5")));  // λ_4 = (u_y − 2u_x)/5
}

// (40)–(43) liftoff: G_{1,0} and its corner conditions (41)–(42); G_{12,1}.
TYPED_TEST(Chapter, Eq40to43_Liftoff) {
  using S = TypeParam;
  const auto pull = this->G("1", state<S>({"1/2", "1"}, {"1", "0"}), {"0", "-1"});
  EXPECT_EQ(pull.kind, Case::non_impulsive);
  EXPECT_EQ(admissible_labels<S>(this->K, pull), std::vector<std::string>{"0"});  // (40)
  const auto push = this->G("1", state<S>({"1/2", "1"}, {"1", "0"}), {"0", "1"});
  EXPECT_EQ(admissible_labels<S>(this->K, push), std::vector<std::string>{"1"});
  EXPECT_TRUE(push.stays);
  // (41): at the corner at rest, liftoff to 0 needs A_2 q̈ > 0; otherwise the particle slides onto 2.
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("1", state<S>({"2", "1"}, {"0", "0"}), {"-1", "-1"})),
            std::vector<std::string>{"0"});
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("1", state<S>({"2", "1"}, {"0", "0"}), {"1", "-1"})),
            std::vector<std::string>{"2"});
  // (42): the same at the corner with 4.
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("1", state<S>({"-1", "1"}, {"0", "0"}), {"1", "-1"})),
            std::vector<std::string>{"0"});
  // (43): G_{12,1} = {U_1(λ_1) ⪰ 0, U_2(λ_12) ≺ 0}.
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("12", state<S>({"2", "1"}, {"0", "0"}), {"-1", "1"})),
            std::vector<std::string>{"1"});
  EXPECT_EQ(admissible_labels<S>(this->K, this->G("12", state<S>({"2", "1"}, {"0", "0"}), {"1", "1"})),
            std::vector<std::string>{"12"});
}

// (44) the outlet G_1 = {a_2 ≺ 0 ∨ a_4 ≺ 0 ∨ U_1(λ_1) ≺ 0}, and the degenerate state where
// "1 is not admissible" and "in the outlet" differ (docs/conventions.md §5).
TYPED_TEST(Chapter, Eq44_Outlet) {
  using S = TypeParam;
  EXPECT_TRUE(this->G("1", state<S>({"1/2", "1"}, {"1", "0"}), {"0", "-1"}).outlet);
  EXPECT_FALSE(this->G("1", state<S>({"1/2", "1"}, {"1", "0"}), {"0", "1"}).outlet);
  EXPECT_TRUE(this->G("1", state<S>({"2", "1"}, {"1", "0"}), {"0", "1"}).outlet);    // impact on 2
  EXPECT_TRUE(this->G("1", state<S>({"-1", "1"}, {"0", "0"}), {"-2", "3"}).outlet);  // a_4 trending negative
  const auto degenerate = this->G("1", state<S>({"2", "1"}, {"0", "0"}), {"0", "0"});
  EXPECT_FALSE(degenerate.outlet);
  EXPECT_FALSE(degenerate.stays);
  EXPECT_EQ(admissible_labels<S>(this->K, degenerate), std::vector<std::string>{"12"});
}

// (45), (46) the resets: liftoff and non-impulsive resets are the identity; impacts project.
TYPED_TEST(Chapter, Eq45_46_Resets) {
  using S = TypeParam;
  const auto R = [&](const std::string& I, const std::string& J, State<S> x) {
    return reset(this->model, this->M(I), this->M(J), x);
  };
  EXPECT_TRUE(same<S>(R("1", "0", state<S>({"1/3", "1"}, {"5", "0"})).qd, vec<S>({"5", "0"})));
  // (45)'s other maps are the identity on the states of their guards, where qd = 0 (D_12 and D_14 hold
  // only qd = 0 in the plane). Applied by (9) to moving states, with answers derived by hand
  // (M = mI, A_1 = (0, -1), A_2 = (-2, 1), A_4 = (2, -1); M(qd⁺ − qd⁻) = A_Jᵀ P̂):
  // sliding along wall 2 into the corner 12 (D_2: ẏ = 2ẋ), R_2,1 removes the velocity into wall 1;
  EXPECT_TRUE(same<S>(R("2", "1", state<S>({"2", "1"}, {"1", "2"})).qd, vec<S>({"1", "0"})));
  // sliding along wall 1 into the corner 12 at ẋ = 5, R_1,2 projects onto wall 2: qd⁺ = (ẋ, 2ẋ)/5;
  const auto r12 = R("1", "2", state<S>({"2", "1"}, {"5", "0"}));
  EXPECT_TRUE(same<S>(r12.qd, vec<S>({"1", "2"})));
  EXPECT_TRUE(same<S>(r12.impulse[0], S(S(2) * this->m)));  // m(1 − 5, 2 − 0) = P̂_2 (−2, 1)
  // into the corner 14 both rows act: qd⁺ = 0 with P̂_1 = −5m/2 < 0 (so G_1 sends this state to 4, (44)).
  const auto r114 = R("1", "14", state<S>({"-1", "1"}, {"-5", "0"}));
  EXPECT_TRUE(same<S>(r114.qd, vec<S>({"0", "0"})));
  EXPECT_TRUE(same<S>(r114.impulse[0], S(S(-5) * this->m / S(2))));
  EXPECT_TRUE(same<S>(r114.impulse[1], S(S(5) * this->m / S(2))));
  const auto r01 = R("0", "1", state<S>({"1/3", "1"}, {"-2", "7"}));
  EXPECT_TRUE(same<S>(r01.qd, vec<S>({"-2", "0"})));
  EXPECT_TRUE(same<S>(r01.q, vec<S>({"1/3", "1"})));
  EXPECT_TRUE(same<S>(r01.impulse[0], S(S(7) * this->m)));  // P̂_1 = m ẏ⁻
  EXPECT_TRUE(same<S>(R("4", "1", state<S>({"-1", "1"}, {"-3", "-6"})).qd, vec<S>({"-3", "0"})));
  EXPECT_TRUE(same<S>(R("1", "4", state<S>({"-1", "1"}, {"-5", "0"})).qd, vec<S>({"-1", "-2"})));
  EXPECT_TRUE(same<S>(R("1", "12", state<S>({"2", "1"}, {"3", "0"})).qd, vec<S>({"0", "0"})));
}

}  // namespace
}  // namespace rbhd::testing
