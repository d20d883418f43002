// The SVG drawing of a `simulate` answer (rbhd/io/plot.hpp), written element by element with no
// library. Top to bottom: a title line; for models with a drawing the bodies at sampled instants
// (src/svg_bodies.cpp); for models with two coordinates the configuration plane (equal scales, y up);
// the gaps a_k against t; the contact forces λ_k against t.
#include "rbhd/io/plot.hpp"

#include "svg_parts.hpp"

#include "rbhd/io/expression_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace rbhd {

namespace {

using namespace svg;
constexpr double kPlaneH = 400, kTimeH = 190;
constexpr double kCell = 5;  // grid cells of 5 × 5 pixels: 112 × 80 over the configuration plane

/// The points the view of the configuration plane must hold besides the path, so that the whole
/// region {q : a(q) ≥ 0} is in view: for a polyhedral model the corners of the region (every feasible
/// intersection of two walls a_k = a_l = 0; all of a bounded region), for another the model's
/// configuration_box when it bounds both coordinates.
std::vector<std::array<double, 2>> region_corners(const ModelSpec& spec) {
  std::vector<std::array<double, 2>> r;
  if (spec.polyhedral()) {
    const PolyhedralModel<double> P = polyhedral_model<double>(spec);
    const Mat<double>& C = P.gap_matrix();
    const Vec<double>& d = P.gap_offsets();
    const ConstraintSet& K = spec.K;
    for (std::size_t k = 0; k < K.size(); ++k)
      for (std::size_t l = k + 1; l < K.size(); ++l) {
        if (!K.is_normal(k) || !K.is_normal(l)) continue;
        const auto a = static_cast<Eigen::Index>(k), b = static_cast<Eigen::Index>(l);
        const double det = C(a, 0) * C(b, 1) - C(a, 1) * C(b, 0);
        if (std::abs(det) <= 1e-12 * (C.row(a).norm() * C.row(b).norm())) continue;  // parallel walls
        Vec<double> q(2);
        q << (-d[a] * C(b, 1) + d[b] * C(a, 1)) / det, (-d[b] * C(a, 0) + d[a] * C(b, 0)) / det;
        const Vec<double> g = P.gaps(q);
        bool feasible = true;
        for (std::size_t m = 0; m < K.size(); ++m)
          if (K.is_normal(m)) feasible = feasible && g[static_cast<Eigen::Index>(m)] >= -1e-9 * (1 + std::abs(d[static_cast<Eigen::Index>(m)]) + q.norm());
        if (feasible) r.push_back({q[0], q[1]});
      }
  } else if (spec.configuration_box.count(spec.coordinates[0]) && spec.configuration_box.count(spec.coordinates[1])) {
    const auto& x = spec.configuration_box.at(spec.coordinates[0]);
    const auto& y = spec.configuration_box.at(spec.coordinates[1]);
    r.push_back({parse_scalar<double>(x.first), parse_scalar<double>(y.first)});
    r.push_back({parse_scalar<double>(x.second), parse_scalar<double>(y.second)});
  }
  return r;
}

/// The configuration plane of a two-coordinate model: {q : some a_k(q) < 0} shaded, each a_k = 0
/// drawn (marching squares) in its constraint's colour and labelled on its infeasible side, the path
/// coloured by mode, the events circled, each mode visited for zero time (a chain) a diamond in its
/// colour. The view is the bounding box of the path and of region_corners() padded by 25% a side, at
/// least 1 wide, then widened to the plot's aspect ratio so that both axes have the same scale.
void plane(std::ostream& o, double top, const std::vector<Point>& pts, const json& events, const ModelSpec& spec,
           const std::vector<Mode>& modes, const std::vector<Instant>& instants) {
  const ConstraintSet& K = spec.K;
  double lo[2] = {kInf, kInf}, hi[2] = {-kInf, -kInf}, w[2], c[2];
  for (const auto& p : pts)
    for (std::size_t i = 0; i < 2; ++i)
      if (std::isfinite(p.q.at(i))) lo[i] = std::min(lo[i], p.q[i]), hi[i] = std::max(hi[i], p.q[i]);
  for (const auto& v : region_corners(spec))
    for (std::size_t i = 0; i < 2; ++i) lo[i] = std::min(lo[i], v[i]), hi[i] = std::max(hi[i], v[i]);
  for (int i = 0; i < 2; ++i) {
    if (!(lo[i] <= hi[i])) lo[i] = hi[i] = 0;  // no finite point
    c[i] = (lo[i] + hi[i]) / 2, w[i] = std::max(1.0, 1.5 * (hi[i] - lo[i]));
  }
  const double scale = std::min(kPlotW / w[0], kPlaneH / w[1]);
  w[0] = kPlotW / scale, w[1] = kPlaneH / scale;
  title(o, top, "configuration plane");
  top += 20;
  const Frame f{kLeft, top, kPlotW, kPlaneH, c[0] - w[0] / 2, c[0] + w[0] / 2, c[1] - w[1] / 2, c[1] + w[1] / 2};
  axes(o, f, spec.coordinates[0], spec.coordinates[1]);

  const ExpressionModel<double> model(spec);
  std::vector<std::size_t> normals;
  for (std::size_t k = 0; k < K.size(); ++k)
    if (K.is_normal(k)) normals.push_back(k);
  const auto gaps = [&](double x, double y) {
    Vec<double> q(2);
    q << x, y;
    try {
      return Vec<double>(model.gaps(q));
    } catch (const Error&) {  // a gap undefined at this point of the plane: left blank
      return Vec<double>(Vec<double>::Constant(static_cast<Eigen::Index>(K.size()), kNaN));
    }
  };
  const int nx = static_cast<int>(kPlotW / kCell), ny = static_cast<int>(kPlaneH / kCell);
  const double dx = w[0] / nx, dy = w[1] / ny, cw = kPlotW / nx, ch = kPlaneH / ny;
  // Shading: a cell is infeasible when some gap is negative at its centre; runs of a row are one rect.
  o << "<g fill=\"#d9d9d9\" shape-rendering=\"crispEdges\">\n";
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0, start = -1; ix <= nx; ++ix) {
      bool out = false;
      if (ix < nx) {
        const Vec<double> g = gaps(f.x0 + (ix + 0.5) * dx, f.y0 + (iy + 0.5) * dy);
        for (std::size_t k : normals) out = out || g[static_cast<Eigen::Index>(k)] < 0;
      }
      if (out && start < 0) start = ix;
      if (!out && start >= 0) {
        o << "<rect x=\"" << px(kLeft + start * cw) << "\" y=\"" << px(top + (ny - 1 - iy) * ch) << "\" width=\"" << px((ix - start) * cw)
          << "\" height=\"" << px(ch) << "\"/>\n";
        start = -1;
      }
    }
  }
  o << "</g>\n";
  // Level sets a_k = 0 by marching squares on the grid's nodes.
  std::vector<Vec<double>> node(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  for (int iy = 0; iy <= ny; ++iy)
    for (int ix = 0; ix <= nx; ++ix) node[static_cast<std::size_t>(iy * (nx + 1) + ix)] = gaps(f.x0 + ix * dx, f.y0 + iy * dy);
  for (std::size_t k : normals) {
    const auto at = [&](int ix, int iy) { return node[static_cast<std::size_t>(iy * (nx + 1) + ix)][static_cast<Eigen::Index>(k)]; };
    std::string d;
    XY label{kNaN, kNaN};
    double best = -1;  // the label goes at the crossing farthest from the frame, in both directions
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const int cx[4] = {ix, ix + 1, ix + 1, ix}, cy[4] = {iy, iy, iy + 1, iy + 1};
        std::vector<XY> cross;
        for (int e = 0; e < 4; ++e) {
          const double a = at(cx[e], cy[e]), b = at(cx[(e + 1) % 4], cy[(e + 1) % 4]);
          if (!std::isfinite(a) || !std::isfinite(b) || (a < 0) == (b < 0)) continue;
          const double s = a / (a - b);
          cross.emplace_back(f.x0 + (cx[e] + s * (cx[(e + 1) % 4] - cx[e])) * dx, f.y0 + (cy[e] + s * (cy[(e + 1) % 4] - cy[e])) * dy);
        }
        for (std::size_t i = 0; i + 1 < cross.size(); i += 2)
          d += " M" + px(f.X(cross[i].first)) + " " + px(f.Y(cross[i].second)) + " L" + px(f.X(cross[i + 1].first)) + " " + px(f.Y(cross[i + 1].second));
        for (const auto& [x, y] : cross) {
          const double margin = std::min(f.X(x) - f.left, f.left + f.width - f.X(x)) + std::min(f.Y(y) - f.top, f.top + f.height - f.Y(y));
          if (margin > best) best = margin, label = {x, y};
        }
      }
    }
    if (d.empty()) continue;
    o << "<path d=\"" << d.substr(1) << "\" fill=\"none\" stroke=\"" << constraint_colour(k) << "\" stroke-width=\"1.5\"/>\n";  // solid: a dash would restart in every cell
    const auto ki = static_cast<Eigen::Index>(k);
    const double gx = gaps(label.first + dx, label.second)[ki] - gaps(label.first - dx, label.second)[ki];
    const double gy = gaps(label.first, label.second + dy)[ki] - gaps(label.first, label.second - dy)[ki];
    const double norm = std::hypot(gx, gy) > 0 ? std::hypot(gx, gy) : 1;
    double lx = f.X(label.first) - 11 * gx / norm, ly = f.Y(label.second) + 11 * gy / norm;  // on the infeasible side…
    if (lx < f.left + 8 || lx > f.left + f.width - 8 || ly < f.top + 8 || ly > f.top + f.height - 8)
      lx = f.X(label.first) + 11 * gx / norm, ly = f.Y(label.second) - 11 * gy / norm;  // …unless that leaves the frame
    o << "<text x=\"" << px(lx) << "\" y=\"" << px(ly + 4)
      << "\" text-anchor=\"middle\" font-size=\"12\" font-style=\"italic\" fill=\"" << constraint_colour(k) << "\">a<tspan font-size=\"9\" dy=\"3\">"
      << esc(K[k].name) << "</tspan></text>\n";
  }
  // The path: one polyline per arc (run of equal j), continued to the next arc's first point.
  for (std::size_t b = 0, e = 0; b < pts.size(); b = e) {
    while (e < pts.size() && pts[e].j == pts[b].j) ++e;
    std::vector<XY> arc;
    for (std::size_t i = b; i < std::min(e + 1, pts.size()); ++i) arc.emplace_back(pts[i].q[0], pts[i].q[1]);
    polyline(o, f, arc, mode_colour(modes, pts[b].mode), 2);
  }
  if (!pts.empty())
    o << "<circle cx=\"" << px(f.X(pts[0].q[0])) << "\" cy=\"" << px(f.Y(pts[0].q[1])) << "\" r=\"3.5\" fill=\"#000\"/>\n";
  for (const auto& e : events)
    if (e.contains("q") && e["q"].size() == 2)
      o << "<circle cx=\"" << px(f.X(num(e["q"][0]))) << "\" cy=\"" << px(f.Y(num(e["q"][1]))) << "\" r=\"4\" fill=\"white\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
  for (const auto& x : instants)
    if (x.q.size() == 2) diamond(o, f.X(x.q[0]), f.Y(x.q[1]), 6, mode_colour(modes, x.mode));
  std::vector<Entry> entries;
  for (std::size_t i = 0; i < modes.size(); ++i) entries.push_back({"mode " + K.label(modes[i]), colour(i)});
  entries.push_back({"start", "#000", '.'});
  entries.push_back({"event", "#000", 'o'});
  std::vector<Mode> marked;
  for (const auto& x : instants)
    if (std::find(marked.begin(), marked.end(), x.mode) == marked.end())
      marked.push_back(x.mode), entries.push_back({"mode " + K.label(x.mode) + " for zero time", mode_colour(modes, x.mode), 'v'});
  entries.push_back({"some a_k < 0", "#d9d9d9", 'b'});
  legend(o, kLeft + kPlotW + 20, top, "path", entries);
}

