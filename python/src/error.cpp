// rbhd.Error and the translation of rbhd::Error into it (python/src/error.hpp).
#include "error.hpp"

#include "rbhd/core/error.hpp"

namespace rbhd::python {

namespace py = pybind11;

namespace {

PyObject* error_type = nullptr;  // rbhd.Error; the module holds a reference, and so does this pointer

/// Sets the Python error rbhd.Error(message) with .code and .message.
void set_error(const std::string& code, const char* message) {
  py::object e = py::reinterpret_borrow<py::object>(error_type)(py::str(message));
  e.attr("code") = py::str(code);
  e.attr("message") = py::str(message);
  PyErr_SetObject(error_type, e.ptr());
}

}  // namespace

void add_error_type(py::module_& m) {
  error_type = PyErr_NewExceptionWithDoc(
      "rbhd.Error",
      "An op could not be answered: .code is the JSON-lines error code (parse_error, usage, "
      "dimension_mismatch, not_a_number, state_not_in_domain, ...), .message (and str(e)) the message.",
      PyExc_ValueError, nullptr);
  if (error_type == nullptr) throw py::error_already_set();
  m.attr("Error") = py::reinterpret_borrow<py::object>(error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rbhd::Error& e) {
      set_error(e.code(), e.what());
    } catch (const std::logic_error& e) {  // a failed internal invariant outside an op (RBHD_DEMAND)
      set_error("internal_error", e.what());
    }
  });
}

}  // namespace rbhd::python
