// The model-file reader (docs/model-format.md), shared by its three parts: the top level
// (src/model_file.cpp), the constraints, written by hand or from points (src/model_constraints.cpp),
// and the drawing (src/model_drawing.cpp). Every error names the file and the field.
#pragma once

#include "rbhd/io/model_file.hpp"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace rbhd::model_file_detail {

using json = nlohmann::json;

/// Flags for a block of names(): [first, first + count).
inline std::vector<bool> flags(const ModelSpec& s, std::size_t first, std::size_t count) {
  std::vector<bool> f(s.names().size(), false);
  for (std::size_t i = first; i < first + count; ++i) f[i] = true;
  return f;
}

inline bool depends_on_any(const Expression& e, const std::vector<bool>& which) {
  for (std::size_t i = 0; i < which.size(); ++i)
    if (which[i] && e.depends_on(i)) return true;
  return false;
}

class Reader {
 public:
  Reader(ModelSpec& spec, std::string source) : spec_(spec), source_(std::move(source)) {}

  /// The whole file (src/model_file.cpp).
  void read(const json& root, const std::map<std::string, std::string>& overrides);

 private:
  [[noreturn]] void fail(const std::string& code, const std::string& field, const std::string& what) const {
    throw Error(code, source_ + ": " + field + ": " + what);
  }
  std::string text(const json& j, const std::string& field) const {
    if (j.is_string()) return j.get<std::string>();
    if (j.is_number()) return j.dump();  // integers exactly; decimals as their shortest text
    fail("model_invalid", field, "expected a string or a number, got " + std::string(j.type_name()));
  }
  Expression expression(const json& j, const std::string& field) const {
    return Expression::parse(text(j, field), names_, source_ + ": " + field);
  }
  /// Fails on a key of the object `j` that is not among `keys`.
  void only(const json& j, const std::string& field, std::initializer_list<const char*> keys) const {
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) fail("model_invalid", field + "." + key, "unknown field");
    }
  }
  /// An expression in the coordinates and parameters only (no velocity, input or t).
  Expression configuration(const json& j, const std::string& field) const;
  /// An expression in the parameters only.
  Expression constant(const json& j, const std::string& field) const;
  /// An array of `count` expressions in the coordinates and parameters (0: 2 or 3, a point).
  std::vector<Expression> point(const json& j, const std::string& field, std::size_t count) const;

  std::vector<std::string> name_list(const json& root, const char* key, bool required) const;
  /// The exact number `text` of a parameter or a box bound (§4, §11): readable in rational and finite
  /// in double, else not_a_number naming `field`.
  void number(const std::string& text, const std::string& field) const;

  /// Records that the constant `e` (parameters only) of `field` is out of the range its field accepts
  /// (docs/model-format.md §13.1), if it is: finite in every scalar it evaluates in and, if
  /// `nonnegative`, ≥ 0. `what` names it in the message ("friction 'mu' of constraint "Lt"").
  void range(const Expression& e, const std::string& field, const std::string& what, bool nonnegative);
  /// The values of names_ in S: zeros for q, qd, u and t, the parameters read exactly in S.
  template <class S> std::vector<S> constants() const {
    std::vector<S> v(names_.size(), S(0));
    const std::size_t first = names_.size() - 1 - spec_.parameter_values.size();
    for (std::size_t i = 0; i < spec_.parameter_values.size(); ++i) v[first + i] = parse_scalar<S>(spec_.parameter_values[i]);
    return v;
  }

  /// The constraints, in order (src/model_constraints.cpp).
  void constraints(const json& C);
  void point_contact(const json& c, const std::string& field, const std::string& name);
  /// The drawing (src/model_drawing.cpp).
  void drawing(const json& d);

  ModelSpec& spec_;
  std::string source_;
  std::vector<std::string> names_;
  std::map<std::string, std::string> overrides_;  ///< --param name=value, to name them in errors
  /// Values out of their range (range()), each once: read() refuses the model with all of them.
  std::vector<std::string> out_of_range_;
};

}  // namespace rbhd::model_file_detail
