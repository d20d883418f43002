// Reading a model file: the top level (docs/model-format.md §1–§7, §10, §11), the polyhedral test (§12).
#include "model_reader.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace rbhd {

using model_file_detail::depends_on_any;
using model_file_detail::json;

std::vector<std::string> ModelSpec::names() const {
  std::vector<std::string> r = coordinates;
  for (const auto& c : coordinates) r.push_back(c + "_dot");
  r.insert(r.end(), inputs.begin(), inputs.end());
  r.insert(r.end(), parameter_names.begin(), parameter_names.end());
  r.push_back("t");
  return r;
}

std::vector<bool> ModelSpec::coordinate_flags() const {
  std::vector<bool> f(names().size(), false);
  for (std::size_t i = 0; i < coordinates.size(); ++i) f[i] = true;
  return f;
}

namespace model_file_detail {

Expression Reader::configuration(const json& j, const std::string& field) const {
  Expression e = expression(j, field);
  const auto n = static_cast<std::size_t>(spec_.n());
  if (depends_on_any(e, flags(spec_, n, n + spec_.inputs.size())) || e.depends_on(names_.size() - 1))
    fail("model_invalid", field, "may depend only on the coordinates and parameters");
  return e;
}

Expression Reader::constant(const json& j, const std::string& field) const {
  Expression e = expression(j, field);
  if (depends_on_any(e, flags(spec_, 0, names_.size() - spec_.parameter_names.size() - 1)) || e.depends_on(names_.size() - 1))
    fail("model_invalid", field, "may depend only on parameters");
  return e;
}

std::vector<Expression> Reader::point(const json& j, const std::string& field, std::size_t count) const {
  const bool ok = j.is_array() && (count ? j.size() == count : j.size() == 2 || j.size() == 3);
  if (!ok)
    fail("dimension_mismatch", field, count ? "must have " + std::to_string(count) + " entries" : "must have 2 or 3 entries (a point in the plane or in space)");
  std::vector<Expression> r;
  for (std::size_t i = 0; i < j.size(); ++i) r.push_back(configuration(j[i], field + "[" + std::to_string(i) + "]"));
  return r;
}

void Reader::number(const std::string& text, const std::string& field) const {
  try {
    (void)parse_scalar<rational>(text);
    RBHD_THROW_UNLESS(std::isfinite(parse_scalar<double>(text)), "not_a_number", text << " is beyond the range of double (|x| < 1.8e308)");
  } catch (const Error& e) {
    fail("not_a_number", field, e.what());
  }
}

namespace {

/// Why the value of `e` at `values` is out of range in S, or "": NaN or ±∞, an exact division by
/// zero, or (when `nonnegative`) a value < 0. A function rational cannot evaluate (not_exact, §3)
/// is no failure: such a model is evaluated in a floating scalar, where it is checked.
template <class S> std::string range_failure(const Expression& e, const std::vector<S>& values, bool nonnegative) {
  S v;
  try {
    v = e.evaluate<S>(values);
  } catch (const Error& err) {
    if (err.code() == "not_exact") return "";
    return std::string("is not a number in ") + ScalarTraits<S>::name + " (" + (err.code() == "not_a_number" ? "division by zero" : err.what()) + ")";
  }
  if (is_not_finite(v)) return "= " + to_string<S>(v) + " in " + ScalarTraits<S>::name + ", not a finite number";
  if (nonnegative && v < S(0)) return "= " + to_string<S>(v) + " < 0";
  return "";
}

}  // namespace

void Reader::range(const Expression& e, const std::string& field, const std::string& what, bool nonnegative) {
  std::string why = range_failure<double>(e, constants<double>(), nonnegative);
  if (why.empty()) why = range_failure<mp50>(e, constants<mp50>(), nonnegative);
  if (why.empty()) why = range_failure<mp100>(e, constants<mp100>(), nonnegative);
  if (why.empty()) why = range_failure<rational>(e, constants<rational>(), nonnegative);
  if (why.empty()) return;
  // The --param overrides it reads come first: that is where the value was given.
  std::string given;
  const std::size_t first = names_.size() - 1 - spec_.parameter_names.size();
  for (std::size_t i = 0; i < spec_.parameter_names.size(); ++i)
    if (e.depends_on(first + i) && overrides_.count(spec_.parameter_names[i]))
      given += "--param " + spec_.parameter_names[i] + "=" + overrides_.at(spec_.parameter_names[i]) + ": ";
  out_of_range_.push_back(given + field + ": " + what + " " + why);
}

std::vector<std::string> Reader::name_list(const json& root, const char* key, bool required) const {
  std::vector<std::string> r;
  if (!root.contains(key)) {
    if (required) fail("model_invalid", key, "is required");
    return r;
  }
  const json& a = root.at(key);
  if (!a.is_array()) fail("model_invalid", key, "must be an array of names");
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string field = std::string(key) + "[" + std::to_string(i) + "]";
    if (!a[i].is_string() || a[i].get<std::string>().empty()) fail("model_invalid", field, "must be a non-empty name");
    r.push_back(a[i].get<std::string>());
  }
  return r;
}

