// The shared pieces of the SVG files (src/svg_parts.hpp).
#include "svg_parts.hpp"

#include "rbhd/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rbhd::svg {

namespace {

/// About six "nice" ticks (1, 2 or 5 × 10^k apart) in [lo, hi], with their labels.
std::vector<std::pair<double, std::string>> ticks(double lo, double hi) {
  const double raw = (hi - lo) / 6, mag = std::pow(10.0, std::floor(std::log10(raw))), r = raw / mag;
  const double step = (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::vector<std::pair<double, std::string>> t;
  for (auto i = static_cast<long long>(std::ceil(lo / step - 1e-9)); i * step <= hi + step * 1e-9; ++i) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", decimals, i == 0 ? 0.0 : static_cast<double>(i) * step);
    t.emplace_back(static_cast<double>(i) * step, b);
  }
  return t;
}

}  // namespace

const char* colour(std::size_t i) {
  static const char* const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                        "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
  return palette[i % 10];
}

const char* constraint_colour(std::size_t k) {
  // Dark, and ordered away from the modes' first hues (blue, red, green, orange): charcoal, violet,
  // teal, gold, magenta, indigo, dark orange, grey, black, wine.
  static const char* const palette[] = {"#3b3b3b", "#7b3294", "#008080", "#8c6d1f", "#c51b7d",
                                        "#542788", "#b35806", "#878787", "#1a1a1a", "#67001f"};
  return palette[k % 10];
}

const char* constraint_dash(std::size_t k) {
  static const char* const dash[] = {"", "7,3", "2,2.5", "9,3,2,3"};
  return dash[k % 4];
}

std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : v > 0 ? "∞" : "−∞";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  std::string s = b;
  if (s == "-0") s = "0";
  return s;
}

/// A JSON number, or a number written as a string (all digits in mp50/mp100, "p/q"); null → NaN.
double num(const json& x) {
  if (x.is_number()) return x.get<double>();
  if (!x.is_string()) return kNaN;
  const std::string s = x.get<std::string>();
  const auto slash = s.find('/');
  return slash == std::string::npos ? std::stod(s) : std::stod(s.substr(0, slash)) / std::stod(s.substr(slash + 1));
}

/// Text made safe for XML character data and attribute values.
std::string esc(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default: r += c;
    }
  }
  return r;
}

/// A pixel coordinate: one decimal is plenty.
std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

/// Grid lines and labels at the ticks, the frame and the axis names.
void axes(std::ostream& o, const Frame& f, const std::string& xname, const std::string& yname) {
  const double bottom = f.top + f.height, right = f.left + f.width;
  o << "<g font-size=\"10\" fill=\"#333\" stroke-width=\"1\">\n";
  for (const auto& [v, s] : ticks(f.x0, f.x1))
    o << "<line x1=\"" << px(f.X(v)) << "\" y1=\"" << px(f.top) << "\" x2=\"" << px(f.X(v)) << "\" y2=\"" << px(bottom + 4)
      << "\" stroke=\"#e3e3e3\"/><text x=\"" << px(f.X(v)) << "\" y=\"" << px(bottom + 15) << "\" text-anchor=\"middle\">" << s << "</text>\n";
  for (const auto& [v, s] : ticks(f.y0, f.y1))
    o << "<line x1=\"" << px(f.left - 4) << "\" y1=\"" << px(f.Y(v)) << "\" x2=\"" << px(right) << "\" y2=\"" << px(f.Y(v))
      << "\" stroke=\"#e3e3e3\"/><text x=\"" << px(f.left - 7) << "\" y=\"" << px(f.Y(v) + 3.5) << "\" text-anchor=\"end\">" << s << "</text>\n";
  o << "<rect x=\"" << px(f.left) << "\" y=\"" << px(f.top) << "\" width=\"" << px(f.width) << "\" height=\"" << px(f.height)
    << "\" fill=\"none\" stroke=\"#333\"/>\n<text x=\"" << px(f.left + f.width / 2) << "\" y=\"" << px(bottom + 32)
    << "\" text-anchor=\"middle\" font-size=\"12\">" << esc(xname) << "</text>\n<text transform=\"translate(" << px(f.left - 48) << ","
    << px(f.top + f.height / 2) << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\">" << esc(yname) << "</text>\n</g>\n";
}

void legend(std::ostream& o, double x, double y, const std::string& title, const std::vector<Entry>& entries) {
  o << "<g font-size=\"11\" fill=\"#333\"><text x=\"" << px(x) << "\" y=\"" << px(y + 10) << "\" font-weight=\"bold\">" << esc(title) << "</text>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    const double cy = y + 26 + 17 * static_cast<double>(i);
    if (e.symbol == 'l' || e.symbol == 'd')
      o << "<line x1=\"" << px(x) << "\" y1=\"" << px(cy) << "\" x2=\"" << px(x + 22) << "\" y2=\"" << px(cy) << "\" stroke=\"" << e.colour
        << "\" stroke-width=\"" << (e.symbol == 'l' ? 2.5 : 1) << (e.symbol == 'd' ? "\" stroke-dasharray=\"4,3" : "")
        << (e.symbol == 'l' && !e.dash.empty() ? "\" stroke-dasharray=\"" + e.dash : "") << "\"/>";
    else if (e.symbol == 'v')
      diamond(o, x + 11, cy, 5, e.colour);
    else if (e.symbol == 'b')
      o << "<rect x=\"" << px(x + 3) << "\" y=\"" << px(cy - 6) << "\" width=\"16\" height=\"12\" fill=\"" << e.colour << "\" stroke=\"#999\"/>";
    else
      o << "<circle cx=\"" << px(x + 11) << "\" cy=\"" << px(cy) << "\" r=\"3.5\" fill=\"" << (e.symbol == 'o' ? "white" : e.colour)
        << "\" stroke=\"" << e.colour << "\" stroke-width=\"1.5\"/>";
    o << "<text x=\"" << px(x + 30) << "\" y=\"" << px(cy + 4) << "\">" << esc(e.label) << "</text>\n";
  }
  o << "</g>\n";
}

