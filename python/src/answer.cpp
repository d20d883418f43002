// The tape played back into Python values, and simulate's trajectory as columns (python/src/answer.hpp).
#include "answer.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <unordered_map>

namespace rbhd::python {

namespace py = pybind11;

namespace {

py::object fraction(std::string_view text) {  // "p/q" or "p": Fraction(p, q) of the two ints
  static const py::object* Fraction = new py::object(py::module_::import("fractions").attr("Fraction"));
  const std::size_t slash = text.find('/');
  const auto integer = [](std::string_view s) {
    return py::reinterpret_steal<py::object>(PyLong_FromString(std::string(s).c_str(), nullptr, 10));
  };
  if (slash == std::string_view::npos) return (*Fraction)(integer(text));
  return (*Fraction)(integer(text.substr(0, slash)), integer(text.substr(slash + 1)));
}

/// The str of a key, made once per distinct key and kept (the protocol's field names and the
/// models' constraint names: few), so a dict insertion reuses its hash.
py::handle key_str(const std::string& k) {
  static auto* made = new std::unordered_map<std::string, PyObject*>;  // never freed, as the keys
  const auto it = made->find(k);
  if (it != made->end()) return it->second;
  PyObject* s = PyUnicode_FromStringAndSize(k.data(), static_cast<Py_ssize_t>(k.size()));
  if (s == nullptr) throw py::error_already_set();
  PyUnicode_InternInPlace(&s);
  return made->emplace(k, s).first->second;
}

}  // namespace

bool Tape::rational() const {
  int depth = 0;
  for (std::size_t k = 0; k + 1 < tokens_.size(); ++k) {
    const Kind kind = tokens_[k].kind;
    if (kind == Kind::begin_object || kind == Kind::begin_array) ++depth;
    else if (kind == Kind::end) --depth;
    else if (depth == 1 && kind == Kind::key && tokens_[k].text == "scalar")
      return tokens_[k + 1].kind == Kind::string && tokens_[k + 1].text == "rational";
  }
  return false;
}

py::object Tape::value(bool rational_asked) const {
  std::size_t at = 0;
  return value(at, rational_asked || rational());
}

py::object Tape::value(std::size_t& at, bool rational) const {
  const Token& t = tokens_[at++];
  switch (t.kind) {
    case Kind::begin_object: {
      py::dict d;
      while (tokens_[at].kind != Kind::end) {
        const py::handle k = key_str(tokens_[at++].text);
        if (PyDict_SetItem(d.ptr(), k.ptr(), value(at, rational).ptr()) != 0) throw py::error_already_set();
      }
      ++at;
      return py::object(std::move(d));
    }
    case Kind::begin_array: {
      py::list l;
      while (tokens_[at].kind != Kind::end) l.append(value(at, rational));
      ++at;
      return py::object(std::move(l));
    }
    case Kind::string: return py::str(t.text);
    case Kind::boolean: return py::bool_(t.i != 0);
    case Kind::integer: return py::int_(t.i);
    case Kind::unsigned_integer: return py::int_(t.u);
    case Kind::real: return std::isfinite(t.x) ? py::object(py::float_(t.x)) : py::none();  // JSON: null
    case Kind::digits: return rational ? fraction(t.text) : py::object(py::str(t.text));
    case Kind::null: return py::none();
    case Kind::end:
    case Kind::key: break;
  }
  throw std::logic_error("rbhd: a malformed answer tape");  // the ops write well-formed answers
}

py::dict trajectory_columns(const py::list& points) {
  py::list t, j, q, qd, gaps, mode, lambda;
  bool floats = true;
  for (py::handle p : points) {
    t.append(p["t"]), j.append(p["j"]), q.append(p["q"]), qd.append(p["qd"]), gaps.append(p["gaps"]);
    mode.append(p["mode"]), lambda.append(p["lambda"]);
    floats = floats && PyFloat_Check(p["t"].ptr());
  }
  const py::module_ np = py::module_::import("numpy");
  const py::object dtype = floats ? np.attr("float64") : py::object(py::str("object"));
  const auto array = [&](const py::list& l) { return np.attr("array")(l, py::arg("dtype") = dtype); };
  py::dict c;
  c["t"] = array(t), c["q"] = array(q), c["qd"] = array(qd), c["gaps"] = array(gaps);
  c["j"] = np.attr("array")(j, py::arg("dtype") = np.attr("int64"));
  c["mode"] = mode, c["lambda"] = lambda;
  return c;
}

}  // namespace rbhd::python
