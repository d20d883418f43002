// An answer → Python values (docs/python.md §3). The op writes its answer to a Tape without the GIL
// (rbhd/io/answer_writer.hpp); the tape is then played back, with the GIL, into the object the
// JSON-lines answer would be: dicts, lists, str, bool, int, None, and numbers as `float` in double,
// `fractions.Fraction` in rational and `str` (all the digits) in mp50 and mp100.
#pragma once

#include "rbhd/io/answer_writer.hpp"

#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rbhd::python {

class Tape final : public AnswerWriter {
 public:
  explicit Tape(const ConstraintSet& K) : AnswerWriter(K) {}

  using AnswerWriter::key;
  void begin_object() override { push(Kind::begin_object); }
  void end_object() override { push(Kind::end); }
  void begin_array() override { push(Kind::begin_array); }
  void end_array() override { push(Kind::end); }
  void key(std::string_view k) override { push(Kind::key).text = k; }
  void string(std::string_view s) override { push(Kind::string).text = s; }
  void boolean(bool b) override { push(Kind::boolean).i = b; }
  void null() override { push(Kind::null); }
  void integer(std::int64_t i) override { push(Kind::integer).i = i; }
  void unsigned_integer(std::uint64_t u) override { push(Kind::unsigned_integer).u = u; }
  void real(double x) override { push(Kind::real).x = x; }
  void digits(std::string_view text) override { push(Kind::digits).text = text; }

  /// The answer as Python values (needs the GIL): the digits are Fractions when rational was asked
  /// for or the answer says `"scalar": "rational"` (chosen by `auto`), else str.
  pybind11::object value(bool rational_asked) const;

 private:
  enum class Kind : std::uint8_t { begin_object, begin_array, end, key, string, boolean, null, integer, unsigned_integer, real, digits };
  struct Token {
    explicit Token(Kind k) : kind(k) {}
    Kind kind;
    std::int64_t i = 0;
    std::uint64_t u = 0;
    double x = 0;
    std::string text;
  };
  Token& push(Kind k) { return tokens_.emplace_back(k); }
  pybind11::object value(std::size_t& at, bool rational) const;
  bool rational() const;  // the answer's own top-level "scalar" field is "rational"
  std::vector<Token> tokens_;
};

/// simulate's "trajectory" (a list of points {t, j, mode, q, qd, lambda, gaps}) as columns: t, j, q,
/// qd and gaps numpy arrays (float64 in double, of objects otherwise), mode and lambda lists.
pybind11::dict trajectory_columns(const pybind11::list& points);

}  // namespace rbhd::python
