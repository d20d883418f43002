// rbhd — model-file expressions (docs/model-format.md §3): parsed once, evaluated in any scalar or dual.
//
// Grammar (whitespace is ignored; ^ is right-associative and binds tighter than unary minus, so
// -x^2 = -(x^2) and 2^3^2 = 2^9):
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power
//   power   := primary ('^' unary)?
//   primary := number | name | 'pi' | function '(' sum ')' | '(' sum ')'
//   number  := digits ['.' digits] [('e' | 'E') ['+' | '-'] digits]  |  '.' digits [exponent]
//   function:= sin | cos | tan | exp | log | sqrt
// Numbers are exact decimals: each literal keeps its text and is read with parse_scalar<S> once at
// parse time for each scalar (so "0.1" is 1/10 in rational and correctly rounded in double).
//
// The parser is a hand-written recursive descent (src/expression.cpp): the grammar is six rules,
// errors must name the exact position (a generated parser or a library would make that harder, and
// would be a dependency for a few dozen lines).
//
// Evaluation is a tree walk with a switch on the node kind; nodes are immutable and shared, so an
// Expression is one shared pointer. A power whose exponent is a constant integer expression is
// folded at parse time to pow_int (exact repeated multiplication); any other power is exp(b·log a).
#pragma once

#include "rbhd/core/error.hpp"
#include "rbhd/core/scalar.hpp"
#include "rbhd/model/dual.hpp"

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace rbhd {

namespace expression_detail {

enum class Kind : unsigned char {
  number, variable, pi, neg, add, sub, mul, div, pow_int, pow, sin, cos, tan, exp, log, sqrt
};

/// A number literal read once per scalar (double lives inline in Node for the hot path).
struct Literal {
  std::string text;
  mp50 as_mp50;
  mp100 as_mp100;
  rational as_rational;
};

struct Node {
  Kind kind = Kind::number;
  double value = 0;                       // number: the literal rounded to double
  std::size_t index = 0;                  // variable: position in `names`
  int exponent = 0;                       // pow_int
  std::shared_ptr<const Node> a, b;       // operands (a only for unary nodes)
  std::shared_ptr<const Literal> literal; // number
};

template <class B> const B& literal_value(const Node& n) {
  if constexpr (std::is_same_v<B, double>) {
    return n.value;
  } else if constexpr (std::is_same_v<B, mp50>) {
    return n.literal->as_mp50;
  } else if constexpr (std::is_same_v<B, mp100>) {
    return n.literal->as_mp100;
  } else {
    static_assert(std::is_same_v<B, rational>, "expressions evaluate in double, mp50, mp100, rational or duals of them");
    return n.literal->as_rational;
  }
}

}  // namespace expression_detail

/// An expression of docs/model-format.md §3 over a fixed list of variable names.
class Expression {
 public:
  /// The constant 0.
  Expression();

  /// Parses `text`; `names` are the variables it may use, in evaluation order ("t" and "pi" are
  /// reserved: `t` must be among `names` to be used; `pi` is the constant). Positions count
  /// characters from 1. Errors: Error("parse_error", "<where>: expected … at position K in '<text>'")
  /// and Error("unknown_name", "<where>: unknown name 'z' at position K in '<text>'") (also for an
  /// unknown function), where `where` is a caller-given location string (e.g. "constraints[2].gap").
  static Expression parse(const std::string& text, const std::vector<std::string>& names, const std::string& where);

  /// Value at `values` (same order as names). T is any of the four scalars or a (nested) Dual of one.
  /// In rational arithmetic (BaseScalar is rational) sin/cos/tan/exp/log/sqrt, pi and non-integer
  /// powers throw Error("not_exact", "<where>: 'sin' needs a floating scalar (--scalar double, mp50
  /// or mp100)"); an exact division by zero throws Error("not_a_number", "<where>: division by zero").
  /// A wrong number of values throws Error("dimension_mismatch").
  template <class T> T evaluate(const std::vector<T>& values) const {
    RBHD_THROW_UNLESS(values.size() == data_->arity, "dimension_mismatch",
                      data_->where << ": '" << data_->text << "' takes " << data_->arity << " values, got "
                                   << values.size());
    return eval<T>(*data_->root, values);
  }

  /// Whether the value can depend on variable i (structural: the name occurs).
  bool depends_on(std::size_t i) const { return i < data_->uses.size() && data_->uses[i]; }

  /// True iff the expression is a polynomial of degree ≤ 1 in the variables flagged in `in`, with
  /// coefficients that depend on no variable flagged in `in` (division only by expressions free of
  /// them, powers only with constant non-negative integer exponents). Structural, conservative:
  /// false means "not proven affine". Entries of `in` beyond its size count as unflagged.
  bool affine_in(const std::vector<bool>& in) const;

  /// True iff it uses a transcendental function, pi, or a non-integer/non-constant power.
  bool transcendental() const { return data_->transcendental; }

  const std::string& text() const { return data_->text; }

 private:
  using Node = expression_detail::Node;
  using Kind = expression_detail::Kind;

  struct Data {
    std::shared_ptr<const Node> root;
    std::string text;
    std::string where;
    std::size_t arity = 0;
    std::vector<bool> uses;
    bool transcendental = false;
  };
  explicit Expression(std::shared_ptr<const Data> data) : data_(std::move(data)) {}

  [[noreturn]] void fail_not_exact(const char* what) const;
  [[noreturn]] void fail_division_by_zero() const;

  template <class T> T eval(const Node& n, const std::vector<T>& x) const;

  std::shared_ptr<const Data> data_;
};

template <class T> T Expression::eval(const Node& n, const std::vector<T>& x) const {
  using B = typename BaseScalar<T>::type;
  constexpr bool exact = ScalarTraits<B>::is_exact;
  using std::cos;
  using std::exp;
  using std::log;
  using std::sin;
  using std::sqrt;
  using std::tan;
  switch (n.kind) {
    case Kind::number:
      if constexpr (std::is_same_v<T, B>) {
        return expression_detail::literal_value<B>(n);
      } else {
        return lift<T>(expression_detail::literal_value<B>(n));
      }
    case Kind::variable:
      return x[n.index];
    case Kind::neg:
      return T(-eval<T>(*n.a, x));
    case Kind::add:
      return T(eval<T>(*n.a, x) + eval<T>(*n.b, x));
    case Kind::sub:
      return T(eval<T>(*n.a, x) - eval<T>(*n.b, x));
    case Kind::mul:
      return T(eval<T>(*n.a, x) * eval<T>(*n.b, x));
    case Kind::div: {
      const T num = eval<T>(*n.a, x);
      const T den = eval<T>(*n.b, x);
      if constexpr (exact) {
        if (base_value(den) == 0) fail_division_by_zero();
      }
      return T(num / den);
    }
    case Kind::pow_int: {
      const T base = eval<T>(*n.a, x);
      if constexpr (exact) {
        if (n.exponent < 0 && base_value(base) == 0) fail_division_by_zero();
      }
      return pow_int(base, n.exponent);
    }
    default:
      break;
  }
  // The floating-only kinds.
  if constexpr (exact) {
    switch (n.kind) {
      case Kind::pi: fail_not_exact("pi");
      case Kind::pow: fail_not_exact("^");
      case Kind::sin: fail_not_exact("sin");
      case Kind::cos: fail_not_exact("cos");
      case Kind::tan: fail_not_exact("tan");
      case Kind::exp: fail_not_exact("exp");
      case Kind::log: fail_not_exact("log");
      case Kind::sqrt: fail_not_exact("sqrt");
      default: break;
    }
  } else {
    switch (n.kind) {
      case Kind::pi: return lift<T>(boost::math::constants::pi<B>());
      case Kind::pow: return T(exp(T(eval<T>(*n.b, x) * log(eval<T>(*n.a, x)))));
      case Kind::sin: return T(sin(eval<T>(*n.a, x)));
      case Kind::cos: return T(cos(eval<T>(*n.a, x)));
      case Kind::tan: return T(tan(eval<T>(*n.a, x)));
      case Kind::exp: return T(exp(eval<T>(*n.a, x)));
      case Kind::log: return T(log(eval<T>(*n.a, x)));
      case Kind::sqrt: return T(sqrt(eval<T>(*n.a, x)));
      default: break;
    }
  }
  RBHD_DEMAND(false);
  return lift<T>(B(0));  // unreachable
}

}  // namespace rbhd
