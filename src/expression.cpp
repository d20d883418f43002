// rbhd — the expression parser (recursive descent; grammar in include/rbhd/model/expression.hpp).
#include "rbhd/model/expression.hpp"

#include <cctype>
#include <climits>
#include <optional>
#include <string>
#include <string_view>

namespace rbhd {

namespace {

using expression_detail::Kind;
using expression_detail::Literal;
using expression_detail::Node;
using NodePtr = std::shared_ptr<const Node>;

struct Function {
  const char* name;
  Kind kind;
};
constexpr Function functions[] = {{"sin", Kind::sin}, {"cos", Kind::cos}, {"tan", Kind::tan},
                                  {"exp", Kind::exp}, {"log", Kind::log}, {"sqrt", Kind::sqrt}};

NodePtr make(Kind kind, NodePtr a = nullptr, NodePtr b = nullptr) {
  auto n = std::make_shared<Node>();
  n->kind = kind;
  n->a = std::move(a);
  n->b = std::move(b);
  return n;
}

class Parser {
 public:
  Parser(const std::string& text, const std::vector<std::string>& names, const std::string& where)
      : text_(text), names_(names), where_(where) {}

  NodePtr parse() {
    NodePtr root = sum();
    skip_space();
    if (pos_ != text_.size()) fail("an operator or the end");
    return root;
  }

 private:
  const std::string& text_;
  const std::vector<std::string>& names_;
  const std::string& where_;
  std::size_t pos_ = 0;

  [[noreturn]] void fail(const std::string& expected) const { fail_at(expected, pos_); }
  [[noreturn]] void fail_at(const std::string& expected, std::size_t at) const {
    throw Error("parse_error", where_ + ": expected " + expected + " at position " + std::to_string(at + 1) +
                                   " in '" + text_ + "'");
  }
  [[noreturn]] void unknown(const std::string& what, const std::string& name, std::size_t at) const {
    throw Error("unknown_name", where_ + ": unknown " + what + " '" + name + "' at position " +
                                    std::to_string(at + 1) + " in '" + text_ + "'");
  }

  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  /// Consumes `c` (after whitespace) if it is next.
  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool digit_at(std::size_t i) const {
    return i < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i]));
  }

  NodePtr sum() {
    NodePtr left = product();
    for (;;) {
      if (accept('+')) {
        left = make(Kind::add, left, product());
      } else if (accept('-')) {
        left = make(Kind::sub, left, product());
      } else {
        return left;
      }
    }
  }

  NodePtr product() {
    NodePtr left = unary();
    for (;;) {
      if (accept('*')) {
        left = make(Kind::mul, left, unary());
      } else if (accept('/')) {
        left = make(Kind::div, left, unary());
      } else {
        return left;
      }
    }
  }

  NodePtr unary() {
    if (accept('-')) return make(Kind::neg, unary());
    if (accept('+')) return unary();
    return power();
  }

  NodePtr power() {
    NodePtr base = primary();
    if (!accept('^')) return base;
    NodePtr exponent = unary();  // right-associative: 2^3^2 = 2^(3^2); 2^-1 is allowed
    if (const auto n = constant_integer(exponent)) {
      auto node = std::make_shared<Node>();
      node->kind = Kind::pow_int;
      node->a = base;
      node->exponent = *n;
      return node;
    }
    return make(Kind::pow, base, exponent);
  }

  NodePtr primary() {
    skip_space();
    const std::size_t start = pos_;
    if (pos_ >= text_.size()) fail("a number, a name or '('");
    const char c = text_[pos_];
    if (c == '(') {
      ++pos_;
      NodePtr inner = sum();
      if (!accept(')')) fail("')'");
      return inner;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && digit_at(pos_ + 1))) return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
        ++pos_;
      const std::string name = text_.substr(start, pos_ - start);
      skip_space();
      if (pos_ < text_.size() && text_[pos_] == '(') {
        for (const Function& f : functions) {
          if (name == f.name) {
            ++pos_;
            NodePtr argument = sum();
            if (!accept(')')) fail("')'");
            return make(f.kind, argument);
          }
        }
        bool is_variable = false;
        for (const std::string& v : names_) is_variable = is_variable || v == name;
        if (!is_variable && name != "pi") unknown("function", name, start);
        // A variable followed by '(' falls through: the caller reports the missing operator.
      }
      if (name == "pi") return make(Kind::pi);
      for (std::size_t i = 0; i < names_.size(); ++i) {
        if (names_[i] == name) {
          auto node = std::make_shared<Node>();
          node->kind = Kind::variable;
          node->index = i;
          return node;
        }
      }
      unknown("name", name, start);
    }
    fail("a number, a name or '('");
  }

  NodePtr number() {
    const std::size_t start = pos_;
    while (digit_at(pos_)) ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      while (digit_at(pos_)) ++pos_;
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t i = pos_ + 1;
      if (i < text_.size() && (text_[i] == '+' || text_[i] == '-')) ++i;
      if (!digit_at(i)) fail_at("digits of the exponent", i);
      pos_ = i;
      while (digit_at(pos_)) ++pos_;
    }
    auto literal = std::make_shared<Literal>();
    literal->text = text_.substr(start, pos_ - start);
    auto node = std::make_shared<Node>();
    node->kind = Kind::number;
    try {
      literal->as_rational = parse_scalar<rational>(literal->text);
      literal->as_mp50 = parse_scalar<mp50>(literal->text);
      literal->as_mp100 = parse_scalar<mp100>(literal->text);
      node->value = parse_scalar<double>(literal->text);
    } catch (const Error&) {
      fail_at("a number with an exponent of at most 6 digits", start);
    }
    node->literal = std::move(literal);
    return node;
  }

  /// The value of `e` if it is a constant (no variable, no floating-only operation) integer that fits
  /// an int; such powers become pow_int.
  static std::optional<int> constant_integer(const NodePtr& e) {
    bool ok = true;
    check_constant(*e, ok);
    if (!ok) return std::nullopt;
    try {
      const rational r = constant_value(*e);
      if (denominator(r) != 1) return std::nullopt;
      const auto& k = numerator(r);
      if (k > INT_MAX || k < -INT_MAX) return std::nullopt;
      return static_cast<int>(k);
    } catch (const Error&) {  // e.g. 1/0: left to evaluation, which reports it
      return std::nullopt;
    }
  }
  /// Exact value of a node that passed check_constant.
  static rational constant_value(const Node& n) {
    switch (n.kind) {
      case Kind::number: return n.literal->as_rational;
      case Kind::neg: return -constant_value(*n.a);
      case Kind::add: return constant_value(*n.a) + constant_value(*n.b);
      case Kind::sub: return constant_value(*n.a) - constant_value(*n.b);
      case Kind::mul: return constant_value(*n.a) * constant_value(*n.b);
      case Kind::div: {
        const rational den = constant_value(*n.b);
        if (den == 0) throw Error("not_a_number", "division by zero");
        return constant_value(*n.a) / den;
      }
      default: {  // pow_int
        const rational base = constant_value(*n.a);
        if (n.exponent < 0 && base == 0) throw Error("not_a_number", "division by zero");
        return pow_int(base, n.exponent);
      }
    }
  }
  static void check_constant(const Node& n, bool& ok) {
    switch (n.kind) {
      case Kind::number: return;
      case Kind::neg: case Kind::add: case Kind::sub: case Kind::mul: case Kind::div: case Kind::pow_int:
        check_constant(*n.a, ok);
        if (n.b) check_constant(*n.b, ok);
        return;
      default:
        ok = false;
    }
  }
};

