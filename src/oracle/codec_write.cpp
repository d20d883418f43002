// The codec's writers (src/oracle/codec.hpp): JSON text written directly, and the same values as a
// nlohmann::json tree.
#include "oracle/codec.hpp"

#include "rbhd/io/oracle.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rbhd::oracle {

/// The shortest digits that round-trip (std::to_chars), laid out as nlohmann::json::dump lays out a
/// double (its format_buffer: digits with the point inside when the decimal exponent n of the
/// leading digit's position is in (−4, 15], a ".0" after integers, otherwise d.ddde±XX).
void put_double(std::string& o, double x) {
  if (!std::isfinite(x)) {
    o += "null";
    return;
  }
  if (std::signbit(x)) {
    o += '-';
    x = -x;
  }
  if (x == 0) {
    o += "0.0";
    return;
  }
  std::array<char, 32> sci;  // d.ddde±XX
  const char* end = std::to_chars(sci.data(), sci.data() + sci.size(), x, std::chars_format::scientific).ptr;
  const char* e = std::find(static_cast<const char*>(sci.data()), end, 'e');
  std::array<char, 20> d;  // the digits, at most 17
  int k = 0;
  for (const char* p = sci.data(); p != e; ++p)
    if (*p != '.') d[static_cast<std::size_t>(k++)] = *p;
  int exponent = 0;
  std::from_chars(e + 1 + (e[1] == '+'), end, exponent);
  const int n = exponent + 1;  // the point goes after n digits
  const auto digits = [&](int from, int to) { o.append(d.data() + from, static_cast<std::size_t>(to - from)); };
  if (k <= n && n <= 15) {
    digits(0, k);
    o.append(static_cast<std::size_t>(n - k), '0');
    o += ".0";
  } else if (0 < n && n <= 15) {
    digits(0, n);
    o += '.';
    digits(n, k);
  } else if (-4 < n && n <= 0) {
    o += "0.";
    o.append(static_cast<std::size_t>(-n), '0');
    digits(0, k);
  } else {
    o += d[0];
    if (k > 1) {
      o += '.';
      digits(1, k);
    }
    o += e[1] == '-' ? "e-" : "e+";
    const char* x10 = e + 2;  // at least two digits, as dump writes them
    o.append(x10, static_cast<std::size_t>(end - x10));
  }
}

/// As nlohmann::json::dump escapes (without ensure_ascii): '"', '\\' and the control characters;
/// other bytes as they are. A byte that is not part of valid UTF-8 (only possible in a message that
/// quotes a malformed line) is written as U+FFFD, where dump would throw.
void put_string(std::string& o, std::string_view s) {
  o += '"';
  std::size_t plain = 0;  // s[plain, i) is still to be copied
  const auto flush = [&](std::size_t i) { o.append(s.data() + plain, i - plain); };
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x80 && c != '"' && c != '\\') {
      ++i;
      continue;
    }
    if (c >= 0x80) {  // a UTF-8 sequence: lead byte, continuation bytes, no overlong or surrogate forms
      const std::size_t len = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
      bool ok = len != 0 && i + len <= s.size();
      for (std::size_t j = 1; ok && j < len; ++j) ok = (static_cast<unsigned char>(s[i + j]) & 0xc0) == 0x80;
      if (ok && len >= 3) {
        const auto c1 = static_cast<unsigned char>(s[i + 1]);
        ok = !(c == 0xe0 && c1 < 0xa0) && !(c == 0xed && c1 >= 0xa0) && !(c == 0xf0 && c1 < 0x90) && !(c == 0xf4 && c1 >= 0x90);
      }
      if (ok) {
        i += len;
        continue;
      }
      flush(i);
      o += "\xef\xbf\xbd";
      plain = ++i;
      continue;
    }
    flush(i);
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\b': o += "\\b"; break;
      case '\f': o += "\\f"; break;
      case '\n': o += "\\n"; break;
      case '\r': o += "\\r"; break;
      case '\t': o += "\\t"; break;
      default: {
        constexpr char hex[] = "0123456789abcdef";
        o += "\\u00";
        o += hex[c >> 4];
        o += hex[c & 15];
      }
    }
    plain = ++i;
  }
  flush(s.size());
  o += '"';
}

template <class I> void put_integer(std::string& o, I i) {
  std::array<char, 24> b;
  o.append(b.data(), static_cast<std::size_t>(std::to_chars(b.data(), b.data() + b.size(), i).ptr - b.data()));
}

void put_number(std::string& o, const Number& n) {
  if (n.kind == Number::integer) put_integer(o, n.i);
  else if (n.kind == Number::unsigned_integer) put_integer(o, n.u);
  else put_double(o, n.x);
}

void put_scalar(std::string& o, const Scalar& s) {
  switch (s.kind) {
    case Scalar::null: o += "null"; break;
    case Scalar::boolean: o += s.b ? "true" : "false"; break;
    case Scalar::number: put_number(o, s.n); break;
    case Scalar::string: put_string(o, s.s); break;
  }
}

