// rbhd — model files (docs/model-format.md): JSON → a scalar-free ModelSpec of parsed
// expressions, then a model in any scalar: a PolyhedralModel when the structure is polyhedral
// (constant M, affine gaps and potential, constant tangential rows, forces affine in u only), so
// every instantaneous answer is exact, else an ExpressionModel (rbhd/io/expression_model.hpp).
#pragma once

#include "rbhd/core/constraints.hpp"
#include "rbhd/model/expression.hpp"
#include "rbhd/model/model.hpp"
#include "rbhd/model/polyhedral.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rbhd {

/// A model file, parsed and checked. Expressions are over `names()`: q, then the velocities
/// `<q>_dot`, then the inputs u, then the parameters, then t.
struct ModelSpec {
  std::string name, description, source;  ///< source: the file, for error messages
  std::vector<std::string> coordinates, inputs, parameter_names;
  std::vector<std::string> parameter_values;  ///< literal texts (exact), after --param overrides
  std::vector<std::vector<Expression>> mass;  ///< n × n, in q and parameters
  Expression potential;                       ///< V(q)
  std::vector<Expression> forces;             ///< Y(t, q, qd, u), n entries
  ConstraintSet K;
  std::vector<Expression> gap;                ///< per constraint: a_k(q) (normals; unused for tangentials)
  std::vector<std::vector<Expression>> row;   ///< per constraint: A_i(q) (tangentials; empty for normals)
  std::vector<Expression> friction;           ///< per constraint: μ_i (tangentials; "0" for normals)
  SlidingFriction sliding = SlidingFriction::coulomb;
  std::map<std::string, std::pair<std::string, std::string>> configuration_box;

  Eigen::Index n() const { return static_cast<Eigen::Index>(coordinates.size()); }
  Eigen::Index p() const { return static_cast<Eigen::Index>(inputs.size()); }
  std::vector<std::string> names() const;
  /// Flags of names(): which are coordinates q.
  std::vector<bool> coordinate_flags() const;
  /// Whether the model is polyhedral (see the file comment), decided structurally.
  bool polyhedral() const;
};

/// Reads a model file. `overrides` replace parameter values (--param m=2). Errors name the file and
/// the field: parse_error (malformed JSON or expression), model_invalid, unknown_constraint,
/// unknown_name, dimension_mismatch, not_a_number.
ModelSpec load_model(const std::string& path, const std::map<std::string, std::string>& overrides = {});
/// The same from JSON text (`source` names it in errors).
ModelSpec parse_model(const std::string& json_text, const std::string& source,
                      const std::map<std::string, std::string>& overrides = {});


/// The polyhedral model of a polyhedral spec, in S (exact in rational). Precondition: spec.polyhedral().
template <class S> PolyhedralModel<S> polyhedral_model(const ModelSpec& spec);

}  // namespace rbhd