void Reader::read(const json& root, const std::map<std::string, std::string>& overrides) {
  if (!root.is_object()) fail("model_invalid", "(top level)", "a model file is a JSON object");
  static const std::set<std::string> known = {"name", "description", "comment", "coordinates", "parameters",
                                              "inputs", "mass_matrix", "potential", "forces", "constraints",
                                              "sliding_friction", "configuration_box", "drawing"};
  for (const auto& [key, value] : root.items())
    if (!known.count(key)) fail("model_invalid", key, "unknown field");
  for (const char* key : {"name", "description"})
    if (root.contains(key) && !root[key].is_string()) fail("model_invalid", key, "must be a string");
  spec_.source = source_;
  spec_.name = root.value("name", "");
  spec_.description = root.value("description", "");
  spec_.coordinates = name_list(root, "coordinates", true);
  if (spec_.coordinates.empty()) fail("model_invalid", "coordinates", "needs at least one coordinate");
  spec_.inputs = name_list(root, "inputs", false);
  if (root.contains("parameters")) {
    if (!root["parameters"].is_object()) fail("model_invalid", "parameters", "must be an object name → value");
    for (const auto& [key, value] : root["parameters"].items()) {
      spec_.parameter_names.push_back(key);
      spec_.parameter_values.push_back(text(value, "parameters." + key));
    }
  }
  overrides_ = overrides;
  for (const auto& [key, value] : overrides) {
    auto it = std::find(spec_.parameter_names.begin(), spec_.parameter_names.end(), key);
    if (it == spec_.parameter_names.end()) fail("unknown_name", "--param " + key, "the model has no such parameter");
    spec_.parameter_values[static_cast<std::size_t>(it - spec_.parameter_names.begin())] = value;
  }
  for (std::size_t i = 0; i < spec_.parameter_values.size(); ++i) {
    const std::string& name = spec_.parameter_names[i];
    number(spec_.parameter_values[i], (overrides.count(name) ? "--param " + name + "=" + spec_.parameter_values[i] + ": " : "") + "parameters." + name);
  }
  names_ = spec_.names();
  std::set<std::string> seen;
  for (const auto& n : names_) {
    if (n == "t" && &n != &names_.back()) fail("model_invalid", "names", "'t' is reserved for time");
    if (n == "pi") fail("model_invalid", "names", "'pi' is reserved");
    if (!seen.insert(n).second) fail("model_invalid", "names", "the name '" + n + "' is used twice");
  }
  const auto n = static_cast<std::size_t>(spec_.n());
  // Mass matrix.
  if (!root.contains("mass_matrix")) fail("model_invalid", "mass_matrix", "is required");
  const json& M = root["mass_matrix"];
  if (!M.is_array() || M.size() != n) fail("dimension_mismatch", "mass_matrix", "must have " + std::to_string(n) + " rows");
  for (std::size_t i = 0; i < n; ++i) {
    if (!M[i].is_array() || M[i].size() != n)
      fail("dimension_mismatch", "mass_matrix[" + std::to_string(i) + "]", "must have " + std::to_string(n) + " entries");
    spec_.mass.emplace_back();
    for (std::size_t j = 0; j < n; ++j) {
      const std::string field = "mass_matrix[" + std::to_string(i) + "][" + std::to_string(j) + "]";
      spec_.mass.back().push_back(configuration(M[i][j], field));
    }
  }
  spec_.potential = configuration(root.value("potential", json("0")), "potential");
  if (root.contains("forces")) {
    const json& F = root["forces"];
    if (!F.is_array() || F.size() != n) fail("dimension_mismatch", "forces", "must have " + std::to_string(n) + " entries");
    for (std::size_t i = 0; i < n; ++i) spec_.forces.push_back(expression(F[i], "forces[" + std::to_string(i) + "]"));
  } else {
    for (std::size_t i = 0; i < n; ++i) spec_.forces.push_back(expression(json("0"), "forces"));
  }
  if (!root.contains("constraints") || !root["constraints"].is_array())
    fail("model_invalid", "constraints", "is required, an array");
  constraints(root["constraints"]);
  if (spec_.K.size() == 0) fail("model_invalid", "constraints", "needs at least one constraint");
  if (root.contains("sliding_friction") && !root["sliding_friction"].is_string())
    fail("model_invalid", "sliding_friction", "must be \"coulomb\" or \"none\"");
  const std::string sliding = root.value("sliding_friction", std::string("coulomb"));
  if (sliding == "coulomb") spec_.sliding = SlidingFriction::coulomb;
  else if (sliding == "none") spec_.sliding = SlidingFriction::none;
  else fail("model_invalid", "sliding_friction", "must be \"coulomb\" or \"none\", got \"" + sliding + "\"");
  if (root.contains("configuration_box")) {
    if (!root["configuration_box"].is_object()) fail("model_invalid", "configuration_box", "must be an object coordinate → [low, high]");
    for (const auto& [key, value] : root["configuration_box"].items()) {
      const std::string field = "configuration_box." + key;
      if (std::find(spec_.coordinates.begin(), spec_.coordinates.end(), key) == spec_.coordinates.end())
        fail("unknown_name", field, "not a coordinate");
      if (!value.is_array() || value.size() != 2) fail("model_invalid", field, "must be [low, high]");
      const std::string low = text(value[0], field), high = text(value[1], field);
      number(low, field + "[0]");
      number(high, field + "[1]");
      if (!(parse_scalar<rational>(low) < parse_scalar<rational>(high)))
        out_of_range_.push_back(field + ": [" + low + ", " + high + "] is empty (low < high is needed)");
      spec_.configuration_box[key] = {low, high};
    }
  }
  if (root.contains("drawing")) drawing(root["drawing"]);
  // Every value out of its range, each once, in the order of the file (docs/model-format.md §13.1).
  if (out_of_range_.size() == 1) throw Error("model_invalid", source_ + ": " + out_of_range_[0]);
  if (!out_of_range_.empty()) {
    std::string all;
    for (const auto& p : out_of_range_) all += (all.empty() ? "" : "; ") + p;
    throw Error("model_invalid", source_ + ": " + std::to_string(out_of_range_.size()) + " values out of range: " + all);
  }
}

}  // namespace model_file_detail

