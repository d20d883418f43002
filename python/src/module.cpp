// The Python module `rbhd` (docs/python.md): rbhd.Model, one method per op of the JSON-lines
// protocol (docs/protocol.md §4), answered in-process by Oracle::write — the request built from the
// method's arguments (python/src/request.hpp), the answer played back as Python values
// (python/src/answer.hpp), errors raised as rbhd.Error (python/src/error.hpp). No subprocess, no JSON text.
#include "answer.hpp"
#include "error.hpp"
#include "request.hpp"

#include "rbhd/io/oracle.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <map>
#include <mutex>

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

}  // namespace
}  // namespace rbhd::python

PYBIND11_MODULE(rbhd, m) {
  using rbhd::python::Model;
  using rbhd::python::request;
  m.doc() = "rbhd: rigid-body hybrid dynamics with plastic impact. rbhd.Model(path, params={...}) has one "
            "method per op of the JSON-lines protocol; keywords are its request fields, return values its "
            "answers (docs/python.md).";
  rbhd::python::add_error_type(m);

  py::class_<Model>(m, "Model", "A model file (docs/model-format.md), with `params` overriding its parameters.")
      .def(py::init<const std::string&, const py::dict&>(), "path"_a, "params"_a = py::dict())
      .def_property_readonly("name", [](const Model& s) { return s.spec().name; })
      .def_property_readonly("coordinates", [](const Model& s) { return s.spec().coordinates; })
      .def_property_readonly("inputs", [](const Model& s) { return s.spec().inputs; })
      .def_property_readonly("constraints", [](const Model& s) { return rbhd::python::constraint_names(s.spec()); })
      .def_property_readonly("polyhedral", [](const Model& s) { return s.spec().polyhedral(); })
      .def("__repr__", [](const Model& s) { return "rbhd.Model('" + s.spec().source + "')"; })
      .def("check", [](Model& s, const py::kwargs& o) { return s.answer(request("check", {}, o), false); },
           "{valid, polyhedral, problems}")
      .def("modes", [](Model& s, const py::kwargs& o) { return s.answer(request("modes", {}, o), true); },
           "The modes 𝒥 (1): {modes, excluded, count, exact}; keywords scalar, explain (each exclusion's Farkas sentence).")
      .def("transitions", [](Model& s, const py::kwargs& o) { return s.answer(request("transitions", {}, o), false); },
           "The transitions Γ (2): {transitions, count, exact}.")
      .def("achievable", [](Model& s, const py::kwargs& o) { return s.answer(request("achievable", {}, o), true); },
           "The achievable transitions Γ̃: {achievable, count, exact}; keywords u, t, scalar, why (not_achievable: each "
           "other pair of Γ with its reason and Farkas certificate).")
      .def("domain",
           [](Model& s, py::handle mode, py::handle q, py::handle qd, const py::kwargs& o) {
             return s.answer(request("domain", {{"mode", mode}, {"q", q}, {"qd", qd}}, o), false);
           },
           "mode"_a, "q"_a, "qd"_a, "Whether (q, qd) ∈ D_mode (3): {in_domain, violations}; keyword explain (every condition).")
      .def("flow",
           [](Model& s, py::handle mode, py::handle q, py::handle qd, const py::kwargs& o) {
             return s.answer(request("flow", {{"mode", mode}, {"q", q}, {"qd", qd}}, o), false);
           },
           "mode"_a, "q"_a, "qd"_a, "The flow F_mode (4): {qdd, lambda, U, slip, ...}; keywords u, t, slip, scalar.")
      .def("reset",
           [](Model& s, py::handle frm, py::handle to, py::handle q, py::handle qd, const py::kwargs& o) {
             return s.answer(request("reset", {{"from", frm}, {"to", to}, {"q", q}, {"qd", qd}}, o), false);
           },
           "frm"_a, "to"_a, "q"_a, "qd"_a,
           "The reset R_from,to (9): {q, qd, impulse, slip, ...}; keywords slip, scalar, explain (preconditions, "
           "in_guard, warning; with u, t).")
      .def("guard",
           [](Model& s, py::handle mode, py::handle q, py::handle qd, const py::kwargs& o) {
             return s.answer(request("guard", {{"mode", mode}, {"q", q}, {"qd", qd}}, o), false);
           },
           "mode"_a, "q"_a, "qd"_a,
           "The guard (5)-(8) at (q, qd): {case, admissible, stays, next, outlet, ...}; keywords u, t, "
           "max_trend_order, scalar, explain (why_case, why_scope, and every candidate of the scope with its "
           "conditions: docs/protocol.md §4.12).")
      .def("simulate",
           [](Model& s, py::handle mode, py::handle q, py::handle qd, const py::kwargs& o) {
             auto a = s.answer(request("simulate", {{"mode", mode}, {"q", q}, {"qd", qd}}, o), true).cast<py::dict>();
             if (a.contains("trajectory")) a["trajectory"] = rbhd::python::trajectory_columns(a["trajectory"].cast<py::list>());
             return a;
           },
           "mode"_a, "q"_a, "qd"_a,
           "The execution from (mode, q, qd): {events, arcs, status, message, final, stats, ...}; keywords "
           "until (required), u, t, tol, max_step, output_step, samples, max_events, drift, zeno, zeno_width, refine, "
           "trajectory, scalar.")
      .def("compare",
           [](Model& s, py::handle candidate, const py::kwargs& o) {
             // A path is the request's "csv"; anything else (a list of rows) its "rows".
             if (py::isinstance<py::str>(candidate)) return s.answer(request("compare", {{"csv", candidate}}, o), true);
             return s.answer(request("compare", {{"rows", candidate}}, o), true);
           },
           "candidate"_a,
           "Another simulator's trajectory (a CSV path, or rows [t, q..., qd...]) against rbhd's execution: "
           "{verdict, events, extra_events, max_state_error, max_penetration, energy, reset_violations, "
           "force_violations, ...}; keywords mode, u, columns, gap_tol, vel_tol, tol, trajectory.")
      .def("_time_core",
           [](Model& s, const char* op, int repeats, const py::kwargs& o) {
             return s.time_core(request(op, {}, o), repeats);
           },
           "op"_a, "repeats"_a, "Seconds per call of the C++ part of an op (bench/python_overhead.py).");
}
