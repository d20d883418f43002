// The Python module `rbhd` (docs/python.md): rbhd.Model, one method per op of the registry
// (rbhd/io/operations.hpp, docs/protocol.md §4), answered in-process by Oracle::write — the request built from the
// method's arguments (python/src/request.hpp), the answer played back as Python values
// (python/src/answer.hpp), errors raised as rbhd.Error (python/src/error.hpp). No subprocess, no JSON text.
#include "answer.hpp"
#include "error.hpp"
#include "request.hpp"

#include "rbhd/io/operations.hpp"
#include "rbhd/io/oracle.hpp"

#include <pybind11/stl.h>

#include <array>
#include <chrono>
#include <map>
#include <mutex>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace rbhd::python {
namespace {

std::map<std::string, std::string> overrides(const py::dict& params) {
  std::map<std::string, std::string> o;
  for (auto [k, v] : params) o[py::str(k)] = py::str(v);  // "2", 2, Fraction(1, 3), 0.5 all as their text
  return o;
}

/// One model and its oracle. The oracle builds each scalar's model on first use, so calls are
/// serialised by a mutex (taken after the GIL is released, never while waiting for it).
class Model {
 public:
  Model(const std::string& path, const py::dict& params) : oracle_(load_model(path, overrides(params))) {}

  /// The answer to `request` as Python values; the GIL released during the op when `release`.
  py::object answer(const nlohmann::json& request, bool release) {
    Tape tape(oracle_.spec().K);
    if (release) {
      py::gil_scoped_release unlocked;
      std::lock_guard<std::mutex> lock(mutex_);
      oracle_.write(request, tape);
    } else {
      std::lock_guard<std::mutex> lock(mutex_);
      oracle_.write(request, tape);
    }
    const auto scalar = request.find("scalar");
    return tape.value(scalar != request.end() && *scalar == "rational");
  }

  /// Seconds per call of the C++ part of a method (Oracle::write into a tape), for
  /// bench/python_overhead.py: what a method costs beyond it is the Python overhead.
  double time_core(const nlohmann::json& request, int repeats) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < repeats; ++k) {
      Tape tape(oracle_.spec().K);
      oracle_.write(request, tape);
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
  }

  const ModelSpec& spec() const { return oracle_.spec(); }

 private:
  Oracle oracle_;
  std::mutex mutex_;
};

py::list constraint_names(const ModelSpec& s) {
  py::list l;
  for (std::size_t k = 0; k < s.K.size(); ++k) l.append(s.K[k].name);
  return l;
}

/// The docstring of an op's method, from its registry entry: what it answers, its answer's main
/// fields, and every field it reads with its type and meaning.
std::string docstring(const Operation& op) {
  std::string d = std::string(op.summary) + "\n\nReturns " + std::string(op.answer) + ".\n";
  if (!op.positional.empty()) {
    d += "\nPositional:";
    for (const Positional& p : op.positional) {
      d += " " + std::string(p.name);
      if (op.op == Op::compare) d += " (a CSV path: the field csv; a list of rows: the field rows)";
      else if (p.name != p.field) d += " (the field " + std::string(p.field) + ")";
      d += &p == &op.positional.back() ? "." : ",";
    }
    d += "\n";
  }
  d += "\nFields (keywords, but for the positional ones; docs/protocol.md §4):\n";
  for (const Field& f : op.fields) d += "  " + std::string(f.name) + " (" + std::string(type_name(f.type)) + "): " + std::string(f.help) + "\n";
  for (const Field& f : envelope_fields())
    if (f.name != "op" && f.name != "id")  // not keywords: the method is the op, its return value the answer
      d += "  " + std::string(f.name) + " (" + std::string(type_name(f.type)) + "): " + std::string(f.help) + "\n";
  return d;
}

/// A method's call: its positional arguments `args` (the registry's, in order) and its keywords.
py::object call(Model& s, const Operation& op, std::span<const py::handle> args, const py::kwargs& o) {
  std::vector<std::pair<std::string_view, py::handle>> fields;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view field = op.positional[i].field;
    if (op.op == Op::compare && !py::isinstance<py::str>(args[i])) field = "rows";  // a path is "csv", a list of rows "rows"
    fields.emplace_back(field, args[i]);
  }
  py::object a = s.answer(request(op.name, fields, o), op.long_running);
  if (op.op == Op::simulate) {
    auto d = a.cast<py::dict>();
    if (d.contains("trajectory")) d["trajectory"] = trajectory_columns(d["trajectory"].cast<py::list>());
    return d;
  }
  return a;
}

