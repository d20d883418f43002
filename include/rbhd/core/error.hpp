// rbhd — error tiers (after Drake's DRAKE_DEMAND / DRAKE_ASSERT / DRAKE_THROW_UNLESS).
//
//  RBHD_THROW_UNLESS(cond, code, message)  user input: always on, throws rbhd::Error with an
//                                          docs/protocol.md §5 error code and the offending values.
//  RBHD_DEMAND(cond)                       internal invariant: always on, cheap.
//  RBHD_ASSERT(cond)                       internal invariant that may be expensive: on in debug and
//                                          in the checked build (RBHD_CHECKED), which the tests use.
//
// Numerical outcomes (no admissible mode, several, a non-unique force) are values in results,
// never exceptions (Eigen's ComputationInfo habit).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace rbhd {

/// An error with a machine-readable code (docs/protocol.md §5: `dimension_mismatch`, `not_a_number`,
/// `state_not_in_domain`, `not_a_mode`, `singular_constraints`, `slip_required`, `model_invalid`, …).
class Error : public std::runtime_error {
 public:
  Error(std::string code, const std::string& message)
      : std::runtime_error(message), code_(std::move(code)) {}
  const std::string& code() const noexcept { return code_; }

 private:
  std::string code_;
};

namespace detail {
[[noreturn]] inline void internal_failure(const char* what, const char* file, int line) {
  std::ostringstream s;
  s << "rbhd internal invariant violated: " << what << " at " << file << ":" << line;
  throw std::logic_error(s.str());
}
}  // namespace detail

}  // namespace rbhd

#define RBHD_THROW_UNLESS(cond, code, message)          \
  do {                                                  \
    if (!(cond)) {                                      \
      std::ostringstream rbhd_msg_;                     \
      rbhd_msg_ << message;                             \
      throw ::rbhd::Error((code), rbhd_msg_.str());     \
    }                                                   \
  } while (false)

#define RBHD_DEMAND(cond) \
  do { if (!(cond)) ::rbhd::detail::internal_failure(#cond, __FILE__, __LINE__); } while (false)

#if !defined(NDEBUG) || defined(RBHD_CHECKED)
#define RBHD_ASSERT(cond) RBHD_DEMAND(cond)
#else
#define RBHD_ASSERT(cond) do { (void)sizeof(cond); } while (false)
#endif
