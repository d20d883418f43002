// The chapter's practice problems (proofs/practice_1.md, proofs/practice_2.md), against the
// hand derivations.
#include "testing.hpp"

namespace rbhd::testing {
namespace {

template <class S> class Practice : public ::testing::Test {
 protected:
  const S m = v<S>("2");
  const PolyhedralModel<S> model = chapter_example<S>(m);
  const ConstraintSet& K = model.constraints();
  Mode M(const std::string& label) const { return mode(K, label); }
  /// The admissible set's labels, checking that the one candidate has the expected motion.
  std::vector<std::string> decide(const std::string& I, State<S> x, std::initializer_list<const char*> u,
                                  const Vec<S>& motion) const {
    const auto g = guard(model, M(I), x, input<S>(u));
    if (g.admissible.size() == 1) {
      EXPECT_TRUE(same<S>(g.admissible[0].motion, motion));
    }
    return admissible_labels<S>(K, g);
  }
};
TYPED_TEST_SUITE(Practice, Scalars);

using L = std::vector<std::string>;

// (2,3): sliding down wall 2 (ẏ = 2ẋ, ẋ < 0) into the floor at corner 23 = (1, −1): wall 2 releases,
// qd⁺ = (ẋ, 0); arriving at rest, 3 iff λ_3 = −u_y ≥ 0 and A_2 q̈ = −2u_x/m > 0.
TYPED_TEST(Practice, Problem1_Guard_2_3) {
  using S = TypeParam;
  EXPECT_EQ(this->decide("2", state<S>({"1", "-1"}, {"-1", "-2"}), {"0", "0"}, vec<S>({"-1", "0"})), L{"3"});
  EXPECT_EQ(this->decide("2", state<S>({"1", "-1"}, {"-3/7", "-6/7"}), {"5", "-1"}, vec<S>({"-3/7", "0"})), L{"3"});
  EXPECT_EQ(this->decide("2", state<S>({"1", "-1"}, {"0", "0"}), {"-1", "-1"}, vec<S>({"-1/2", "0"})), L{"3"});
  EXPECT_EQ(this->decide("2", state<S>({"1", "-1"}, {"0", "0"}), {"1", "-1"}, vec<S>({"0", "0"})), L{"23"});
  EXPECT_EQ(this->decide("2", state<S>({"1", "-1"}, {"0", "0"}), {"-1", "1"}, vec<S>({"-1/2", "1/2"})), L{"0"});
}

// (3,2): sliding right on the floor (ẋ > 0) into wall 2: qd⁺ = (ẋ/5, 2ẋ/5), up wall 2 (A_3 qd⁺ > 0).
TYPED_TEST(Practice, Problem1_Guard_3_2) {
  using S = TypeParam;
  EXPECT_EQ(this->decide("3", state<S>({"1", "-1"}, {"5", "0"}), {"0", "0"}, vec<S>({"1", "2"})), L{"2"});
  // At rest at the corner, pushed up along wall 2 (λ_2 = (2u_x − u_y)/5 ≥ 0, A_3 q̈ > 0).
  EXPECT_EQ(this->decide("3", state<S>({"1", "-1"}, {"0", "0"}), {"3", "1"}, vec<S>({"1/2", "1"})), L{"2"});
  EXPECT_EQ(this->decide("3", state<S>({"1", "-1"}, {"0", "0"}), {"1", "1"}, vec<S>({"3/10", "3/5"})), L{"2"});  // λ_2 = 1/5
}

// (4,3): sliding down wall 4 (ẋ < 0) into the floor at corner 34 = (−2, −1): the corner is acute
// for this motion, the particle stops (G_{4,3} has no impulsive part; (4,34) is taken).
TYPED_TEST(Practice, Problem1_Guard_4_3) {
  using S = TypeParam;
  EXPECT_EQ(this->decide("4", state<S>({"-2", "-1"}, {"-1", "-2"}), {"0", "0"}, vec<S>({"0", "0"})), L{"34"});
  // Non-impulsive (4,3): at rest, λ_3 ≥ 0 and A_4 q̈_3 = 2u_x/m > 0.
  EXPECT_EQ(this->decide("4", state<S>({"-2", "-1"}, {"0", "0"}), {"1", "-1"}, vec<S>({"1/2", "0"})), L{"3"});
}

// (0,23): hitting corner 23 with A_2 qd < 0 and A_3 qd < 0; into 23 iff both corner impulses are ≥ 0.
TYPED_TEST(Practice, Problem1_Guard_0_23) {
  using S = TypeParam;
  EXPECT_EQ(this->decide("0", state<S>({"1", "-1"}, {"1", "-3"}), {"0", "0"}, vec<S>({"0", "0"})), L{"23"});
  // Mostly along the floor toward wall 2 (ẏ small): the corner impulse P̂_3 < 0, so it goes up wall 2.
  EXPECT_EQ(this->decide("0", state<S>({"1", "-1"}, {"4", "-1"}), {"0", "0"}, vec<S>({"2/5", "4/5"})), L{"2"});
  // Down wall 2's direction into the floor (ẋ < 0): the floor alone, qd⁺ = (ẋ, 0).
  EXPECT_EQ(this->decide("0", state<S>({"1", "-1"}, {"-1", "-3"}), {"0", "0"}, vec<S>({"-1", "0"})), L{"3"});
  // proofs/practice_1.md's table: 23 iff ẋ ≥ 0 and ẋ + 2ẏ ≤ 0; 2 iff ẋ > 0 and −ẋ/2 < ẏ < 2ẋ; 3 iff ẋ < 0.
  EXPECT_EQ(this->decide("0", state<S>({"1", "-1"}, {"1", "-1/4"}), {"0", "0"}, vec<S>({"1/10", "1/5"})), L{"2"});
  EXPECT_EQ(this->decide("0", state<S>({"1", "-1"}, {"0", "-1"}), {"0", "0"}, vec<S>({"0", "0"})), L{"23"});  // P̂ = (0, m)
  EXPECT_EQ(this->decide("0", state<S>({"1", "-1"}, {"2", "-1"}), {"0", "0"}, vec<S>({"0", "0"})), L{"23"});  // P̂ = (m, 0)
  EXPECT_EQ(this->decide("0", state<S>({"1", "-1"}, {"0", "0"}), {"1", "-1"}, vec<S>({"0", "0"})), L{"23"});
  const auto g = guard(this->model, Mode(), state<S>({"1", "-1"}, {"0", "-1"}));
  EXPECT_TRUE(same<S>(g.admissible[0].force, vec<S>({"0", "2"})));
  const auto h = guard(this->model, Mode(), state<S>({"1", "-1"}, {"1", "-1/4"}));
  EXPECT_TRUE(same<S>(h.admissible[0].force, vec<S>({"9/10"})));  // P̂_2 = 9m/20
}

// The resets of practice problem 1: R_{2,3}, R_{3,2}, R_{4,3}, R_{0,23}.
TYPED_TEST(Practice, Problem1_Resets) {
  using S = TypeParam;
  const auto R = [&](const char* I, const char* J, State<S> x) { return reset(this->model, this->M(I), this->M(J), x); };
  EXPECT_TRUE(same<S>(R("2", "3", state<S>({"1", "-1"}, {"-1", "-2"})).qd, vec<S>({"-1", "0"})));
  EXPECT_TRUE(same<S>(R("3", "2", state<S>({"1", "-1"}, {"5", "0"})).qd, vec<S>({"1", "2"})));
  EXPECT_TRUE(same<S>(R("4", "3", state<S>({"-2", "-1"}, {"-1", "-2"})).qd, vec<S>({"-1", "0"})));
  const auto r = R("0", "23", state<S>({"1", "-1"}, {"1", "-3"}));
  EXPECT_TRUE(same<S>(r.qd, vec<S>({"0", "0"})));
  // P̂_2 = m ẋ/2, P̂_3 = −m(ẏ + ẋ/2) from M(0 − qd⁻) = A_{23}ᵀ P̂.
  EXPECT_TRUE(same<S>(r.impulse, Vec<S>(this->m * vec<S>({"1/2", "5/2"}))));
}

// Practice problem 2: Γ̃ under gravity, u = (0, −m g).
TYPED_TEST(Practice, Problem2_AchievableUnderGravity) {
  using S = TypeParam;
  const S g = v<S>("981/100");
  Vec<S> u(2);
  u << S(0), S(-this->m * g);
  const auto A = achievable(this->model, Input<S>{S(0), u});
  std::set<std::pair<std::string, std::string>> got;
  for (const auto& t : A.transitions) got.insert({this->K.label(t.from), this->K.label(t.to)});
  const std::set<std::pair<std::string, std::string>> expected = {
      {"0", "1"},  {"0", "2"},   {"0", "3"},  {"0", "4"},  {"0", "12"}, {"0", "14"}, {"0", "23"},  {"0", "34"},
      {"1", "0"},  {"1", "2"},   {"1", "4"},  {"1", "12"}, {"2", "3"},  {"2", "12"}, {"2", "23"},  {"3", "2"},
      {"3", "23"}, {"3", "34"},  {"4", "0"},  {"4", "1"},  {"4", "34"}, {"12", "2"}, {"14", "0"}};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(A.exact, ScalarTraits<S>::is_exact);
  // Every witness is a state of the guard it claims.
  for (const auto& t : A.transitions) {
    const auto G = guard(this->model, t.from, State<S>{t.q, t.qd}, Input<S>{S(0), u});
    EXPECT_NE(std::find(G.next.begin(), G.next.end(), t.to), G.next.end())
        << this->K.label(t.from) << "→" << this->K.label(t.to);
  }
}

}  // namespace
}  // namespace rbhd::testing
