// The SVG of a `compare` answer (rbhd/io/plot.hpp write_compare_svg): one panel per coordinate and
// per gap against t, the reference (solid) and the candidate (dashed) overlaid, the reference's events
// as solid vertical lines and the candidate's extra events as dashed ones. No library.
#include "rbhd/io/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace rbhd {

namespace {

using json = nlohmann::json;
constexpr double kLeft = 70, kW = 600, kH = 130, kGap = 45, kTop = 40;

std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

struct Series {
  std::vector<double> t, y;
};

/// One panel at height `top`: its title, axes with the value range, the two curves and the event lines.
void panel(std::ostream& o, double top, const std::string& title, const Series& ref, const Series& cand, double t0, double t1,
           const std::vector<double>& ref_events, const std::vector<double>& extra_events) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series* s : {&ref, &cand})
    for (double y : s->y) lo = std::min(lo, y), hi = std::max(hi, y);
  if (!(hi > lo)) lo -= 0.5, hi += 0.5;
  const double span = t1 > t0 ? t1 - t0 : 1;
  const auto X = [&](double t) { return kLeft + kW * (t - t0) / span; };
  const auto Y = [&](double y) { return top + kH * (hi - y) / (hi - lo); };
  o << "<text x=\"" << px(kLeft) << "\" y=\"" << px(top - 8) << "\" font-size=\"13\">" << title << "</text>\n";
  o << "<rect x=\"" << px(kLeft) << "\" y=\"" << px(top) << "\" width=\"" << px(kW) << "\" height=\"" << px(kH)
    << "\" fill=\"none\" stroke=\"#999\"/>\n";
  o << "<text x=\"" << px(kLeft - 4) << "\" y=\"" << px(top + 10) << "\" font-size=\"10\" text-anchor=\"end\">" << label(hi) << "</text>\n";
  o << "<text x=\"" << px(kLeft - 4) << "\" y=\"" << px(top + kH) << "\" font-size=\"10\" text-anchor=\"end\">" << label(lo) << "</text>\n";
  o << "<text x=\"" << px(kLeft) << "\" y=\"" << px(top + kH + 12) << "\" font-size=\"10\">t = " << label(t0) << "</text>\n";
  o << "<text x=\"" << px(kLeft + kW) << "\" y=\"" << px(top + kH + 12) << "\" font-size=\"10\" text-anchor=\"end\">" << label(t1) << "</text>\n";
  for (double t : ref_events)
    o << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(top) << "\" x2=\"" << px(X(t)) << "\" y2=\"" << px(top + kH)
      << "\" stroke=\"#1f77b4\" stroke-opacity=\"0.4\"/>\n";
  for (double t : extra_events)
    o << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(top) << "\" x2=\"" << px(X(t)) << "\" y2=\"" << px(top + kH)
      << "\" stroke=\"#d62728\" stroke-dasharray=\"3,3\"/>\n";
  for (const auto& [s, style] : {std::pair{&ref, "stroke=\"#1f77b4\" stroke-width=\"1.5\""},
                                  std::pair{&cand, "stroke=\"#d62728\" stroke-width=\"1.2\" stroke-dasharray=\"5,3\""}}) {
    o << "<polyline fill=\"none\" " << style << " points=\"";
    for (std::size_t i = 0; i < s->t.size(); ++i) o << (i ? " " : "") << px(X(s->t[i])) << "," << px(Y(s->y[i]));
    o << "\"/>\n";
  }
}

}  // namespace

void write_compare_svg(std::ostream& o, const json& answer, const ModelSpec& spec) {
  const json& rows = answer.at("trajectory");
  const std::size_t n = spec.coordinates.size(), k = spec.K.size();
  std::vector<std::size_t> normals;
  for (std::size_t i = 0; i < k; ++i)
    if (spec.K.is_normal(i)) normals.push_back(i);
  const std::size_t panels = n + normals.size();
  const double t0 = rows.empty() ? 0 : rows.front().at("t").get<double>(), t1 = rows.empty() ? 1 : rows.back().at("t").get<double>();
  std::vector<double> ref_events, extra_events;
  for (const auto& e : answer.at("events")) ref_events.push_back(e.at("t_reference").get<double>());
  for (const auto& e : answer.at("extra_events")) extra_events.push_back(e.at("t").get<double>());
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(kLeft + kW + 30) << "\" height=\""
    << px(kTop + static_cast<double>(panels) * (kH + kGap)) << "\" font-family=\"sans-serif\">\n";
  o << "<text x=\"" << px(kLeft) << "\" y=\"20\" font-size=\"15\">" << spec.name << ": reference (solid blue) and candidate (dashed red) — "
    << answer.at("verdict").get<std::string>() << "</text>\n";
  for (std::size_t p = 0; p < panels; ++p) {
    Series ref, cand;
    const bool coordinate = p < n;
    const std::size_t j = coordinate ? p : normals[p - n];
    for (const auto& r : rows) {
      const double t = r.at("t").get<double>();
      const json& c = coordinate ? r.at("q_candidate") : r.at("gaps_candidate");
      cand.t.push_back(t), cand.y.push_back(c.at(j).get<double>());
      const json& x = coordinate ? r.at("q_reference") : r.at("gaps_reference");
      if (!x.is_null()) ref.t.push_back(t), ref.y.push_back(x.at(j).get<double>());
    }
    const std::string title = coordinate ? spec.coordinates[j] : "gap of " + spec.K[j].name;
    panel(o, kTop + static_cast<double>(p) * (kH + kGap) + 15, title, ref, cand, t0, t1, ref_events, extra_events);
  }
  o << "</svg>\n";
}

}  // namespace rbhd
