// The strobe of a model's drawing (docs/model-format.md §14) in the SVG of a `simulate` answer: the
// drawn bodies at twelve instants evenly spaced in t, each in the colour of its mode (the palette
// of the other panels), earlier instants fainter; the paths of the drawn points traced; the scenery
// (elements that do not depend on q) once, in grey, under the bodies; polygons are outlines, the last
// instant's filled lightly. Equal scales, y up; the view
// is the bounding box of the moving elements at the instants and of the traces, padded by 10%.
#include "svg_parts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rbhd::svg {

namespace {

constexpr std::size_t kInstants = 12;

/// One element of the drawing: a point ('p'), a segment ('s') or a polygon ('g').
struct Shape {
  char kind;
  std::vector<const Drawing::Vertex*> vertices;
  bool moves = false;  ///< some vertex depends on q
};

std::vector<Shape> shapes(const ModelSpec& spec) {
  std::vector<Shape> r;
  for (const auto& p : spec.drawing.points) r.push_back({'p', {&p}});
  for (const auto& s : spec.drawing.segments) r.push_back({'s', {&s[0], &s[1]}});
  for (const auto& g : spec.drawing.polygons) {
    r.push_back({'g', {}});
    for (const auto& v : g) r.back().vertices.push_back(&v);
  }
  for (auto& s : r)
    for (const auto* v : s.vertices)
      for (std::size_t i = 0; i < spec.coordinates.size(); ++i) s.moves = s.moves || (*v)[0].depends_on(i) || (*v)[1].depends_on(i);
  return r;
}

/// The drawing's vertices in double at a configuration q (parameters as the model has them).
class Evaluator {
 public:
  explicit Evaluator(const ModelSpec& spec) : values_(spec.names().size(), 0.0) {
    const std::size_t first = values_.size() - 1 - spec.parameter_values.size();
    for (std::size_t i = 0; i < spec.parameter_values.size(); ++i) values_[first + i] = parse_scalar<double>(spec.parameter_values[i]);
  }
  void at(const std::vector<double>& q) { std::copy(q.begin(), q.end(), values_.begin()); }
  std::vector<XY> operator()(const Shape& s) const {
    std::vector<XY> r;
    for (const auto* v : s.vertices) r.emplace_back(value((*v)[0]), value((*v)[1]));
    return r;
  }

 private:
  double value(const Expression& e) const {
    try {
      return e.evaluate<double>(values_);
    } catch (const Error&) {  // e.g. log of a negative number at this q: the element is left out
      return kNaN;
    }
  }
  std::vector<double> values_;
};

bool finite(const std::vector<XY>& v) {
  return std::all_of(v.begin(), v.end(), [](const XY& p) { return std::isfinite(p.first) && std::isfinite(p.second); });
}

/// One shape at its vertices v: `ink` strokes it, polygons are filled with `fill` at `fill_opacity`.
void shape(std::ostream& o, const Frame& f, char kind, const std::vector<XY>& v, const std::string& ink, const std::string& fill,
           double fill_opacity) {
  if (!finite(v)) return;
  if (kind == 'p') {
    o << "<circle cx=\"" << px(f.X(v[0].first)) << "\" cy=\"" << px(f.Y(v[0].second)) << "\" r=\"3.5\" fill=\"" << ink << "\"/>\n";
  } else if (kind == 's') {
    o << "<line x1=\"" << px(f.X(v[0].first)) << "\" y1=\"" << px(f.Y(v[0].second)) << "\" x2=\"" << px(f.X(v[1].first)) << "\" y2=\""
      << px(f.Y(v[1].second)) << "\" stroke=\"" << ink << "\" stroke-width=\"2\" stroke-linecap=\"round\"/>\n";
  } else {
    o << "<polygon points=\"";
    for (std::size_t i = 0; i < v.size(); ++i) o << (i ? " " : "") << px(f.X(v[i].first)) << "," << px(f.Y(v[i].second));
    o << "\" fill=\"" << fill << "\" fill-opacity=\"" << fill_opacity << "\" stroke=\"" << ink << "\" stroke-width=\"1.5\" stroke-linejoin=\"round\"/>\n";
  }
}

}  // namespace

