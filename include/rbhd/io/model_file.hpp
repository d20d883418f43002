// rbhd — model files (docs/model-format.md): JSON → a scalar-free ModelSpec of parsed
// expressions, then a model in any scalar: a PolyhedralModel when the structure is polyhedral
// (constant M, affine gaps and potential, constant tangential rows, forces affine in u only), so
// every instantaneous answer is exact, else an ExpressionModel (rbhd/io/expression_model.hpp).
#pragma once

#include "rbhd/core/constraints.hpp"
#include "rbhd/model/expression.hpp"
#include "rbhd/model/model.hpp"
#include "rbhd/model/polyhedral.hpp"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rbhd {

/// A contact given by a point of a body and a fixed surface (docs/model-format.md §9.1): one normal
/// with gap ν·p(q) + offset/|n| and, with friction, one tangential row τᵀ ∂p/∂q in 2-D or two in 3-D
/// (rbhd/model/surface.hpp), the rows derived by AD (FileFunctions::row).
struct PointContact {
  std::vector<Expression> point;   ///< p(q): 2 or 3 expressions in q and parameters
  std::vector<Expression> normal;  ///< n as written, in parameters, not zero
  Expression offset;               ///< in parameters: the surface is n·x + offset = 0
  std::size_t axis = 0;            ///< 3-D: the axis a of the tangent basis (surface_frame)
  std::string field;               ///< where it is in the file ("constraints[3]"), for errors
};

/// Which point contact a constraint comes from: `tangent` 0 for its normal, r for the row along τ_r.
struct FromPoint {
  std::size_t contact = 0, tangent = 0;
};

/// The optional picture of the bodies (docs/model-format.md §14): vertices (x, y) in the plane of the
/// drawing, as expressions in q and parameters. An element whose expressions do not use q is scenery.
struct Drawing {
  using Vertex = std::array<Expression, 2>;
  std::vector<Vertex> points;
  std::vector<std::array<Vertex, 2>> segments;
  std::vector<std::vector<Vertex>> polygons;  ///< each closed, at least 3 vertices
  bool empty() const { return points.empty() && segments.empty() && polygons.empty(); }
};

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
  std::vector<Expression> gap;                ///< per constraint: a_k(q) (normals written by hand; else "0")
  std::vector<std::vector<Expression>> row;   ///< per constraint: A_i(q) (tangentials written by hand; else empty)
  std::vector<Expression> friction;           ///< per constraint: μ_i (tangentials; "0" for normals)
  std::vector<PointContact> point_contacts;
  std::vector<std::optional<FromPoint>> from_point;  ///< per constraint: set when it comes from a point contact
  SlidingFriction sliding = SlidingFriction::coulomb;
  std::map<std::string, std::pair<std::string, std::string>> configuration_box;
  Drawing drawing;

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
