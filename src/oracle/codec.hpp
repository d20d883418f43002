// The oracle's JSON codec (docs/protocol.md §4): reading request lines and writing answers, in one place.
//
// Reading. A request is read one of two ways, with the same accessors (has, mode, vector, scalar,
// slip, …), so each op's request is parsed by one function template (src/oracle/op_*.cpp):
//   - FastRequest: simdjson On-Demand over a line that is a flat object (values scalars, arrays of
//     scalars or objects of scalars, no key twice). Its accessors throw NotFast wherever the general
//     way might answer differently (an unexpected type, a size, a name), so the fast path only ever
//     gives the answer the general way gives; errors are always answered by the general way.
//   - JsonRequest: a nlohmann::json tree (Oracle::answer, and every line the fast way does not take),
//     with the checks and messages of docs/protocol.md §4.
// Writing. Each op writes its answer once, to a writer: TextWriter appends JSON text directly (the
// query path); the general way writes to an AnswerWriter (rbhd/io/answer_writer.hpp), TreeWriter
// building the nlohmann::json that Oracle::answer returns. Keys are written in
// increasing byte order, the order of a nlohmann::json object, so both give the same text (checked in
// RBHD_CHECKED builds). Numbers in double: shortest round trip by std::to_chars, in
// nlohmann::json::dump's layout ("1.0", "0.0001", "1e+16"); other scalars as strings.
#pragma once

#include "rbhd/io/answer_writer.hpp"
#include "rbhd/io/model_file.hpp"
#include "rbhd/io/operations.hpp"
#include "rbhd/model/model.hpp"

#include <array>
#include <cstdint>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace rbhd::oracle {

using json = nlohmann::json;

/// Thrown by FastRequest's accessors: the line takes the general way.
struct NotFast : std::exception {
  const char* what() const noexcept override { return "not a fast-path request"; }
};

/// A JSON number as json::parse types it: an integer if it has no fraction or exponent and fits
/// std::int64_t (negative) or std::uint64_t, otherwise the nearest double.
struct Number {
  enum Kind : std::uint8_t { integer, unsigned_integer, floating } kind = integer;
  std::int64_t i = 0;
  std::uint64_t u = 0;
  double x = 0;
  double value() const { return kind == integer ? static_cast<double>(i) : kind == unsigned_integer ? static_cast<double>(u) : x; }
};

/// A JSON scalar of a FastRequest; strings point into the parser's buffer (valid until the next line).
struct Scalar {
  enum Kind : std::uint8_t { null, boolean, number, string } kind = null;
  bool b = false;
  Number n;
  std::string_view s;
};

// ---- writing ------------------------------------------------------------------------------------

void put_double(std::string& o, double x);          ///< "null" if not finite
void put_string(std::string& o, std::string_view s);  ///< quoted and escaped as dump escapes
void put_number(std::string& o, const Number& n);
void put_scalar(std::string& o, const Scalar& s);
/// The text of a JSON number or string as a scalar's parser reads it ("t": 0.5 → "0.5").
std::string text_of(const json& j, const std::string& field);
std::string text_of(const Scalar& s);

/// K's names as JSON text and in the order of a JSON object's keys.
struct Names {
  const ConstraintSet& K;
  std::vector<std::string> quoted;  ///< put_string of each name
  std::vector<std::size_t> sorted;  ///< indices in the byte order of the names
  explicit Names(const ConstraintSet& k);
};

class TextWriter {
 public:
  TextWriter(std::string& out, const Names& names) : o_(out), names_(names) {}
  /// Members merged into the top-level object in key order (the answer's "id" and "ok"; at most
  /// two): `text` is JSON text; both must outlive the writer. Keys are plain ASCII (the protocol's
  /// names) and must outlive the writer too (string literals, K's names).
  void add_top_level(std::string_view key, std::string_view text);

  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  void key(std::string_view k);
  void key(std::size_t constraint);  ///< a constraint's name as a key
  void constraint(std::size_t k);    ///< a constraint's name as a value
  void string(std::string_view s) { sep(), put_string(o_, s); }
  void boolean(bool b) { sep(), o_ += b ? "true" : "false"; }
  void null() { sep(), o_ += "null"; }
  void integer(std::int64_t i);
  void unsigned_integer(std::uint64_t u);
  template <class S> void number(const S& x) {
    sep();
    if constexpr (std::is_same_v<S, double>) put_double(o_, x);
    else put_string(o_, to_string(x));
  }