void bodies(std::ostream& o, double top, const std::vector<Point>& pts, const ModelSpec& spec) {
  const std::vector<Shape> all = shapes(spec);
  Evaluator at(spec);
  // The instants: the first dense point at or after each of kInstants times evenly spaced in [t0, t1].
  std::vector<std::size_t> instants;
  if (!pts.empty()) {
    const double t0 = pts.front().t, t1 = pts.back().t;
    for (std::size_t s = 0; s < kInstants; ++s) {
      const double target = t0 + (t1 - t0) * static_cast<double>(s) / static_cast<double>(kInstants - 1);
      auto it = std::lower_bound(pts.begin(), pts.end(), target, [](const Point& p, double t) { return p.t < t; });
      const auto i = static_cast<std::size_t>(std::min(it, pts.end() - 1) - pts.begin());
      if (instants.empty() || instants.back() != i) instants.push_back(i);
    }
  }
  // The view: the moving shapes at the instants, the traced points everywhere; else the scenery.
  double lo[2] = {kInf, kInf}, hi[2] = {-kInf, -kInf};
  const auto extend = [&](const std::vector<XY>& v) {
    if (!finite(v)) return;
    for (const auto& [x, y] : v) lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x), lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    at.at(pts[i].q);
    for (const auto& s : all)
      if (s.moves && (s.kind == 'p' || std::find(instants.begin(), instants.end(), i) != instants.end())) extend(at(s));
  }
  if (!(lo[0] <= hi[0])) {
    for (const auto& s : all) extend(at(s));
    if (!(lo[0] <= hi[0])) lo[0] = lo[1] = -1, hi[0] = hi[1] = 1;
  }
  title(o, top, "bodies drawn at " + std::to_string(instants.size()) + " instants, coloured by mode");
  top += 20;
  const Frame f = equal_scales(kLeft, top, kPlotW, kBodiesH, lo, hi, 0.1);
  axes(o, f, "", "");
  o << "<clipPath id=\"bodies-view\"><rect x=\"" << px(f.left) << "\" y=\"" << px(f.top) << "\" width=\"" << px(f.width) << "\" height=\""
    << px(f.height) << "\"/></clipPath>\n<g clip-path=\"url(#bodies-view)\">\n";
  for (const auto& s : all)
    if (!s.moves) shape(o, f, s.kind, at(s), "#666", "#d9d9d9", 1);
  const std::vector<Mode> modes = modes_in_order(pts);
  // Traces of the moving points: one path per arc (run of equal j), continued to the next arc.
  o << "<g opacity=\"0.5\">\n";
  for (const auto& s : all) {
    if (!s.moves || s.kind != 'p') continue;
    for (std::size_t b = 0, e = 0; b < pts.size(); b = e) {
      while (e < pts.size() && pts[e].j == pts[b].j) ++e;
      std::vector<XY> trace;
      for (std::size_t i = b; i < std::min(e + 1, pts.size()); ++i) at.at(pts[i].q), trace.push_back(at(s).front());
      polyline(o, f, trace, mode_colour(modes, pts[b].mode), 1);
    }
  }
  o << "</g>\n";
  std::vector<Mode> shown;
  for (std::size_t s = 0; s < instants.size(); ++s) {
    const Point& p = pts[instants[s]];
    if (std::find(shown.begin(), shown.end(), p.mode) == shown.end()) shown.push_back(p.mode);
    const double opacity = instants.size() == 1 ? 1 : 0.25 + 0.75 * static_cast<double>(s) / static_cast<double>(instants.size() - 1);
    char g[64];
    std::snprintf(g, sizeof g, "<g opacity=\"%.2f\">\n", opacity);
    o << g;
    at.at(p.q);
    const std::string ink = mode_colour(modes, p.mode);
    for (const auto& sh : all)
      if (sh.moves) shape(o, f, sh.kind, at(sh), ink, ink, s + 1 == instants.size() ? 0.2 : 0);
    o << "</g>\n";
  }
  o << "</g>\n";
  std::vector<Entry> entries;
  for (const Mode m : modes)
    if (std::find(shown.begin(), shown.end(), m) != shown.end()) entries.push_back({"mode " + spec.K.label(m), mode_colour(modes, m)});
  if (std::any_of(all.begin(), all.end(), [](const Shape& s) { return !s.moves; })) entries.push_back({"scenery", "#666"});
  legend(o, kLeft + kPlotW + 20, top, "strobe", entries);
  if (!instants.empty()) {
    char b[96];
    std::snprintf(b, sizeof b, "t = %.4g to %.4g,", pts[instants.front()].t, pts[instants.back()].t);
    const double y = top + 26 + 17 * static_cast<double>(entries.size()) + 6;
    o << "<text x=\"" << px(kLeft + kPlotW + 20) << "\" y=\"" << px(y) << "\" font-size=\"11\" fill=\"#333\">" << b
      << "</text>\n<text x=\"" << px(kLeft + kPlotW + 20) << "\" y=\"" << px(y + 14) << "\" font-size=\"11\" fill=\"#333\">faint to solid</text>\n";
  }
}

}  // namespace rbhd::svg