/// A series of a time plot: (t, value) points, NaN values breaking the line.
struct Series {
  std::string label, colour, dash;
  std::vector<XY> pts;
};

/// A time plot of the series, with every event time as a dashed vertical line and each mode visited
/// for zero time a diamond in its colour on the frame's top edge, labelled.
void time_panel(std::ostream& o, double top, const std::string& title, const std::string& yname, const std::vector<Series>& series,
                const std::vector<double>& event_times, double t0, double t1, const std::vector<Mode>& modes,
                const std::vector<Instant>& instants, const ConstraintSet& K) {
  double lo = 0, hi = 0;
  for (const auto& s : series)
    for (const auto& [t, v] : s.pts)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi - lo < 1e-12) lo -= 1, hi += 1;
  const double pad = 0.05 * (hi - lo);
  const Frame f{kLeft, top + 20, kPlotW, kTimeH, t0, t1, lo - pad, hi + pad};
  svg::title(o, top, title);
  axes(o, f, "t", yname);
  double last = -kInf;  // one line per pixel column: a chain at one instant is one line
  for (double t : event_times) {
    if (!std::isfinite(t) || std::abs(f.X(t) - last) < 1) continue;
    last = f.X(t);
    o << "<line x1=\"" << px(last) << "\" y1=\"" << px(f.top) << "\" x2=\"" << px(last) << "\" y2=\"" << px(f.top + f.height)
      << "\" stroke=\"#888\" stroke-width=\"1\" stroke-dasharray=\"4,3\"/>\n";
  }
  if (lo < 0 && hi > 0)
    o << "<line x1=\"" << px(f.left) << "\" y1=\"" << px(f.Y(0)) << "\" x2=\"" << px(f.left + f.width) << "\" y2=\"" << px(f.Y(0)) << "\" stroke=\"#aaa\"/>\n";
  std::vector<Entry> entries;
  for (const auto& s : series) polyline(o, f, s.pts, s.colour, 1.8, s.dash), entries.push_back({s.label, s.colour, 'l', s.dash});
  if (series.empty())
    o << "<text x=\"" << px(f.left + f.width / 2) << "\" y=\"" << px(f.top + f.height / 2) << "\" text-anchor=\"middle\" font-size=\"12\" fill=\"#777\">"
      << "no contact force on any arc</text>\n";
  entries.push_back({"event", "#888", 'd'});
  double last_mark = -kInf;
  for (const auto& x : instants) {
    if (std::abs(f.X(x.t) - last_mark) < 1) continue;  // one per instant
    last_mark = f.X(x.t);
    diamond(o, last_mark, f.top, 5, mode_colour(modes, x.mode));
    std::string chain;
    for (const auto& y : instants)
      if (y.t == x.t) chain += (chain.empty() ? "" : ", ") + K.label(y.mode);
    o << "<text x=\"" << px(last_mark + 7) << "\" y=\"" << px(f.top + 14) << "\" font-size=\"10\" fill=\"#333\" stroke=\"white\" stroke-width=\"3\" "
      << "paint-order=\"stroke\">" << esc(chain + " for zero time at t = " + number(x.t)) << "</text>\n";
  }
  if (!instants.empty()) entries.push_back({"mode for zero time", "#fff", 'v'});
  legend(o, kLeft + kPlotW + 20, f.top, "constraint", entries);
}

}  // namespace

