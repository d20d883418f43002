// The pieces the SVG files share (src/svg.cpp, the plots of a `simulate` answer; src/svg_bodies.cpp,
// its strobe of the model's drawing): pixel text, a frame with equal or free scales, axes, legends,
// paths, the mode palette, and the dense output points of the answer read in double.
#pragma once

#include "rbhd/core/constraints.hpp"
#include "rbhd/io/model_file.hpp"

#include <nlohmann/json.hpp>

#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace rbhd::svg {

using json = nlohmann::json;
using XY = std::pair<double, double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN(), kInf = std::numeric_limits<double>::infinity();
constexpr double kWidth = 800, kLeft = 70, kPlotW = 560;  // the legend sits right of the plot area
constexpr double kTitleH = 40, kBodiesH = 320;
constexpr double kPanelExtra = 20 + 60;  // a panel: its title, the plot area, the axis labels and a gap

/// The i-th colour of the modes' ten-colour palette (paths, strobe, the regions of a figure).
const char* colour(std::size_t i);
/// The k-th colour of the constraints' palette (gaps, forces, the level sets a_k = 0): darker hues
/// and greys, none of them a mode's colour, so that mode 1 and constraint 1 never look alike.
const char* constraint_colour(std::size_t k);
/// The k-th constraint's dash pattern (SVG stroke-dasharray; "" for solid): solid, dashed, dotted,
/// dash-dot, repeating. With constraint_colour it tells constraints apart from modes, whose paths are
/// solid and bright.
const char* constraint_dash(std::size_t k);
/// A number for people: four significant digits, trailing zeros dropped, never "-0".
std::string number(double v);
/// A JSON number, or a number written as a string (all digits in mp50/mp100, "p/q"); null → NaN.
double num(const json& x);
/// Text made safe for XML character data and attribute values.
std::string esc(const std::string& s);
/// A pixel coordinate: one decimal is plenty.
std::string px(double v);

/// A plot area in pixels (left, top, width, height) showing the data box [x0, x1] × [y0, y1], y up.
struct Frame {
  double left, top, width, height, x0, x1, y0, y1;
  double X(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double Y(double y) const { return top + (y1 - y) / (y1 - y0) * height; }
};
/// The frame of `width` × `height` pixels at (left, top) showing [lo, hi] (per axis, the data's
/// bounding box) padded by `pad` of its larger side, then widened so both axes have the same scale.
Frame equal_scales(double left, double top, double width, double height, const double lo[2], const double hi[2], double pad);

/// Grid lines and labels at about six "nice" ticks, the frame and the axis names.
void axes(std::ostream& o, const Frame& f, const std::string& xname, const std::string& yname);

/// One legend row: its symbol ('l' line, 'd' dashed line, 'b' box, 'o' circle, '.' dot, 'v' diamond) and colour.
struct Entry {
  std::string label, colour;
  char symbol = 'l';
  std::string dash = "";  ///< a line's dash pattern ('l')
};
void legend(std::ostream& o, double x, double y, const std::string& title, const std::vector<Entry>& entries);

/// A path through the finite points; a non-finite point breaks the line (an isolated point is a dot).
void polyline(std::ostream& o, const Frame& f, const std::vector<XY>& pts, const std::string& colour, double width,
              const std::string& dash = "");

/// A panel's bold title at height `top`.
void title(std::ostream& o, double top, const std::string& text);

/// One dense output point, in double; λ is NaN for a constraint not in the mode.
struct Point {
  double t;
  std::size_t j;
  Mode mode;
  std::vector<double> q, gaps, lambda;
};
std::vector<Point> points(const json& simulation, const ConstraintSet& K);
/// The modes of the points in order of first appearance: mode i is drawn in colour(i) in every panel.
std::vector<Mode> modes_in_order(const std::vector<Point>& pts);
/// colour(i) of the mode i of modes_in_order.
const char* mode_colour(const std::vector<Mode>& modes, Mode m);

/// A mode visited for zero time: entered by an event and left by the next one at the same instant
/// (a chain, docs/conventions.md §6), e.g. an impact into {3} and at once liftoff to {}.
struct Instant {
  Mode mode;
  double t;
  std::vector<double> q;
};
std::vector<Instant> instantaneous_modes(const json& events, const ConstraintSet& K);
/// A diamond at pixel (x, y) in `fill`, outlined in black.
void diamond(std::ostream& o, double x, double y, double r, const std::string& fill);

/// The strobe of the model's drawing (src/svg_bodies.cpp), a panel of kBodiesH + kPanelExtra pixels
/// from `top`. Precondition: !spec.drawing.empty().
void bodies(std::ostream& o, double top, const std::vector<Point>& pts, const ModelSpec& spec);

}  // namespace rbhd::svg
