#include "rbhd/core/error.hpp"
#include "rbhd/core/scalar.hpp"

#include <charconv>
#include <cctype>

namespace rbhd {

namespace {

/// The exact value of a number literal: "[+-]d+[/d+]" or "[+-](d+[.d*]|.d+)[(e|E)[+-]d+]".
rational exact_value(const std::string& text) {
  using boost::multiprecision::cpp_int;
  const auto fail = [&]() -> rational {
    throw Error("not_a_number", "'" + text + "' is not a number (expected e.g. 3, -2.5e-3, 1/3)");
  };
  std::size_t i = 0;
  const std::size_t n = text.size();
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  const auto digits = [&](std::string& out) {
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) out += text[i++];
  };
  std::string whole, frac, expo, denom;
  digits(whole);
  rational value;
  if (i < n && text[i] == '/') {
    ++i;
    digits(denom);
    if (whole.empty() || denom.empty() || i != n) return fail();
    whole.erase(0, std::min(whole.find_first_not_of('0'), whole.size() - 1));
    denom.erase(0, std::min(denom.find_first_not_of('0'), denom.size() - 1));
    const cpp_int d(denom);
    if (d == 0) throw Error("not_a_number", "'" + text + "' divides by zero");
    value = rational(cpp_int(whole), d);
  } else {
    if (i < n && text[i] == '.') {
      ++i;
      digits(frac);
    }
    if (whole.empty() && frac.empty()) return fail();
    bool exp_negative = false;
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
      ++i;
      if (i < n && (text[i] == '+' || text[i] == '-')) exp_negative = text[i++] == '-';
      digits(expo);
      if (expo.empty() || expo.size() > 6) return fail();
    }
    if (i != n) return fail();
    long e = (expo.empty() ? 0 : std::stol(expo)) * (exp_negative ? -1 : 1) - static_cast<long>(frac.size());
    std::string digits = whole + frac;  // decimal digits; cpp_int would read a leading 0 as octal
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));
    const cpp_int mantissa(digits);
    const cpp_int scale = boost::multiprecision::pow(cpp_int(10), static_cast<unsigned>(e < 0 ? -e : e));
    value = e < 0 ? rational(mantissa, scale) : rational(mantissa * scale);
  }
  return negative ? rational(-value) : value;
}

}  // namespace

template <> std::string to_string<double>(const double& x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}
template <> std::string to_string<mp50>(const mp50& x) { return x.str(std::numeric_limits<mp50>::digits10); }
template <> std::string to_string<mp100>(const mp100& x) { return x.str(std::numeric_limits<mp100>::digits10); }
template <> std::string to_string<rational>(const rational& x) { return x.str(); }

template <> rational parse_scalar<rational>(const std::string& text) { return exact_value(text); }

template <> double parse_scalar<double>(const std::string& text) {
  const rational v = exact_value(text);  // validates
  if (text.find('/') == std::string::npos) return std::strtod(text.c_str(), nullptr);  // correctly rounded
  return static_cast<double>(v);
}

template <class S> static S parse_floating(const std::string& text) {
  const rational v = exact_value(text);
  if (text.find('/') == std::string::npos) return S(text);  // correctly rounded decimal
  return S(numerator(v)) / S(denominator(v));
}
template <> mp50 parse_scalar<mp50>(const std::string& text) { return parse_floating<mp50>(text); }
template <> mp100 parse_scalar<mp100>(const std::string& text) { return parse_floating<mp100>(text); }

}  // namespace rbhd