/// A path through the finite points; a non-finite point breaks the line (an isolated point is a dot).
void polyline(std::ostream& o, const Frame& f, const std::vector<XY>& pts, const std::string& colour, double width, const std::string& dash) {
  std::string d;
  int run = 0;
  for (const auto& [x, y] : pts) {
    const bool ok = std::isfinite(x) && std::isfinite(y);
    if (!ok && run == 1) d += " l0 0";
    if (ok) d += (run ? " L" : " M") + px(f.X(x)) + " " + px(f.Y(y));
    run = ok ? run + 1 : 0;
  }
  if (run == 1) d += " l0 0";
  if (!d.empty())
    o << "<path d=\"" << d.substr(1) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width
      << (dash.empty() ? "" : "\" stroke-dasharray=\"" + dash) << "\" stroke-linejoin=\"round\" stroke-linecap=\"" << (dash.empty() ? "round" : "butt")
      << "\"/>\n";
}

std::vector<Point> points(const json& simulation, const ConstraintSet& K) {
  RBHD_THROW_UNLESS(simulation.contains("trajectory") && simulation["trajectory"].is_array(), "usage",
                    "write_svg needs a simulate answer with \"trajectory\" (request it with \"trajectory\": true)");
  std::vector<Point> r;
  for (const auto& p : simulation["trajectory"]) {
    Point x{num(p.at("t")), p.at("j").get<std::size_t>(), K.mode(p.at("mode").get<std::vector<std::string>>()), {}, {}, {}};
    for (const auto& v : p.at("q")) x.q.push_back(num(v));
    for (const auto& v : p.at("gaps")) x.gaps.push_back(num(v));
    for (std::size_t k = 0; k < K.size(); ++k) x.lambda.push_back(p.at("lambda").contains(K[k].name) ? num(p["lambda"][K[k].name]) : kNaN);
    r.push_back(std::move(x));
  }
  return r;
}

Frame equal_scales(double left, double top, double width, double height, const double lo[2], const double hi[2], double pad) {
  double w[2], c[2];
  const double side = std::max(hi[0] - lo[0], hi[1] - lo[1]) > 0 ? std::max(hi[0] - lo[0], hi[1] - lo[1]) : 1;
  for (int i = 0; i < 2; ++i) c[i] = (lo[i] + hi[i]) / 2, w[i] = hi[i] - lo[i] + 2 * pad * side;
  const double scale = std::min(width / w[0], height / w[1]);
  w[0] = width / scale, w[1] = height / scale;
  return Frame{left, top, width, height, c[0] - w[0] / 2, c[0] + w[0] / 2, c[1] - w[1] / 2, c[1] + w[1] / 2};
}

void title(std::ostream& o, double top, const std::string& text) {
  o << "<text x=\"" << px(kLeft) << "\" y=\"" << px(top + 12) << "\" font-size=\"13\" font-weight=\"bold\" fill=\"#333\">" << esc(text) << "</text>\n";
}

std::vector<Mode> modes_in_order(const std::vector<Point>& pts) {
  std::vector<Mode> modes;
  for (const auto& p : pts)
    if (std::find(modes.begin(), modes.end(), p.mode) == modes.end()) modes.push_back(p.mode);
  return modes;
}

const char* mode_colour(const std::vector<Mode>& modes, Mode m) {
  return colour(static_cast<std::size_t>(std::find(modes.begin(), modes.end(), m) - modes.begin()));
}

std::vector<Instant> instantaneous_modes(const json& events, const ConstraintSet& K) {
  std::vector<Instant> r;
  for (std::size_t i = 0; i + 1 < events.size(); ++i) {
    const json &e = events[i], &next = events[i + 1];
    if (num(e.at("t")) != num(next.at("t")) || e.at("to") != next.at("from")) continue;
    Instant x{K.mode(e["to"].get<std::vector<std::string>>()), num(e["t"]), {}};
    if (e.contains("q"))
      for (const auto& v : e["q"]) x.q.push_back(num(v));
    r.push_back(std::move(x));
  }
  return r;
}

void diamond(std::ostream& o, double x, double y, double r, const std::string& fill) {
  o << "<path d=\"M" << px(x) << " " << px(y - r) << " L" << px(x + r) << " " << px(y) << " L" << px(x) << " " << px(y + r) << " L" << px(x - r) << " "
    << px(y) << " z\" fill=\"" << fill << "\" stroke=\"#000\" stroke-width=\"1.2\"/>\n";
}

}  // namespace rbhd::svg