 private:
  void sep() {
    if (depth_ > 0 && o_.back() != '[' && o_.back() != '{' && o_.back() != ':') o_ += ',';
  }
  void flush_top_level(std::string_view before) {
    while (next_top_ < top_count_ && top_[next_top_].key < before) {
      const Member& m = top_[next_top_++];
      sep();
      o_ += '"', o_ += m.key, o_ += "\":", o_ += m.text;
    }
  }
  std::string& o_;
  const Names& names_;
  int depth_ = 0;  // open objects and arrays
  struct Member {
    std::string_view key, text;
  };
  std::array<Member, 2> top_;  // sorted by key; top_[next_top_, top_count_) not yet written
  std::size_t top_count_ = 0, next_top_ = 0;
  std::array<std::string_view, 32> last_key_;  // per depth (RBHD_CHECKED): the keys of an object increase
};

/// The general writer's nlohmann::json tree (Oracle::answer).
class TreeWriter final : public AnswerWriter {
 public:
  explicit TreeWriter(const Names& names) : AnswerWriter(names.K) {}
  json take() { return std::move(result_); }

  using AnswerWriter::key;
  void begin_object() override { open(json::object()); }
  void end_object() override { close(); }
  void begin_array() override { open(json::array()); }
  void end_array() override { close(); }
  void key(std::string_view k) override { key_ = k; }
  void string(std::string_view s) override { put(std::string(s)); }
  void boolean(bool b) override { put(b); }
  void null() override { put(nullptr); }
  void integer(std::int64_t i) override { put(i); }
  void unsigned_integer(std::uint64_t u) override { put(u); }
  void real(double x) override { put(x); }
  void digits(std::string_view text) override { put(std::string(text)); }

 private:
  void put(json v);
  void open(json v);
  void close();
  std::string key_;
  std::vector<std::pair<std::string, json>> open_;  // open containers with the key each goes under
  json result_;
};

/// A vector of numbers: [x, …].
template <class W, class S> void numbers(W& w, const Vec<S>& v) {
  w.begin_array();
  for (Eigen::Index i = 0; i < v.size(); ++i) w.number(v[i]);
  w.end_array();
}
/// A mode: its constraints' names, in declaration order.
template <class W> void names(W& w, Mode I) {
  w.begin_array();
  for (std::uint64_t b = I.bits(); b != 0; b &= b - 1) w.constraint(static_cast<std::size_t>(__builtin_ctzll(b)));
  w.end_array();
}
/// {name: value} over J's constraints, values[r] belonging to J's r-th row.
template <class W, class S> void by_name(W& w, const Names& n, Mode J, const Vec<S>& values) {
  w.begin_object();
  for (std::size_t k : n.sorted) {
    if (!J.contains(k)) continue;
    w.key(k);
    w.number(values[Mode(J.bits() & ((std::uint64_t{1} << k) - 1)).size()]);  // k's row in J
  }
  w.end_object();
}
/// {name: ±1}.
template <class W> void slips(W& w, const Names& n, const Slip& s) {
  w.begin_object();
  for (std::size_t k : n.sorted) {
    const auto it = s.find(k);
    if (it == s.end()) continue;
    w.key(k);
    w.integer(it->second);
  }
  w.end_object();
}

// ---- reading ------------------------------------------------------------------------------------

