// The CSV trajectory of a `simulate` answer (rbhd/io/plot.hpp): t, j, the mode, q, qd, λ per row and the
// gap of each normal; the mode is one field, quoted as RFC 4180 quotes a field with a comma.
#include "rbhd/io/plot.hpp"

#include "rbhd/compare/candidate.hpp"

namespace rbhd {

namespace {
std::string cell(const nlohmann::json& x) { return x.is_string() ? x.get<std::string>() : x.dump(); }
}  // namespace

void write_csv(std::ostream& out, const nlohmann::json& simulation, const ModelSpec& spec) {
  const ConstraintSet& K = spec.K;
  out << "t,j,mode";
  for (const auto& c : spec.coordinates) out << ",q_" << c;
  for (const auto& c : spec.coordinates) out << ",qd_" << c;
  for (std::size_t k = 0; k < K.size(); ++k) out << ",lambda_" << K[k].name;
  for (std::size_t k = 0; k < K.size(); ++k)
    if (K.is_normal(k)) out << ",gap_" << K[k].name;  // a tangential row's gap is its normal's
  out << "\n";
  for (const auto& p : simulation.at("trajectory")) {
    const Mode I = K.mode(p.at("mode").get<std::vector<std::string>>());
    out << cell(p.at("t")) << "," << p.at("j") << "," << csv_field(K.label(I));
    for (const auto& x : p.at("q")) out << "," << cell(x);
    for (const auto& x : p.at("qd")) out << "," << cell(x);
    for (std::size_t k = 0; k < K.size(); ++k) {
      out << ",";
      if (p.at("lambda").contains(K[k].name)) out << cell(p.at("lambda").at(K[k].name));
    }
    for (std::size_t k = 0; k < K.size(); ++k)
      if (K.is_normal(k)) out << "," << cell(p.at("gaps").at(k));
    out << "\n";
  }
}

}  // namespace rbhd
