// The same physics in other units gives the same answer (docs/conventions.md §8): model files in the
// contact-point form, their masses and lengths rescaled through parameters, asked in double through
// the oracle as a user does. The brick of the issue that found the fault, at m ∈ {2e-12, 2, 2e13} and
// lengths in µm, mm, m, km; and the point-form example models at random states in random units.
#include "model_files.hpp"
#include "testing.hpp"

#include "rbhd/io/expression_model.hpp"
#include "rbhd/io/oracle.hpp"

#include <cmath>
#include <random>

namespace rbhd::testing {
namespace {

using json = nlohmann::json;

// A planar brick (half-sizes w, h) on its two bottom corners, written with the contact-point form.
const char* const brick = R"json({
  "name": "brick",
  "coordinates": ["x", "y", "theta"],
  "parameters": {"m": "2", "w": "0.3", "h": "0.15", "g": "9.81", "mu": "0.4"},
  "mass_matrix": [["m", "0", "0"], ["0", "m", "0"], ["0", "0", "m*(w^2+h^2)/3"]],
  "potential": "m*g*y",
  "constraints": [
    {"name": "BL", "point": ["x - w*cos(theta) + h*sin(theta)", "y - w*sin(theta) - h*cos(theta)"], "surface": {"normal": ["0", "1"], "offset": "0"}, "friction": "mu"},
    {"name": "BR", "point": ["x + w*cos(theta) + h*sin(theta)", "y + w*sin(theta) - h*cos(theta)"], "surface": {"normal": ["0", "1"], "offset": "0"}, "friction": "mu"}
  ],
  "configuration_box": {"x": ["-2", "2"], "y": ["-1", "3"], "theta": ["-1.6", "1.6"]}
})json";

std::string decimal(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// Every number of `a` times `factor[i]` against `b`, to a relative 1e-12 of the largest.
void expect_scaled(const json& a, const json& b, const std::vector<double>& factor, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  double scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) scale = std::max(scale, std::abs(a[i].get<double>() * factor[i]));
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(b[i].get<double>(), a[i].get<double>() * factor[i], 1e-12 * scale) << what << "[" << i << "]";
}

/// The decisions of two guard answers agree, and the motion of `b` is that of `a` in b's units.
void expect_same_guard(const json& a, const json& b, const std::vector<double>& D, double force_unit, const std::string& what) {
  ASSERT_TRUE(a["ok"].get<bool>()) << a.dump();
  ASSERT_TRUE(b["ok"].get<bool>()) << what << ": " << b.dump();
  EXPECT_EQ(a["case"], b["case"]) << what;
  EXPECT_EQ(a["next"], b["next"]) << what;
  EXPECT_EQ(a["stays"], b["stays"]) << what;
  EXPECT_EQ(a["outlet"], b["outlet"]) << what;
  ASSERT_EQ(a["admissible"].size(), b["admissible"].size()) << what << ": " << a.dump() << "\n" << b.dump();
  for (std::size_t i = 0; i < a["admissible"].size(); ++i) {
    const json &x = a["admissible"][i], &y = b["admissible"][i];
    EXPECT_EQ(x["mode"], y["mode"]) << what;
    EXPECT_EQ(x["slip"], y["slip"]) << what;
    const bool iv = x.contains("qd_plus");
    if (x.value("motion_unique", true)) expect_scaled(x[iv ? "qd_plus" : "qdd"], y[iv ? "qd_plus" : "qdd"], D, what + " motion");
    if (x.value("force_unique", true)) {
      const json& fa = x[iv ? "impulse" : "lambda"];
      const json& fb = y[iv ? "impulse" : "lambda"];
      for (auto it = fa.begin(); it != fa.end(); ++it)
        EXPECT_NEAR(fb[it.key()].get<double>(), it.value().get<double>() * force_unit,
                    1e-12 * std::abs(it.value().get<double>() * force_unit) + 1e-300)
            << what << " force " << it.key();
    }
  }
}

json guard_request(const std::vector<double>& q, const std::vector<double>& qd, const json& mode) {
  return {{"op", "guard"}, {"scalar", "double"}, {"mode", mode}, {"q", q}, {"qd", qd}};
}

