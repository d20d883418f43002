// A polyhedral frictionless scenario as plain numbers, for peers whose headers need an older C++
// (Siconos 4.4's Boost.uBLAS does not compile as C++20): read by linear_scene.cpp (C++20, rbhd).
#pragma once

#include <string>
#include <vector>

namespace rbhd_peers {

struct LinearScene {
  std::vector<std::string> coordinates;
  std::vector<std::vector<double>> M;  ///< constant mass matrix
  std::vector<double> f;               ///< constant generalized force (inputs and potential included)
  std::vector<std::vector<double>> C;  ///< gaps a_k(q) = C_k q + d_k, one row per constraint
  std::vector<double> d;
  std::vector<double> q0, v0;
  double until = 0;
};

/// The scene of SCENARIO.json (its model from models/ beside it); throws std::runtime_error unless the
/// model is polyhedral and frictionless.
LinearScene read_linear_scene(const std::string& scenario_path);

}  // namespace rbhd_peers