bool ModelSpec::polyhedral() const {
  const auto q = coordinate_flags();
  const auto nn = static_cast<std::size_t>(n());
  std::vector<bool> state(names().size(), false), inputs_only(names().size(), false);
  for (std::size_t i = 0; i < 2 * nn; ++i) state[i] = true;
  state[names().size() - 1] = true;  // t
  for (std::size_t i = 2 * nn; i < 2 * nn + inputs.size(); ++i) inputs_only[i] = true;
  for (const auto& row_ : mass)
    for (const auto& e : row_)
      if (depends_on_any(e, q)) return false;
  if (!potential.affine_in(q)) return false;
  for (const auto& f : forces)
    if (depends_on_any(f, state) || !f.affine_in(inputs_only)) return false;
  for (const auto& c : point_contacts)  // its gap ν·p + offset is affine and its rows τᵀ ∂p/∂q constant
    for (const auto& e : c.point)
      if (!e.affine_in(q)) return false;
  for (std::size_t k = 0; k < K.size(); ++k) {
    if (K.is_normal(k) && !gap[k].affine_in(q)) return false;
    for (const auto& e : row[k])
      if (depends_on_any(e, q)) return false;
  }
  return true;
}

ModelSpec parse_model(const std::string& json_text, const std::string& source,
                      const std::map<std::string, std::string>& overrides) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::exception& e) {  // a syntax error, or a number out of range (1e400)
    throw Error("parse_error", source + ": malformed JSON: " + e.what());
  }
  ModelSpec spec;
  model_file_detail::Reader(spec, source).read(root, overrides);
  return spec;
}

ModelSpec load_model(const std::string& path, const std::map<std::string, std::string>& overrides) {
  std::ifstream in(path);
  RBHD_THROW_UNLESS(in.good(), "model_invalid", path << ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_model(text.str(), path, overrides);
}

}  // namespace rbhd