void collect(const Node& n, std::vector<bool>& uses, bool& transcendental) {
  switch (n.kind) {
    case Kind::variable: uses[n.index] = true; break;
    case Kind::pi: case Kind::pow: case Kind::sin: case Kind::cos: case Kind::tan: case Kind::exp:
    case Kind::log: case Kind::sqrt:
      transcendental = true;
      break;
    default: break;
  }
  if (n.a) collect(*n.a, uses, transcendental);
  if (n.b) collect(*n.b, uses, transcendental);
}

/// Degree class for affine_in: free of the flagged variables, affine in them, or not proven affine.
enum class Degree { free, affine, other };

Degree degree(const Node& n, const std::vector<bool>& in) {
  const auto worst = [](Degree a, Degree b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; };
  switch (n.kind) {
    case Kind::number: case Kind::pi: return Degree::free;
    case Kind::variable: return n.index < in.size() && in[n.index] ? Degree::affine : Degree::free;
    case Kind::neg: return degree(*n.a, in);
    case Kind::add: case Kind::sub: return worst(degree(*n.a, in), degree(*n.b, in));
    case Kind::mul: {
      const Degree a = degree(*n.a, in), b = degree(*n.b, in);
      if (a == Degree::other || b == Degree::other) return Degree::other;
      if (a == Degree::affine && b == Degree::affine) return Degree::other;
      return worst(a, b);
    }
    case Kind::div: {
      const Degree a = degree(*n.a, in);
      return degree(*n.b, in) == Degree::free ? a : Degree::other;
    }
    case Kind::pow_int: {
      const Degree a = degree(*n.a, in);
      if (a == Degree::free || n.exponent == 0) return Degree::free;
      return a == Degree::affine && n.exponent == 1 ? Degree::affine : Degree::other;
    }
    default: {  // pow and the functions: affine only when free of the flagged variables
      Degree d = degree(*n.a, in);
      if (n.b) d = worst(d, degree(*n.b, in));
      return d == Degree::free ? Degree::free : Degree::other;
    }
  }
}

}  // namespace

Expression::Expression() : Expression(parse("0", {}, "")) {}

Expression Expression::parse(const std::string& text, const std::vector<std::string>& names,
                             const std::string& where) {
  auto data = std::make_shared<Data>();
  data->root = Parser(text, names, where).parse();
  data->text = text;
  data->where = where;
  data->arity = names.size();
  data->uses.assign(names.size(), false);
  collect(*data->root, data->uses, data->transcendental);
  return Expression(std::move(data));
}

bool Expression::affine_in(const std::vector<bool>& in) const { return degree(*data_->root, in) != Degree::other; }

void Expression::fail_not_exact(const char* what) const {
  // Built by appending, not as "'" + std::string(what) + "'": GCC 12 raises a false -Wrestrict on
  // "literal" + std::string&& at -O3 (GCC bug 105329; docs/platform.md §6).
  std::string message = data_->where;
  message += ": ";
  if (std::string_view(what) == "^") {
    message += "'^' with a non-integer exponent";
  } else {
    message += '\'';
    message += what;
    message += '\'';
  }
  message += " needs a floating scalar (--scalar double, mp50 or mp100)";
  throw Error("not_exact", message);
}

void Expression::fail_division_by_zero() const { throw Error("not_a_number", data_->where + ": division by zero"); }

}  // namespace rbhd
