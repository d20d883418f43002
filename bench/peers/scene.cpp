// read_linear_scene (linear_scene.hpp): the scenario's model through rbhd's polyhedral model.
#include "linear_scene.hpp"

#include "rbhd/io/model_file.hpp"
#include "rbhd/model/polyhedral.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace rbhd_peers {

LinearScene read_linear_scene(const std::string& scenario_path) {
  const std::filesystem::path path(scenario_path);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  const nlohmann::json s = nlohmann::json::parse(in);
  std::map<std::string, std::string> params;
  for (const auto& [k, v] : s["params"].items()) params[k] = v.get<std::string>();
  const rbhd::ModelSpec spec = rbhd::load_model((path.parent_path() / "models" / s["model"].get<std::string>()).string(), params);
  if (!spec.polyhedral() || !spec.K.tangentials().empty())
    throw std::runtime_error("driven here for polyhedral frictionless models only (ball, chapter), not '" + spec.name + "'");
  const auto m = rbhd::polyhedral_model<double>(spec);
  const auto n = spec.n();
  rbhd::Vec<double> u = rbhd::Vec<double>::Zero(spec.p());
  for (std::size_t i = 0; i < s["u"].size(); ++i) u[static_cast<Eigen::Index>(i)] = rbhd::parse_scalar<double>(s["u"][i].get<std::string>());
  const rbhd::Vec<double> zero = rbhd::Vec<double>::Zero(n);
  const rbhd::Vec<double> f = m.applied_force(0.0, zero, zero, u) - m.potential_force(zero);
  const rbhd::Mat<double> M = m.mass(zero);
  LinearScene r;
  r.coordinates = spec.coordinates;
  r.until = rbhd::parse_scalar<double>(s["until"].get<std::string>());
  for (Eigen::Index i = 0; i < n; ++i) {
    r.M.emplace_back();
    for (Eigen::Index j = 0; j < n; ++j) r.M.back().push_back(M(i, j));
    r.f.push_back(f[i]);
    r.q0.push_back(rbhd::parse_scalar<double>(s["q"][static_cast<std::size_t>(i)].get<std::string>()));
    r.v0.push_back(rbhd::parse_scalar<double>(s["qd"][static_cast<std::size_t>(i)].get<std::string>()));
  }
  for (Eigen::Index k = 0; k < m.gap_matrix().rows(); ++k) {
    r.C.emplace_back();
    for (Eigen::Index j = 0; j < n; ++j) r.C.back().push_back(m.gap_matrix()(k, j));
    r.d.push_back(m.gap_offsets()[k]);
  }
  return r;
}

}  // namespace rbhd_peers
