// Python values → a request object (python/src/request.hpp). Exact types are tested first, so the
// common values (float, int, str, list) cost no isinstance against an abstract class.
#include "request.hpp"

#include "rbhd/core/error.hpp"

#include <cmath>
#include <string>

namespace rbhd::python {

namespace py = pybind11;
using json = nlohmann::json;

namespace {

/// The classes a value is tested against after the exact types: imported once, kept for the process.
struct Classes {
  py::object fraction = py::module_::import("fractions").attr("Fraction");
  py::object decimal = py::module_::import("decimal").attr("Decimal");
  py::object integral = py::module_::import("numbers").attr("Integral");
  py::object real = py::module_::import("numbers").attr("Real");
};
const Classes& classes() {
  static const Classes* c = new Classes;  // never destroyed: outlives the interpreter's finalisation
  return *c;
}

std::string type_name(py::handle v) { return py::str(py::type::handle_of(v).attr("__name__")); }

json from_integer(py::handle v) {
  int overflow = 0;
  const long long i = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
  if (overflow == 0) return json(static_cast<std::int64_t>(i));
  return json(std::string(py::str(v)));  // exact: the scalars read decimal integers of any length
}

json from_float(double x, std::string_view field) {
  RBHD_THROW_UNLESS(std::isfinite(x), "not_a_number", field << ": " << x << " is not a finite number");
  return json(x);
}

/// A list, its items named by index in messages: rows[3][6].
json from_sequence(py::handle v, std::string_view field) {
  json a = json::array();
  std::size_t i = 0;
  for (py::handle item : v) a.push_back(to_json(item, std::string(field) + "[" + std::to_string(i++) + "]"));
  return a;
}

}  // namespace

json to_json(py::handle v, std::string_view field) {
  PyObject* p = v.ptr();
  if (PyFloat_Check(p)) return from_float(PyFloat_AS_DOUBLE(p), field);  // numpy.float64 too
  if (PyBool_Check(p)) return json(p == Py_True);
  if (PyLong_Check(p)) return from_integer(v);
  if (PyUnicode_Check(p)) return json(std::string(py::str(v)));
  if (PyList_Check(p) || PyTuple_Check(p)) return from_sequence(v, field);
  if (p == Py_None) return json(nullptr);
  if (PyDict_Check(p)) {
    json o = json::object();
    for (auto [k, x] : py::reinterpret_borrow<py::dict>(v)) {
      RBHD_THROW_UNLESS(PyUnicode_Check(k.ptr()), "parse_error", field << ": a key is a " << type_name(k) << ", not a str");
      o[std::string(py::str(k))] = to_json(x, field);
    }
    return o;
  }
  const Classes& c = classes();
  if (py::isinstance(v, c.fraction) || py::isinstance(v, c.decimal)) return json(std::string(py::str(v)));
  if (py::hasattr(v, "tolist") && py::hasattr(v, "shape")) return to_json(v.attr("tolist")(), field);  // numpy
  if (py::isinstance(v, c.integral)) return from_integer(py::int_(py::reinterpret_borrow<py::object>(v)));
  if (py::isinstance(v, c.real)) return from_float(py::float_(py::reinterpret_borrow<py::object>(v)), field);
  throw Error("parse_error", std::string(field) + ": a " + type_name(v) +
                                 " is not a request value (numbers, str, Fraction, lists, dicts)");
}

json request(std::string_view op, std::span<const std::pair<std::string_view, py::handle>> fields, const py::kwargs& options) {
  json r = json::object();
  r["op"] = op;
  for (const auto& [name, v] : fields) r[std::string(name)] = to_json(v, name);
  for (auto [k, v] : options) {
    const std::string name = py::str(k);
    RBHD_THROW_UNLESS(name != "op" && name != "id", "usage",
                      op << ": \"" << name << "\" is not a keyword (the method is the op, its return value the answer)");
    r[name] = to_json(v, name);
  }
  return r;
}

}  // namespace rbhd::python
