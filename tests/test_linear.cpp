// Exact elimination: the affine solution set, SPD test and inverse.
#include "testing.hpp"

namespace rbhd::testing {
namespace {

template <class S> class Linear : public ::testing::Test {};
TYPED_TEST_SUITE(Linear, Scalars);

TYPED_TEST(Linear, AffineSolutionOfDependentRows) {
  using S = TypeParam;
  Mat<S> A(3, 3);
  A << S(1), S(2), S(3), S(2), S(4), S(6), S(1), S(0), S(1);
  const Vec<S> b = vec<S>({"1", "2", "1/2"});
  const auto s = solve_affine<S>(A, b);
  ASSERT_TRUE(s.consistent);
  EXPECT_EQ(s.rank, 2);
  ASSERT_EQ(s.nullspace.cols(), 1);
  EXPECT_TRUE(same<S>(Vec<S>(A * s.particular), b));
  EXPECT_TRUE(same<S>(Vec<S>(A * s.nullspace.col(0)), Vec<S>(Vec<S>::Zero(3))));
  EXPECT_FALSE(solve_affine<S>(A, vec<S>({"1", "3", "0"})).consistent);
}

TYPED_TEST(Linear, SymmetricPositiveDefinite) {
  using S = TypeParam;
  Mat<S> M(2, 2);
  M << S(2), S(1), S(1), S(2);
  EXPECT_TRUE(is_symmetric_positive_definite<S>(M));
  EXPECT_TRUE(same<S>(Vec<S>((inverse<S>(M) * M).reshaped()), Vec<S>(Mat<S>::Identity(2, 2).reshaped())));
  EXPECT_TRUE(same<S>(Vec<S>((spd_inverse<S>(M) * M).reshaped()), Vec<S>(Mat<S>::Identity(2, 2).reshaped())));
  M(1, 1) = S(1) / S(2);  // det < 0
  EXPECT_FALSE(is_symmetric_positive_definite<S>(M));
  M(1, 1) = S(2);
  M(0, 1) = S(0);  // not symmetric
  EXPECT_FALSE(is_symmetric_positive_definite<S>(M));
}

}  // namespace
}  // namespace rbhd::testing