/// A request as a nlohmann::json object: the general way, whose errors are the answers. Every
/// accessor first demands that its key is a field of the request's op in the registry
/// (rbhd/io/operations.hpp): a field an op reads but does not declare, which the field check would
/// refuse in every request, is a failed invariant (std::logic_error, internal_error), not a field
/// silently never read.
class JsonRequest {
 public:
  JsonRequest(const json& r, const Operation& op) : r_(r), op_(op) {}
  bool has(const char* key) const { return r_.contains(declared(key)); }
  /// An array of constraint names (not_a_mode, unknown_constraint).
  Mode mode(const ConstraintSet& K, const char* key) const;
  /// An array of `size` numbers or strings; zeros if optional and absent (dimension_mismatch, not_a_number).
  template <class S> Vec<S> vector(const char* key, Eigen::Index size, bool optional) const;
  /// A number or a string (not_a_number); the key must be present.
  template <class S> S scalar(const char* key) const { return parse_scalar<S>(text_of(r_[declared(key)], key)); }
  /// {name: ±1} over tangential constraints; empty if absent (slip_required).
  Slip slip(const ConstraintSet& K) const;
  /// An integer in [lo, hi] (usage otherwise); the key must be present.
  int integer_in(const char* key, int lo, int hi) const;
  /// json's own conversions (a type error is a parse_error answer).
  int to_int(const char* key) const { return r_[declared(key)].get<int>(); }
  std::size_t to_size(const char* key) const { return r_[declared(key)].get<std::size_t>(); }
  bool flag(const char* key, bool otherwise) const { return r_.value(declared(key), otherwise); }
  std::string text(const char* key, const std::string& otherwise) const { return r_.value(declared(key), otherwise); }
  /// A field as it is (one that is not flat: compare's "rows"); nullptr if absent.
  const json* field(const char* key) const {
    const auto it = r_.find(declared(key));
    return it == r_.end() ? nullptr : &*it;
  }
  /// Calls f(key) for every field of the request.
  template <class F> void for_each_key(F&& f) const {
    for (const auto& item : r_.items()) f(std::string_view(item.key()));
  }

 private:
  /// `key`, if the op reads it (the registry); std::logic_error otherwise.
  const char* declared(const char* key) const;
  const json& r_;
  const Operation& op_;
};

/// A request line read by simdjson On-Demand (see the top of this file).
class FastRequest {
 public:
  FastRequest();
  ~FastRequest();
  FastRequest(const FastRequest&) = delete;
  FastRequest& operator=(const FastRequest&) = delete;
  /// Reads `line`; false unless it is a flat JSON object (then the accessors read its fields).
  bool read(const std::string& line);

  /// The op and scalar names, and the id as JSON text ("" if absent or null); NotFast if not strings.
  std::string_view op() const;
  std::string_view scalar() const;
  const std::string& id_text() const { return id_text_; }

  bool has(const char* key) const { return find(key) != nullptr; }
  Mode mode(const ConstraintSet& K, const char* key) const;
  template <class S> Vec<S> vector(const char* key, Eigen::Index size, bool optional) const;
  template <class S> S scalar(const char* key) const;
  Slip slip(const ConstraintSet& K) const;
  int integer_in(const char* key, int lo, int hi) const;
  int to_int(const char* key) const;
  std::size_t to_size(const char* key) const;
  bool flag(const char* key, bool otherwise) const;
  std::string text(const char* key, const std::string& otherwise) const;
  template <class F> void for_each_key(F&& f) const {
    for (std::size_t i = 0; i < count_; ++i) f(fields_[i].key);
  }

 private:
  struct Field {
    std::string_view key;
    enum Shape : std::uint8_t { scalar, array, object } shape = scalar;
    Scalar value;                        // shape scalar
    std::vector<Scalar> items;           // shape array, or the values of an object
    std::vector<std::string_view> keys;  // shape object
  };
  const Field* find(std::string_view key) const;
  const Scalar& scalar_field(const char* key) const;  ///< NotFast unless present and a scalar
  struct Parser;
  std::unique_ptr<Parser> parser_;
  std::vector<Field> fields_;  // the first count_ are this line's, the rest kept for their storage
  std::size_t count_ = 0;
  std::string id_text_;
};

}  // namespace rbhd::oracle
