// The command line's text (src/cli/text.cpp, src/cli/compare_text.cpp): modes as people write them,
// and the answers printed for people in the chapter's notation (docs/protocol.md §3).
#pragma once

#include "rbhd/core/constraints.hpp"
#include "rbhd/core/error.hpp"
#include "rbhd/io/operations.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace rbhd::cli {

/// The comma-separated items of s.
std::vector<std::string> split(const std::string& s);

/// A mode as people write it: names comma-separated, optionally in braces ("BL,BLt", "{BL,BLt}"),
/// "{}" for the empty mode; in the chapter's notation (every name one character, none "0") also
/// concatenated ("12") and "0" for the empty mode. The constraint names, or a usage error naming `option`.
nlohmann::json mode_names(const ConstraintSet& K, const std::string& option, std::string s);

/// A number of an answer for people: a string as it is (exact digits, "p/q"), a JSON number as the
/// JSON line writes it; a negative zero (−0.0 in double: e.g. −A_k qd with A_k qd = 0) is written 0.
std::string number_text(const nlohmann::json& x);

/// The exit code of an error code (docs/protocol.md §6): 3 for internal_error (a failed internal
/// invariant: a bug, not an answer), 1 for an error that means the query could not be answered
/// (is_query_error), 2 for a usage or model error.
int error_exit_code(const std::string& code);

/// The exit code of `op`'s answer `a` (docs/protocol.md §6): that of its error, if it is one; else 1
/// for a simulate run that stopped on a failure (step_failure, instantaneous_cycle) and a compare
/// whose verdict is not `agrees`, 2 for check of an invalid model, 0 otherwise.
int exit_code(Op op, const nlohmann::json& a);

/// The answer of `op` for people, in the chapter's notation.
void print_text(Op op, const nlohmann::json& a, const ConstraintSet& K, bool polyhedral);
/// `rbhd figure`'s answer for people (a command of the command line, not an op).
void print_figure(const nlohmann::json& a, const ConstraintSet& K);

}  // namespace rbhd::cli

namespace rbhd {
/// `rbhd compare`'s report (src/cli/compare_text.cpp).
void print_compare(std::ostream& o, const nlohmann::json& answer, const ConstraintSet& K);
/// The explanation of an answer asked with --explain or --why (src/cli/explain_text.cpp).
void print_explanation(std::ostream& o, Op op, const nlohmann::json& answer, const ConstraintSet& K);
}  // namespace rbhd
