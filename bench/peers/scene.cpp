// read_scene (scene.hpp): the scenario's model as rbhd's ExpressionModel<double>, its constant mass
// matrix and force checked, its contacts grouped (a normal with its tangential rows).
#include "scene.hpp"

#include "rbhd/io/expression_model.hpp"
#include "rbhd/io/model_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

namespace rbhd_peers {

namespace {

using rbhd::Mat;
using rbhd::Vec;

Vec<double> vec(const std::vector<double>& v) { return Eigen::Map<const Vec<double>>(v.data(), static_cast<Eigen::Index>(v.size())); }
std::vector<double> std_vec(const Vec<double>& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

std::vector<double> strings(const nlohmann::json& a) {
  std::vector<double> r;
  for (const auto& x : a) r.push_back(rbhd::parse_scalar<double>(x.get<std::string>()));
  return r;
}

}  // namespace

Scene read_scene(const std::string& scenario_path) {
  const std::filesystem::path path(scenario_path);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  const nlohmann::json s = nlohmann::json::parse(in);
  std::map<std::string, std::string> params;
  for (const auto& [k, v] : s["params"].items()) params[k] = v.get<std::string>();
  const rbhd::ModelSpec spec = rbhd::load_model((path.parent_path() / "models" / s["model"].get<std::string>()).string(), params);
  const auto m = std::make_shared<const rbhd::ExpressionModel<double>>(spec);
  const auto n = spec.n();
  Scene r;
  r.model = spec.name;
  r.coordinates = spec.coordinates;
  for (std::size_t k = 0; k < spec.K.size(); ++k) r.constraints.push_back(spec.K[k].name);
  r.until = rbhd::parse_scalar<double>(s["until"].get<std::string>());
  r.q0 = strings(s["q"]);
  r.v0 = strings(s["qd"]);
  Vec<double> u = Vec<double>::Zero(spec.p());
  const std::vector<double> us = strings(s["u"]);
  for (std::size_t i = 0; i < us.size(); ++i) u[static_cast<Eigen::Index>(i)] = us[i];

  // M and f = Y − C qd − N at the start and at two other states: they must not change.
  const Vec<double> q0 = vec(r.q0), v0 = vec(r.v0);
  const auto force = [&](const Vec<double>& q, const Vec<double>& qd) {
    return Vec<double>(m->applied_force(0.0, q, qd, u) - m->coriolis(q, qd) - m->potential_force(q));
  };
  const Mat<double> M = m->mass(q0);
  const Vec<double> f = force(q0, v0);
  for (const double step : {0.37, -0.61}) {
    const Vec<double> q = q0 + Vec<double>::Constant(n, step), qd = v0 - Vec<double>::Constant(n, 2 * step);
    if ((m->mass(q) - M).lpNorm<Eigen::Infinity>() > 1e-12 * (1 + M.lpNorm<Eigen::Infinity>()) ||
        (force(q, qd) - f).lpNorm<Eigen::Infinity>() > 1e-12 * (1 + f.lpNorm<Eigen::Infinity>()))
      throw std::runtime_error("driven here for a constant mass matrix and a constant force only, not '" + spec.name + "'");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    r.M.emplace_back();
    for (Eigen::Index j = 0; j < n; ++j) r.M.back().push_back(M(i, j));
    r.f.push_back(f[i]);
  }

  // The contacts: each normal with its tangential rows, one number of rows for all.
  const rbhd::ConstraintSet& K = spec.K;
  for (std::size_t k = 0; k < K.size(); ++k) {
    if (!K.is_normal(k)) continue;
    Contact c{K[k].name, k, {}, 0};
    for (std::size_t i = 0; i < K.size(); ++i)
      if (!K.is_normal(i) && K.alpha(i) == k) c.tangents.push_back(i), c.mu = m->friction(i);
    for (const auto i : c.tangents)
      if (m->friction(i) != c.mu) throw std::runtime_error("the tangential rows of '" + c.name + "' have different friction coefficients");
    if (!r.contacts.empty() && c.tangents.size() != r.contacts.front().tangents.size())
      throw std::runtime_error("driven here when every contact has the same number of tangential rows, not in '" + spec.name + "'");
    r.contacts.push_back(std::move(c));
  }
  r.linear = spec.polyhedral();
  if (r.linear) {
    const Vec<double> zero = Vec<double>::Zero(n);
    r.d = std_vec(m->gaps(zero));
    for (std::size_t k = 0; k < K.size(); ++k)
      if (!K.is_normal(k)) r.d[k] = 0;
  }
  r.gaps = [m](const std::vector<double>& q) { return std_vec(m->gaps(vec(q))); };
  r.rows = [m](const std::vector<double>& q) {
    const Mat<double> A = m->rows(vec(q));
    std::vector<std::vector<double>> a(static_cast<std::size_t>(A.rows()));
    for (Eigen::Index k = 0; k < A.rows(); ++k) a[static_cast<std::size_t>(k)] = std_vec(A.row(k).transpose());
    return a;
  };
  r.rows_dot_qd = [m](const std::vector<double>& q, const std::vector<double>& qd) { return std_vec(m->rows_dot_qd(vec(q), vec(qd))); };
  return r;
}

}  // namespace rbhd_peers
