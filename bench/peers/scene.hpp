// A scenario of rbhd's reference suite as plain numbers and functions, for peers whose headers need an
// older C++ (Siconos 4.4's Boost.uBLAS does not compile as C++20): made by scene.cpp (C++20, rbhd),
// used by siconos_driver.cpp (C++17). Only standard-library types cross between the two.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rbhd_peers {

/// A contact of the model: a normal constraint of K and its tangential rows (none, one in 2-D, two
/// for a 3-D friction pyramid), all with the same coefficient μ.
struct Contact {
  std::string name;                   ///< the normal's name
  std::size_t normal = 0;             ///< index in K
  std::vector<std::size_t> tangents;  ///< indices in K
  double mu = 0;
};

struct Scene {
  std::string model;                   ///< the model's name
  std::vector<std::string> coordinates;
  std::vector<std::string> constraints;  ///< the names of K, in order
  std::vector<std::vector<double>> M;  ///< constant mass matrix
  std::vector<double> f;               ///< constant generalized force Y − N (inputs and potential included)
  std::vector<Contact> contacts;
  /// Polyhedral: every gap affine, every row constant, a_k(q) = A_k q + d[k] (d of the normals; 0 for tangentials).
  bool linear = false;
  std::vector<double> d;
  /// a_α(k)(q) for every k ∈ K, the rows A(q) (|K| rows of n), Ȧ(q, qd) qd: rbhd's model (ExpressionModel).
  std::function<std::vector<double>(const std::vector<double>& q)> gaps;
  std::function<std::vector<std::vector<double>>(const std::vector<double>& q)> rows;
  std::function<std::vector<double>(const std::vector<double>& q, const std::vector<double>& qd)> rows_dot_qd;
  std::vector<double> q0, v0;
  double until = 0;
};

/// The scene of SCENARIO.json (its model from models/ beside it). Throws std::runtime_error unless its
/// mass matrix and its force are constant (ball, chapter, bar, box, disk, incline, rocking block,
/// V-groove, the 3-D block, ball and cube) and its contacts all have the same number of tangential rows.
Scene read_scene(const std::string& scenario_path);

}  // namespace rbhd_peers
