// Model-file expressions (docs/model-format.md §3) and the dual numbers that differentiate them.
#include "rbhd/model/dual.hpp"
#include "rbhd/model/expression.hpp"

#include "testing.hpp"

#include <cmath>

namespace rbhd::testing {
namespace {

const std::vector<std::string> xy = {"x", "y"};

template <class S> S eval(const std::string& text, std::initializer_list<const char*> values = {},
                          const std::vector<std::string>& names = xy) {
  std::vector<S> x;
  for (const char* s : values) x.push_back(v<S>(s));
  while (x.size() < names.size()) x.push_back(S(0));
  return Expression::parse(text, names, "test").evaluate<S>(x);
}

/// The error a parse of `text` throws.
Error parse_error(const std::string& text, const std::vector<std::string>& names = xy) {
  try {
    Expression::parse(text, names, "constraints[2].gap");
  } catch (const Error& e) {
    return e;
  }
  return Error("none", "no error");
}

template <class S> class Expression : public ::testing::Test {};
TYPED_TEST_SUITE(Expression, Scalars);

TYPED_TEST(Expression, ArithmeticAndPrecedence) {
  using S = TypeParam;
  EXPECT_TRUE(same<S>(eval<S>("2^3^2"), S(512)));  // right-associative
  EXPECT_TRUE(same<S>(eval<S>("-2^2"), S(-4)));    // ^ binds tighter than unary minus
  EXPECT_TRUE(same<S>(eval<S>("1-2-3"), S(-4)));   // left-associative
  EXPECT_TRUE(same<S>(eval<S>("8/4/2"), S(1)));
  EXPECT_TRUE(same<S>(eval<S>("1 + 2*3"), S(7)));
  EXPECT_TRUE(same<S>(eval<S>("(1 + 2)*3"), S(9)));
  EXPECT_TRUE(same<S>(eval<S>("2^-1"), v<S>("1/2")));
  EXPECT_TRUE(same<S>(eval<S>("+-+3"), S(-3)));
  EXPECT_TRUE(same<S>(eval<S>("-2*x + y + 3", {"1", "4"}), S(5)));
  EXPECT_TRUE(same<S>(eval<S>("x^2 - y^(1+1)", {"3", "2"}), S(5)));
  EXPECT_TRUE(same<S>(eval<S>("x^-2", {"2"}), v<S>("1/4")));
  EXPECT_TRUE(same<S>(eval<S>("x / y", {"1", "3"}), v<S>("1/3")));
}

TYPED_TEST(Expression, NumbersAreExactDecimals) {
  using S = TypeParam;
  EXPECT_TRUE(same<S>(eval<S>("0.1"), v<S>("1/10")));
  EXPECT_TRUE(same<S>(eval<S>("1e-3"), v<S>("1/1000")));
  EXPECT_TRUE(same<S>(eval<S>("2.5E+2"), S(250)));
  EXPECT_TRUE(same<S>(eval<S>(".5"), v<S>("1/2")));
  EXPECT_TRUE(same<S>(eval<S>("0.1 + 0.2 - 0.3"), S(0)));
  if constexpr (ScalarTraits<S>::is_exact) {
    EXPECT_EQ(eval<S>("0.1"), rational(1, 10));
    EXPECT_EQ(eval<S>("0.1 + 0.2"), rational(3, 10));
  }
}

TYPED_TEST(Expression, FloatingOnlyOperations) {
  using S = TypeParam;
  const std::vector<std::string> cases = {"sin(x)", "pi", "sqrt(2)", "x^0.5", "exp(0)", "x^y"};
  for (const auto& text : cases) {
    const auto e = rbhd::Expression::parse(text, xy, "potential");
    EXPECT_TRUE(e.transcendental()) << text;
    const std::vector<S> at = {S(1), S(2)};
    if constexpr (ScalarTraits<S>::is_exact) {
      try {
        e.evaluate<S>(at);
        ADD_FAILURE() << text << " evaluated in rational";
      } catch (const Error& err) {
        EXPECT_EQ(err.code(), "not_exact") << text;
        EXPECT_NE(std::string(err.what()).find("potential: "), std::string::npos) << err.what();
        EXPECT_NE(std::string(err.what()).find("needs a floating scalar (--scalar double, mp50 or mp100)"),
                  std::string::npos) << err.what();
      }
    } else {
      EXPECT_NO_THROW(e.evaluate<S>(at)) << text;
    }
  }
  EXPECT_FALSE(rbhd::Expression::parse("x^2.0 / 3", xy, "").transcendental());  // 2.0 is an integer
  if constexpr (!ScalarTraits<S>::is_exact) {
    using std::sqrt;
    EXPECT_TRUE(same<S>(eval<S>("sin(pi/6)"), v<S>("1/2")));
    EXPECT_TRUE(same<S>(eval<S>("sqrt(x)^2", {"2"}), S(2)));
    EXPECT_TRUE(same<S>(eval<S>("x^0.5", {"2"}), S(sqrt(S(2)))));
    EXPECT_TRUE(same<S>(eval<S>("log(exp(3))"), S(3)));
    EXPECT_TRUE(same<S>(eval<S>("tan(pi/4) + cos(0)"), S(2)));
  } else {
    try {
      eval<S>("1/(x - 1)", {"1"});
      ADD_FAILURE() << "division by zero evaluated";
    } catch (const Error& err) {
      EXPECT_EQ(err.code(), "not_a_number");
      EXPECT_STREQ(err.what(), "test: division by zero");
    }
  }
  try {
    rbhd::Expression::parse("sin(x)", xy, "potential").evaluate<S>({S(1), S(2)});
    if (ScalarTraits<S>::is_exact) ADD_FAILURE();
  } catch (const Error& err) {
    EXPECT_STREQ(err.what(), "potential: 'sin' needs a floating scalar (--scalar double, mp50 or mp100)");
  }
}

TEST(ExpressionErrors, MalformedInputNamesThePosition) {
  const struct {
    const char* text;
    const char* code;
    const char* message;
  } cases[] = {
      {"1 + ", "parse_error", "expected a number, a name or '(' at position 5 in '1 + '"},
      {"(x", "parse_error", "expected ')' at position 3 in '(x'"},
      {"x y", "parse_error", "expected an operator or the end at position 3 in 'x y'"},
      {"2 ** 3", "parse_error", "expected a number, a name or '(' at position 4 in '2 ** 3'"},
      {"sin(", "parse_error", "expected a number, a name or '(' at position 5 in 'sin('"},
      {"", "parse_error", "expected a number, a name or '(' at position 1 in ''"},
      {"2e+", "parse_error", "expected digits of the exponent at position 4 in '2e+'"},
      {"x $ 2", "parse_error", "expected an operator or the end at position 3 in 'x $ 2'"},
      {"foo(x)", "unknown_name", "unknown function 'foo' at position 1 in 'foo(x)'"},
      {"x + z", "unknown_name", "unknown name 'z' at position 5 in 'x + z'"},
      {"t + 1", "unknown_name", "unknown name 't' at position 1 in 't + 1'"},
  };
  for (const auto& c : cases) {
    const Error e = parse_error(c.text);
    EXPECT_EQ(e.code(), c.code) << c.text;
    EXPECT_EQ(std::string(e.what()), std::string("constraints[2].gap: ") + c.message);
  }
  // `t` is an ordinary name when the caller lists it.
  EXPECT_EQ(rbhd::Expression::parse("t + 1", {"t"}, "").evaluate<double>({2.0}), 3.0);
}

TEST(ExpressionScalars, Mp100AndPowerMessage) {
  const auto e = rbhd::Expression::parse("6*sin(pi/x)", {"x"}, "forces[0]");
  EXPECT_TRUE(same<mp100>(e.evaluate<mp100>({mp100(6)}), mp100(3)));
  const auto d = e.evaluate<rbhd::Dual<rbhd::Dual<mp100>>>(
      {variable(variable(mp100(6), mp100(1)), variable(mp100(1), mp100(0)))});
  using std::sqrt;
  const mp100 pi = boost::math::constants::pi<mp100>();
  // f = 6 sin(pi/x): f' = −6 pi cos(pi/x)/x² at x = 6 is −pi·(√3/2)/6.
  EXPECT_TRUE(same<mp100>(d.v.d, mp100(-pi * sqrt(mp100(3)) / 12)));
  try {
    rbhd::Expression::parse("x^0.5", {"x"}, "forces[1]").evaluate<rational>({rational(4)});
    ADD_FAILURE();
  } catch (const Error& err) {
    EXPECT_EQ(err.code(), "not_exact");
    EXPECT_STREQ(err.what(),
                 "forces[1]: '^' with a non-integer exponent needs a floating scalar (--scalar double, mp50 or mp100)");
  }
}

TEST(ExpressionStructure, DependsOnAndAffine) {
  const std::vector<std::string> names = {"x", "y", "m"};
  const std::vector<bool> in_xy = {true, true, false};
  const std::vector<bool> in_x = {true, false, false};
  const auto parse = [&](const char* text) { return rbhd::Expression::parse(text, names, "test"); };
  const auto e = parse("-2*x + y + 3");
  EXPECT_TRUE(e.depends_on(0));
  EXPECT_TRUE(e.depends_on(1));
  EXPECT_FALSE(e.depends_on(2));
  EXPECT_FALSE(e.depends_on(7));
  EXPECT_EQ(e.text(), "-2*x + y + 3");
  EXPECT_TRUE(e.affine_in(in_xy));
  EXPECT_TRUE(parse("m*x").affine_in(in_x));
  EXPECT_TRUE(parse("sin(m)*x - m^2").affine_in(in_x));
  EXPECT_FALSE(parse("x*y").affine_in(in_xy));
  EXPECT_TRUE(parse("x*y").affine_in(in_x));
  EXPECT_TRUE(parse("x/m").affine_in(in_x));
  EXPECT_FALSE(parse("m/x").affine_in(in_x));
  EXPECT_TRUE(parse("2^2*x").affine_in(in_x));
  EXPECT_TRUE(parse("x^1 + x^0").affine_in(in_x));
  EXPECT_FALSE(parse("x^2").affine_in(in_x));
  EXPECT_FALSE(parse("x^-1").affine_in(in_x));
  EXPECT_FALSE(parse("sin(x)").affine_in(in_x));
  EXPECT_FALSE(parse("x^m").affine_in(in_x));
  EXPECT_TRUE(parse("7").affine_in(in_xy));
  EXPECT_FALSE(parse("m*x").transcendental());
  // A copy shares the tree.
  const rbhd::Expression copy = e;
  EXPECT_EQ(copy.evaluate<double>({1.0, 2.0, 0.0}), 3.0);
  EXPECT_EQ(rbhd::Expression().evaluate<double>({}), 0.0);
}

// ---- Dual ----

template <class S> class Dual : public ::testing::Test {};
using FloatingScalars = ::testing::Types<double, mp50>;
TYPED_TEST_SUITE(Dual, FloatingScalars);

/// f and f' at x through Expression::evaluate with Dual<S>.
template <class S> rbhd::Dual<S> first(const std::string& text, const S& x) {
  return rbhd::Expression::parse(text, {"x"}, "test").evaluate<rbhd::Dual<S>>({variable(x, S(1))});
}
/// f, f' and f'' at x through Expression::evaluate with Dual<Dual<S>>.
template <class S> rbhd::Dual<rbhd::Dual<S>> second(const std::string& text, const S& x) {
  using D = rbhd::Dual<S>;
  return rbhd::Expression::parse(text, {"x"}, "test")
      .evaluate<rbhd::Dual<D>>({variable(variable(x, S(1)), variable(S(1), S(0)))});
}

TYPED_TEST(Dual, FirstDerivativesMatchClosedForms) {
  using S = TypeParam;
  using std::cos;
  using std::exp;
  using std::log;
  using std::sin;
  using std::sqrt;
  const S x = v<S>("0.7");
  const auto check = [&](const std::string& text, const S& f, const S& df) {
    const auto r = first<S>(text, x);
    EXPECT_TRUE(same<S>(r.v, f)) << text;
    EXPECT_TRUE(same<S>(r.d, df)) << text;
  };
  check("sin(x)", S(sin(x)), S(cos(x)));
  check("cos(x)", S(cos(x)), S(-sin(x)));
  check("tan(x)", S(sin(x) / cos(x)), S(1 / (cos(x) * cos(x))));
  check("exp(x)", S(exp(x)), S(exp(x)));
  check("log(x)", S(log(x)), S(1 / x));
  check("sqrt(x)", S(sqrt(x)), S(1 / (2 * sqrt(x))));
  check("x^3", S(x * x * x), S(3 * x * x));
  check("1/x", S(1 / x), S(-1 / (x * x)));
  check("x^-2", S(1 / (x * x)), S(-2 / (x * x * x)));
  check("x^x", S(exp(x * log(x))), S(exp(x * log(x)) * (log(x) + 1)));
  check("2*x - 5", S(2 * x - 5), S(2));
}

TYPED_TEST(Dual, SecondDerivativesByNesting) {
  using S = TypeParam;
  using std::cos;
  using std::exp;
  using std::log;
  using std::sin;
  using std::sqrt;
  const S x = v<S>("1.3");
  const auto check = [&](const std::string& text, const S& f, const S& df, const S& ddf) {
    const auto r = second<S>(text, x);
    EXPECT_TRUE(same<S>(r.v.v, f)) << text;
    EXPECT_TRUE(same<S>(r.v.d, df)) << text;
    EXPECT_TRUE(same<S>(r.d.v, df)) << text;
    EXPECT_TRUE(same<S>(r.d.d, ddf)) << text;
  };
  check("x^3", S(x * x * x), S(3 * x * x), S(6 * x));
  check("sin(x)", S(sin(x)), S(cos(x)), S(-sin(x)));
  check("exp(2*x)", S(exp(2 * x)), S(2 * exp(2 * x)), S(4 * exp(2 * x)));
  check("1/x", S(1 / x), S(-1 / (x * x)), S(2 / (x * x * x)));
  check("sqrt(x)", S(sqrt(x)), S(1 / (2 * sqrt(x))), S(-1 / (4 * x * sqrt(x))));
  check("log(x)", S(log(x)), S(1 / x), S(-1 / (x * x)));
}

TEST(DualExact, RationalDerivativesAreExact) {
  using R = rbhd::Dual<rational>;
  const auto e = rbhd::Expression::parse("x^3/3 - 0.1*x", {"x"}, "test");
  const R r = e.evaluate<R>({variable(rational(1, 2), rational(1))});
  EXPECT_EQ(r.v, rational(1, 24) - rational(1, 20));
  EXPECT_EQ(r.d, rational(1, 4) - rational(1, 10));
  EXPECT_THROW(rbhd::Expression::parse("sin(x)", {"x"}, "").evaluate<R>({variable(rational(0), rational(1))}),
               Error);
}

TEST(DualArithmetic, MixedOperandsAndHelpers) {
  using D = rbhd::Dual<double>;
  using DD = rbhd::Dual<D>;
  static_assert(std::is_same_v<BaseScalar<DD>::type, double>);
  static_assert(std::is_same_v<BaseScalar<double>::type, double>);
  const D x = variable(2.0, 1.0);
  const D y = 3 * x + 1.5 - x / 2 + (-x) * x;  // 3x + 1.5 − x/2 − x²
  EXPECT_DOUBLE_EQ(y.v, 6.0 + 1.5 - 1.0 - 4.0);
  EXPECT_DOUBLE_EQ(y.d, 3.0 - 0.5 - 4.0);
  const D z = 1 / x - 2.0 / x;  // −1/x
  EXPECT_DOUBLE_EQ(z.d, 1.0 / 4.0);
  EXPECT_TRUE(x < 3);
  EXPECT_TRUE(x > 1.0);
  EXPECT_TRUE(x == variable(2.0, 5.0));  // comparison by value
  const DD c = lift<DD>(4.0);
  EXPECT_EQ(c.v.v, 4.0);
  EXPECT_EQ(c.v.d, 0.0);
  EXPECT_EQ(c.d.v, 0.0);
  EXPECT_EQ(c.d.d, 0.0);
  const D p = pow_int(x, -3);
  EXPECT_DOUBLE_EQ(p.v, 1.0 / 8.0);
  EXPECT_DOUBLE_EQ(p.d, -3.0 / 16.0);
  EXPECT_EQ(pow_int(rational(2, 3), 3), rational(8, 27));
  EXPECT_EQ(pow_int(rational(2, 3), 0), rational(1));
  EXPECT_EQ(pow_int(rational(2, 3), -2), rational(9, 4));
}

}  // namespace
}  // namespace rbhd::testing
