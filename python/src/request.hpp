// Python values → the request object of an op (docs/python.md §2): every keyword is the JSON-lines
// field of the same name (docs/protocol.md §4), every value what that field would carry.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <span>
#include <string_view>
#include <utility>

namespace rbhd::python {

/// A value as a JSON-lines field carries it: None → null, bool, int (beyond 64 bits: its decimal
/// text, exact), float (finite), fractions.Fraction and decimal.Decimal → their exact text ("1/3"),
/// str, lists, tuples and numpy arrays → arrays, dicts with str keys → objects; numpy's scalars as
/// Python's. Anything else is rbhd.Error parse_error, a nan or an infinity not_a_number, naming `field`.
nlohmann::json to_json(pybind11::handle v, std::string_view field);

/// The request {"op": op, fields…, options…}: the method's positional fields, then its keywords.
/// "op" and "id" are not keywords (usage): the method is the op, and the answer is the return value.
nlohmann::json request(std::string_view op, std::span<const std::pair<std::string_view, pybind11::handle>> fields,
                       const pybind11::kwargs& options);

}  // namespace rbhd::python
