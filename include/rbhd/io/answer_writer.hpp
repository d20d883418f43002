// rbhd — the receiver of one oracle answer (docs/protocol.md §4), value by value in the order the
// ops write it: the general way out of the oracle (Oracle::write). Oracle::answer builds a
// nlohmann::json from it; the Python module (python/) builds Python objects. The keys of an object
// arrive in increasing byte order; numbers arrive as numbers of the request's scalar, so a receiver
// never has to guess which strings are numbers (constraint names such as "1" are strings).
#pragma once

#include "rbhd/core/constraints.hpp"
#include "rbhd/core/scalar.hpp"

#include <cstdint>
#include <string_view>
#include <type_traits>

namespace rbhd {

class AnswerWriter {
 public:
  explicit AnswerWriter(const ConstraintSet& K) : K_(K) {}
  virtual ~AnswerWriter() = default;
  AnswerWriter(const AnswerWriter&) = delete;
  AnswerWriter& operator=(const AnswerWriter&) = delete;

  virtual void begin_object() = 0;
  virtual void end_object() = 0;
  virtual void begin_array() = 0;
  virtual void end_array() = 0;
  virtual void key(std::string_view k) = 0;
  virtual void string(std::string_view s) = 0;
  virtual void boolean(bool b) = 0;
  virtual void null() = 0;
  virtual void integer(std::int64_t i) = 0;
  virtual void unsigned_integer(std::uint64_t u) = 0;
  /// A number in double.
  virtual void real(double x) = 0;
  /// A number in mp50, mp100 or rational, as to_string writes it ("1/3", all digits of an mp value).
  virtual void digits(std::string_view text) = 0;

  void key(std::size_t constraint) { key(std::string_view(K_[constraint].name)); }  ///< a constraint's name as a key
  void constraint(std::size_t k) { string(K_[k].name); }                            ///< a constraint's name as a value
  template <class S> void number(const S& x) {
    if constexpr (std::is_same_v<S, double>) real(x);
    else digits(to_string(x));
  }

 private:
  const ConstraintSet& K_;
};

}  // namespace rbhd