void write_svg(std::ostream& out, const nlohmann::json& simulation, const ModelSpec& spec) {
  const ConstraintSet& K = spec.K;
  const std::vector<Point> pts = points(simulation, K);
  const json events = simulation.value("events", json::array());
  const bool planar = spec.n() == 2, drawn = !spec.drawing.empty();
  const double height = kTitleH + (drawn ? kBodiesH + kPanelExtra : 0) + (planar ? kPlaneH + kPanelExtra : 0) + 2 * (kTimeH + kPanelExtra);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << height << "\" viewBox=\"0 0 " << kWidth << " "
      << height << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::string status = simulation.value("status", std::string("?"));
  if (simulation.contains("final") && simulation["final"].contains("t")) status += " at t = " + number(num(simulation["final"]["t"]));
  out << "<text x=\"" << px(kLeft) << "\" y=\"22\" font-size=\"15\" font-weight=\"bold\" fill=\"#222\">" << esc(spec.name) << ": " << esc(status)
      << ", " << events.size() << (events.size() == 1 ? " event" : " events") << "</text>\n";
  double top = kTitleH;
  if (drawn) bodies(out, top, pts, spec), top += kBodiesH + kPanelExtra;
  std::vector<Mode> modes = modes_in_order(pts);
  const std::vector<Instant> instants = instantaneous_modes(events, K);
  for (const auto& x : instants)  // a mode visited only for zero time has no point: its colour follows
    if (std::find(modes.begin(), modes.end(), x.mode) == modes.end()) modes.push_back(x.mode);
  if (planar) plane(out, top, pts, events, spec, modes, instants), top += kPlaneH + kPanelExtra;

  std::vector<double> event_times;
  for (const auto& e : events) event_times.push_back(num(e.at("t")));
  const double t0 = pts.empty() ? 0 : pts.front().t, t1 = pts.empty() ? 1 : pts.back().t;
  std::vector<Series> gaps, forces;
  for (std::size_t k = 0; k < K.size(); ++k) {
    Series g{K[k].name, constraint_colour(k), constraint_dash(k), {}}, l = g;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      g.pts.emplace_back(pts[i].t, k < pts[i].gaps.size() ? pts[i].gaps[k] : kNaN);
      if (i > 0 && pts[i].j != pts[i - 1].j) l.pts.emplace_back(pts[i].t, kNaN);  // λ may jump at an event
      l.pts.emplace_back(pts[i].t, pts[i].lambda[k]);
    }
    if (K.is_normal(k)) gaps.push_back(std::move(g));
    if (std::any_of(l.pts.begin(), l.pts.end(), [](const XY& x) { return std::isfinite(x.second); })) forces.push_back(std::move(l));
  }
  const double span = t1 > t0 ? t1 : t0 + 1;
  time_panel(out, top, "gaps a_k(q(t))", "gap", gaps, event_times, t0, span, modes, instants, K);
  time_panel(out, top + kTimeH + kPanelExtra, "contact forces λ_k(t) (absent outside the mode)", "λ", forces, event_times, t0, span, modes,
             instants, K);
  out << "</svg>\n";
}

}  // namespace rbhd
