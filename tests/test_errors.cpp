// Bad input: each a clear rbhd::Error with its docs/protocol.md §5 code, naming what and where.
#include "testing.hpp"

namespace rbhd::testing {
namespace {

template <class F> std::string code_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code() + ": " + e.what();
  }
  return "no error";
}

TEST(Errors, UserInputIsRejectedWithCodes) {
  const auto model = chapter_example<double>(1.0);
  const auto& K = model.constraints();
  EXPECT_EQ(code_of([&] { flow(model, Mode(), State<double>{vec<double>({"0"}), vec<double>({"0", "0"})}); })
                .rfind("dimension_mismatch: q has 1 entries", 0), 0u);
  EXPECT_EQ(code_of([&] { flow(model, Mode(), state<double>({"0", "0"}, {"0", "0"}), input<double>({"1"})); })
                .rfind("dimension_mismatch: u", 0), 0u);
  State<double> nan{vec<double>({"0", "0"}), vec<double>({"0", "0"})};
  nan.qd[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(code_of([&] { guard(model, Mode(), nan); }).rfind("not_a_number: qd[1]", 0), 0u);
  EXPECT_EQ(code_of([&] { flow(model, mode(K, "1"), state<double>({"0", "0"}, {"0", "0"})); }),
            "state_not_in_domain: state is not in D_1: a_1 = 1;");
  EXPECT_EQ(code_of([&] { guard(model, mode(K, "13"), state<double>({"0", "1"}, {"0", "0"})); })
                .rfind("state_not_in_domain", 0), 0u);
  EXPECT_EQ(code_of([&] { reset(model, mode(K, "1"), mode(K, "12"), state<double>({"0", "1"}, {"0", "0"})); }),
            "state_not_in_domain: reset into 12 needs a_2 = 0, it is 4");
  EXPECT_EQ(code_of([&] { K.index("5"); }), "unknown_constraint: no constraint is named '5'");
  EXPECT_EQ(code_of([] { parse_scalar<rational>("1/0"); }).rfind("not_a_number", 0), 0u);
  EXPECT_EQ(code_of([] { parse_scalar<double>("1.2.3"); }).rfind("not_a_number: '1.2.3'", 0), 0u);
  EXPECT_EQ(parse_scalar<rational>("-2.5e-3"), rational(-1, 400));
  EXPECT_EQ(parse_scalar<rational>("0.1"), rational(1, 10));
  // Leading zeros are decimal, never octal.
  EXPECT_EQ(parse_scalar<rational>("0.09"), rational(9, 100));
  EXPECT_EQ(parse_scalar<rational>("007"), rational(7));
  EXPECT_EQ(parse_scalar<rational>("08/09"), rational(8, 9));
  EXPECT_EQ(parse_scalar<rational>("0"), rational(0));
  EXPECT_EQ(parse_scalar<rational>("0.000"), rational(0));
  EXPECT_EQ(parse_scalar<double>("0.5235987755982988"), 0.5235987755982988);
}

TEST(Errors, ModelsAreValidated) {
  ConstraintSet K;
  K.add_normal("floor");
  EXPECT_EQ(code_of([&] { K.add_normal("floor"); }), "model_invalid: constraint name 'floor' is repeated");
  EXPECT_EQ(code_of([&] { K.add_tangential("t", "nowhere"); }), "unknown_constraint: no constraint is named 'nowhere'");
  Mat<rational> M(2, 2);
  M << 1, 2, 2, 1;  // indefinite
  Mat<rational> C(1, 2);
  C << 0, 1;
  EXPECT_EQ(code_of([&] { PolyhedralModel<rational>(K, M, C, Vec<rational>::Zero(1)); }),
            "model_invalid: mass matrix is not symmetric positive definite");
  M << 1, 0, 0, 1;
  EXPECT_EQ(code_of([&] { PolyhedralModel<rational>(K, M, Mat<rational>(C.transpose()), Vec<rational>::Zero(1)); })
                .rfind("dimension_mismatch", 0), 0u);
  // A tangential row of a mode without its normal is not a mode of 𝒥 (α(I) ⊄ I).
  K.add_tangential("t", "floor");
  Mat<rational> C2(2, 2);
  C2 << 0, 1, 1, 0;
  Vec<rational> mu(2);
  mu << 0, rational(1, 2);
  const PolyhedralModel<rational> floor(K, M, C2, Vec<rational>::Zero(2), mu);
  EXPECT_EQ(code_of([&] { flow(floor, Mode::of({1}), state<rational>({"0", "0"}, {"0", "0"})); }).rfind("not_a_mode", 0), 0u);
  // Sliding with zero tangential velocity needs a direction.
  EXPECT_EQ(code_of([&] { flow(floor, Mode::of({0}), state<rational>({"0", "0"}, {"0", "0"})); }).rfind("slip_required", 0), 0u);
}

}  // namespace
}  // namespace rbhd::testing