/// The method of `op`, with one positional argument per index I.
template <std::size_t... I> void def_op(py::class_<Model>& model, const Operation& op, std::index_sequence<I...>) {
  const std::string name(op.name), doc = docstring(op);
  const Operation* p = &op;  // the registry's entries live as long as the program
  model.def(
      name.c_str(),
      [p](Model& s, decltype((void)I, py::handle())... args, const py::kwargs& o) {
        const std::array<py::handle, sizeof...(I)> given{args...};
        return call(s, *p, given, o);
      },
      py::arg(std::string(op.positional[I].name).c_str())..., doc.c_str());
}

/// rbhd.operations(): the registry, as Python values.
py::list operations_list() {
  py::list ops;
  for (const Operation& op : operations()) {
    py::list positional, fields;
    for (const Positional& p : op.positional) positional.append(py::dict("name"_a = p.name, "field"_a = p.field));
    for (const Field& f : op.fields) fields.append(py::dict("name"_a = f.name, "type"_a = type_name(f.type), "help"_a = f.help));
    ops.append(py::dict("name"_a = op.name, "summary"_a = op.summary, "example"_a = op.example, "answer"_a = op.answer,
                        "set_valued"_a = op.set_valued, "positional"_a = positional, "fields"_a = fields));
  }
  return ops;
}

}  // namespace
}  // namespace rbhd::python

PYBIND11_MODULE(rbhd, m) {
  using rbhd::python::Model;
  using rbhd::python::request;
  m.doc() = "rbhd: rigid-body hybrid dynamics with plastic impact. rbhd.Model(path, params={...}) has one "
            "method per op of the JSON-lines protocol; keywords are its request fields, return values its "
            "answers (docs/python.md).";
  rbhd::python::add_error_type(m);
  m.def("operations", &rbhd::python::operations_list,
        "The ops of the protocol (the registry, docs/architecture.md §4): each {name, summary, example, answer, "
        "set_valued, positional: [{name, field}], fields: [{name, type, help}]}, in the order of `rbhd --help`.");

  py::class_<Model> model(m, "Model", "A model file (docs/model-format.md), with `params` overriding its parameters.");
  model.def(py::init<const std::string&, const py::dict&>(), "path"_a, "params"_a = py::dict())
      .def_property_readonly("name", [](const Model& s) { return s.spec().name; })
      .def_property_readonly("coordinates", [](const Model& s) { return s.spec().coordinates; })
      .def_property_readonly("inputs", [](const Model& s) { return s.spec().inputs; })
      .def_property_readonly("constraints", [](const Model& s) { return rbhd::python::constraint_names(s.spec()); })
      .def_property_readonly("polyhedral", [](const Model& s) { return s.spec().polyhedral(); })
      .def("__repr__", [](const Model& s) { return "rbhd.Model('" + s.spec().source + "')"; })
      .def("_time_core",
           [](Model& s, const char* op, int repeats, const py::kwargs& o) { return s.time_core(request(op, {}, o), repeats); },
           "op"_a, "repeats"_a, "Seconds per call of the C++ part of an op (bench/python_overhead.py).");
  // One method per op of the registry (rbhd/io/operations.hpp), its positional arguments the registry's.
  for (const rbhd::Operation& op : rbhd::operations()) {
    switch (op.positional.size()) {
      case 0: rbhd::python::def_op(model, op, std::make_index_sequence<0>()); break;
      case 1: rbhd::python::def_op(model, op, std::make_index_sequence<1>()); break;
      case 2: rbhd::python::def_op(model, op, std::make_index_sequence<2>()); break;
      case 3: rbhd::python::def_op(model, op, std::make_index_sequence<3>()); break;
      case 4: rbhd::python::def_op(model, op, std::make_index_sequence<4>()); break;
      default: throw std::logic_error("rbhd: an op with more than four positional arguments needs a case here");
    }
  }
}