TEST(Units, BrickAtEveryMassAndLengthScale) {
  const double theta = 10 * std::acos(-1.0) / 180, w = 0.3, h = 0.15;
  const auto ask = [&](double m, double beta) {
    const ModelSpec spec = parse_model(brick, "brick", {{"m", decimal(m)}, {"w", decimal(w * beta)}, {"h", decimal(h * beta)},
                                                        {"g", decimal(9.81 * beta)}});
    Oracle o(spec);
    const json check = o.answer({{"op", "check"}});
    EXPECT_TRUE(check["ok"].get<bool>() && check["valid"].get<bool>()) << "m = " << m << ", β = " << beta << ": " << check.dump();
    const double y = w * beta * std::sin(theta) + h * beta * std::cos(theta);  // BL touches
    return o.answer(guard_request({0, y, theta}, {0, -3.13 * beta, 0}, json::array()));
  };
  const json base = ask(2, 1);
  ASSERT_TRUE(base["ok"].get<bool>()) << base.dump();
  ASSERT_EQ(base["admissible"].size(), 1u) << base.dump();
  EXPECT_EQ(base["admissible"][0]["mode"], json({"BL"}));
  EXPECT_EQ(base["admissible"][0]["slip"]["BL_t"], -1);
  for (double m : {2e-12, 2.0, 2e13})
    for (double beta : {1e-6, 1e-3, 1.0, 1e3}) {
      const std::string what = "m = " + decimal(m) + ", lengths × " + decimal(beta);
      expect_same_guard(base, ask(m, beta), {beta, beta, 1}, m / 2 * beta, what);
    }
}

/// A point-form example model, the parameters that are masses and lengths, and the coordinates that
/// are lengths (the others are angles).
struct Example {
  const char* file;
  std::vector<std::string> masses, lengths, accelerations;
  std::vector<bool> length_coordinate;
};

TEST(Units, PointFormExamplesAtRandomStatesInRandomUnits) {
  const std::vector<Example> examples = {
      {"bar.json", {"m"}, {"l"}, {"g"}, {true, true, false}},
      {"rod.json", {"m"}, {"l"}, {"g"}, {true, true, false}},
      {"rocking_block.json", {"m"}, {"w", "h"}, {"g"}, {true, true, false}},
      {"box.json", {"m"}, {"w", "h"}, {"g"}, {true, true, false}},
  };
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> unit(-1, 1);
  int asked = 0, impacts = 0;
  for (const Example& ex : examples) {
    const ModelSpec base_spec = load_model(model_path(ex.file));
    const ExpressionModel<double> model(base_spec);
    Oracle base(base_spec);
    for (int trial = 0; trial < 60; ++trial) {
      // A configuration with one contact touching (y moved so that its gap is 0) and the others apart.
      const ConstraintSet& K = model.constraints();
      const std::size_t n_contacts = K.size();
      Vec<double> q(3);
      q << unit(rng), 1.0, 1.4 * unit(rng);
      const std::size_t k = static_cast<std::size_t>(rng() % n_contacts);
      const Vec<double> gaps = model.gaps(q);
      if (!K.is_normal(k)) continue;
      q[1] -= gaps[static_cast<Eigen::Index>(k)];
      const Vec<double> now = model.gaps(q);
      bool apart = true;
      for (std::size_t i = 0; i < n_contacts; ++i)
        if (K.is_normal(i) && i != k && now[static_cast<Eigen::Index>(i)] < 1e-3) apart = false;
      if (!apart) continue;
      std::vector<double> qv(q.data(), q.data() + 3), qd = {unit(rng), unit(rng) - 1, 3 * unit(rng)};
      const json a = base.answer(guard_request(qv, qd, json::array()));
      ASSERT_TRUE(a["ok"].get<bool>()) << ex.file << ": " << a.dump();
      ++asked;
      impacts += a["case"] == "impulsive";
      // Masses × α, lengths × β.
      const double alpha = std::pow(10.0, static_cast<int>(rng() % 31) - 15), beta = std::pow(10.0, static_cast<int>(rng() % 19) - 9);
      std::map<std::string, std::string> params;
      const auto value = [&](const std::string& p) {
        for (std::size_t i = 0; i < base_spec.parameter_names.size(); ++i)
          if (base_spec.parameter_names[i] == p) return static_cast<double>(parse_scalar<rational>(base_spec.parameter_values[i]));
        throw std::logic_error("no parameter " + p);
      };
      for (const auto& p : ex.masses) params[p] = decimal(value(p) * alpha);
      for (const auto& p : ex.lengths) params[p] = decimal(value(p) * beta);
      for (const auto& p : ex.accelerations) params[p] = decimal(value(p) * beta);
      Oracle scaled(load_model(model_path(ex.file), params));
      std::vector<double> D, qs, qds;
      for (std::size_t j = 0; j < 3; ++j) {
        D.push_back(ex.length_coordinate[j] ? beta : 1.0);
        qs.push_back(qv[j] * D[j]);
        qds.push_back(qd[j] * D[j]);
      }
      const json b = scaled.answer(guard_request(qs, qds, json::array()));
      expect_same_guard(a, b, D, alpha * beta, std::string(ex.file) + " α = " + decimal(alpha) + " β = " + decimal(beta));
    }
  }
  EXPECT_GT(asked, 60);
  EXPECT_GT(impacts, 20);
}

}  // namespace
}  // namespace rbhd::testing