Names::Names(const ConstraintSet& k) : K(k) {
  for (std::size_t i = 0; i < K.size(); ++i) {
    put_string(quoted.emplace_back(), K[i].name);
    sorted.push_back(i);
  }
  std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) { return K[a].name < K[b].name; });
}

namespace {
/// The keys of an object in increasing byte order, as a nlohmann::json object holds them (RBHD_CHECKED).
/// A key out of order is a bug of an op's writer, not of a request: it stops the program, since an
/// exception would only send the line the general way, which has no such check, and hide it.
[[maybe_unused]] void key_in_order(std::string_view& last, std::string_view k) {
  if (!last.empty() && !(last < k)) {
    std::fprintf(stderr, "rbhd: internal error: answer key \"%.*s\" written after \"%.*s\" (keys must increase)\n",
                 static_cast<int>(k.size()), k.data(), static_cast<int>(last.size()), last.data());
    std::abort();
  }
  last = k;
}
}  // namespace

void TextWriter::add_top_level(std::string_view key, std::string_view text) {
  RBHD_DEMAND(top_count_ < top_.size());
  std::size_t i = top_count_++;
  for (; i > 0 && key < top_[i - 1].key; --i) top_[i] = top_[i - 1];
  top_[i] = Member{key, text};
}

void TextWriter::begin_object() {
  sep();
  o_ += '{';
  ++depth_;
#ifdef RBHD_CHECKED
  RBHD_DEMAND(static_cast<std::size_t>(depth_) < last_key_.size());
  last_key_[static_cast<std::size_t>(depth_)] = {};
#endif
}

void TextWriter::end_object() {
  if (depth_ == 1) flush_top_level("\x7f");  // every remaining member
  o_ += '}';
  --depth_;
}

void TextWriter::begin_array() {
  sep();
  o_ += '[';
  ++depth_;
}

void TextWriter::end_array() {
  o_ += ']';
  --depth_;
}

void TextWriter::key(std::string_view k) {
  if (depth_ == 1) flush_top_level(k);
#ifdef RBHD_CHECKED
  key_in_order(last_key_[static_cast<std::size_t>(depth_)], k);
#endif
  sep();
  o_ += '"', o_ += k, o_ += "\":";
}

void TextWriter::key(std::size_t constraint) {
#ifdef RBHD_CHECKED
  key_in_order(last_key_[static_cast<std::size_t>(depth_)], names_.K[constraint].name);
#endif
  sep();
  o_ += names_.quoted[constraint];
  o_ += ':';
}

void TextWriter::constraint(std::size_t k) {
  sep();
  o_ += names_.quoted[k];
}

void TextWriter::integer(std::int64_t i) {
  sep();
  put_integer(o_, i);
}

void TextWriter::unsigned_integer(std::uint64_t u) {
  sep();
  put_integer(o_, u);
}

void TreeWriter::put(json v) {
  if (open_.empty()) result_ = std::move(v);
  else if (open_.back().second.is_array()) open_.back().second.push_back(std::move(v));
  else open_.back().second[key_] = std::move(v);
}

void TreeWriter::open(json v) { open_.emplace_back(std::move(key_), std::move(v)); }

void TreeWriter::close() {
  auto [key, v] = std::move(open_.back());
  open_.pop_back();
  key_ = std::move(key);
  put(std::move(v));
}

namespace {

void write(std::string& o, const json& j) {
  switch (j.type()) {
    case json::value_t::object: {
      o += '{';
      bool first = true;
      for (const auto& [k, v] : j.items()) {
        if (!first) o += ',';
        first = false;
        put_string(o, k);
        o += ':';
        write(o, v);
      }
      o += '}';
      break;
    }
    case json::value_t::array: {
      o += '[';
      for (std::size_t i = 0; i < j.size(); ++i) {
        if (i) o += ',';
        write(o, j[i]);
      }
      o += ']';
      break;
    }
    case json::value_t::string: put_string(o, j.get_ref<const std::string&>()); break;
    case json::value_t::boolean: o += j.get<bool>() ? "true" : "false"; break;
    case json::value_t::number_integer: put_integer(o, j.get<std::int64_t>()); break;
    case json::value_t::number_unsigned: put_integer(o, j.get<std::uint64_t>()); break;
    case json::value_t::number_float: put_double(o, j.get<double>()); break;
    default: o += "null";  // null (binary and discarded values do not occur in answers)
  }
}

}  // namespace

std::string text_of(const json& j, const std::string& field) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number()) return json_text(j);
  throw Error("not_a_number", field + " must be a number or a string, got " + std::string(j.type_name()));
}

std::string text_of(const Scalar& s) {
  if (s.kind == Scalar::string) return std::string(s.s);
  if (s.kind != Scalar::number) throw NotFast();
  std::string o;
  put_number(o, s.n);
  return o;
}

}  // namespace rbhd::oracle

namespace rbhd {

std::string json_text(const nlohmann::json& value) {
  std::string o;
  oracle::write(o, value);
  return o;
}

}  // namespace rbhd
