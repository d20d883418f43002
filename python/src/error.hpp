// rbhd.Error (docs/python.md §4): a ValueError whose .code is the JSON-lines error code
// (docs/protocol.md §5) and whose message is the JSON-lines message.
#pragma once

#include <pybind11/pybind11.h>

namespace rbhd::python {

/// Adds rbhd.Error to the module and translates every rbhd::Error thrown by a binding into it.
void add_error_type(pybind11::module_& m);

}  // namespace rbhd::python
