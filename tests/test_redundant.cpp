// Redundant rows: three walls through one point (proofs/redundant_vertex.md). The motion is unique,
// the impulses and forces form a set, and exactly one mode is admissible.
#include "testing.hpp"

namespace rbhd::testing {
namespace {

template <class S> PolyhedralModel<S> three_walls(const S& m) {
  ConstraintSet K;
  for (const char* name : {"1", "2", "3"}) K.add_normal(name);
  Mat<S> C(3, 2);
  C << S(0), S(1), S(1), S(0), S(1), S(1);  // a_1 = y, a_2 = x, a_3 = x + y
  return PolyhedralModel<S>(K, Mat<S>(m * Mat<S>::Identity(2, 2)), C, Vec<S>(Vec<S>::Zero(3)));
}

template <class S> class Redundant : public ::testing::Test {};
TYPED_TEST_SUITE(Redundant, Scalars);

TYPED_TEST(Redundant, ThreeWallsVertex) {
  using S = TypeParam;
  const S m = v<S>("5/2");
  const auto model = three_walls<S>(m);
  const ConstraintSet& K = model.constraints();
  EXPECT_TRUE(modes(model).contains(mode(K, "123")));
  // Impact into the vertex: the unique admissible mode is 123, qd⁺ = 0, P̂ non-unique but ≥ 0.
  const auto g = guard(model, Mode(), state<S>({"0", "0"}, {"-1", "-1"}));
  EXPECT_EQ(g.kind, Case::impulsive);
  ASSERT_EQ(admissible_labels<S>(K, g), std::vector<std::string>{"123"});
  const auto& c = g.admissible[0];
  EXPECT_TRUE(c.motion_unique);
  EXPECT_FALSE(c.force_unique);
  EXPECT_TRUE(same<S>(c.motion, vec<S>({"0", "0"})));
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_GE(c.force[i], S(0));
  // The witness solves M(qd⁺ − qd⁻) = A_Jᵀ P̂: P̂_2 + P̂_3 = m, P̂_1 + P̂_3 = m.
  EXPECT_TRUE(same<S>(S(c.force[1] + c.force[2]), m));
  EXPECT_TRUE(same<S>(S(c.force[0] + c.force[2]), m));
  // The reset gives the same unique motion and reports the non-unique impulse.
  const auto r = reset(model, Mode(), mode(K, "123"), state<S>({"0", "0"}, {"-1", "-1"}));
  EXPECT_TRUE(same<S>(r.qd, vec<S>({"0", "0"})));
  EXPECT_TRUE(r.motion_unique);
  EXPECT_FALSE(r.force_unique);
  // At rest in the vertex, pushed into it: q̈ = 0, λ non-unique, 123 the only admissible mode.
  const auto rest = guard(model, mode(K, "123"), state<S>({"0", "0"}, {"0", "0"}), input<S>({"-1", "-2"}));
  EXPECT_EQ(rest.kind, Case::non_impulsive);
  ASSERT_EQ(admissible_labels<S>(K, rest), std::vector<std::string>{"123"});
  EXPECT_TRUE(rest.stays);
  EXPECT_FALSE(rest.outlet);
  EXPECT_FALSE(rest.admissible[0].force_unique);
  const auto f = flow(model, mode(K, "123"), state<S>({"0", "0"}, {"0", "0"}), input<S>({"-1", "-2"}));
  EXPECT_TRUE(same<S>(f.qdd, vec<S>({"0", "0"})));
  EXPECT_FALSE(f.force_unique);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_GE(f.U[i], S(0));  // the witness is an admissible force
}

}  // namespace
}  // namespace rbhd::testing
