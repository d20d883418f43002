// The SVG of `rbhd figure` (rbhd/io/figure.hpp): the plane of qd⁻ (or of u at rest) about its apex,
// each open cone filled in the colour of its answer (the mode palette of the simulate drawings) and
// labelled with the modes the guard admits; the boundary rays in their own answer's colour, thick; the
// apex as a dot in its answer's colour; each touching normal's row as an arrow with its line A_k x = 0
// dashed; outside D_I hatched. Equal scales, y up; a legend names each answer's guards G_{I,J}, its
// case and the chapter's equations.
#include "rbhd/io/figure.hpp"

#include "svg_parts.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace rbhd {

namespace {

using namespace svg;
constexpr double kPi = 3.14159265358979323846, kSide = 520, kTop = 92, kFigW = 980, kLegendX = kLeft + kSide + 30;

XY unit(const json& d) {
  const double x = num(d[0]), y = num(d[1]), n = std::hypot(x, y);
  return {x / n, y / n};
}

/// A mode's name in the chapter's notation: 12, 0, {L,Lt}; a slip added as "slide +".
std::string mode_text(const ConstraintSet& K, const json& c) {
  std::string s = K.label(K.mode(c["mode"].get<std::vector<std::string>>()));
  for (const auto& [name, v] : c["slip"].items()) s += " " + name + (v.get<int>() > 0 ? "+" : "−");
  return s;
}

/// The answer's label: the modes the guard admits, "|" between several, ∅ for none.
std::string label(const ConstraintSet& K, const json& answer) {
  std::string s;
  for (const auto& c : answer["admissible"]) s += (s.empty() ? "" : " | ") + mode_text(K, c);
  return s.empty() ? "∅" : s;
}

/// "A" with subscript k and superscript ᵀ (input plane: "A_k M⁻¹G").
std::string row_name(const std::string& k, bool input) {
  return "A<tspan font-size=\"9\" dy=\"3\">" + esc(k) + "</tspan><tspan dy=\"-3\">" + (input ? " M⁻¹G" : "") + "</tspan>";
}

std::string axis_name(const std::string& name, bool input) {
  if (input) return name;
  return name.size() == 1 ? name + "\u0307⁻" : "qd⁻ " + name;  // ẋ⁻ for one-letter coordinates
}

std::string point_text(const json& v) {
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + (v[i].is_string() ? v[i].get<std::string>() : v[i].dump());
  return s + ")";
}

/// A scope in braces: {14}, {L,Lt}, {}.
std::string set_text(const ConstraintSet& K, const json& names) {
  if (names.empty()) return "{}";
  const std::string l = K.label(K.mode(names.get<std::vector<std::string>>()));
  return l.front() == '{' ? l : "{" + l + "}";
}

void text(std::ostream& o, double x, double y, const std::string& s, const char* extra = "") {
  o << "<text x=\"" << px(x) << "\" y=\"" << px(y) << "\"" << extra << ">" << s << "</text>\n";
}

}  // namespace

void write_figure_svg(std::ostream& out, const json& fig, const ModelSpec& spec) {
  const ConstraintSet& K = spec.K;
  const bool input = fig["kind"] == "input";
  const Mode I = K.mode(fig["mode"].get<std::vector<std::string>>());
  const std::string Il = K.label(I);
  const json& answers = fig["answers"];
  // Colours by the modes admitted (the same modes, the same colour, whatever the case), in order of
  // first appearance; where each answer occurs: in a cone (c), on a ray (r), at the apex (a).
  std::vector<std::string> names;
  std::vector<std::size_t> hue;
  for (const auto& a : answers) {
    const std::string l = label(K, a);
    const auto at = std::find(names.begin(), names.end(), l);
    hue.push_back(static_cast<std::size_t>(at - names.begin()));
    if (at == names.end()) names.push_back(l);
  }
  std::vector<std::string> where(answers.size());
  for (const auto& it : fig["items"]) where[it["answer"].get<std::size_t>()] += it["type"] == "cone" ? 'c' : 'r';
  where[fig["origin"]["answer"].get<std::size_t>()] += 'a';
  const auto paint = [&](std::size_t answer) { return colour(hue[answer]); };
  const double ax = num(fig["apex"][0]), ay = num(fig["apex"][1]);
  const double s = input ? std::max(1.0, 0.8 * std::max(std::abs(ax), std::abs(ay))) : 1.0;
  const Frame f{kLeft, kTop, kSide, kSide, ax - 1.25 * s, ax + 1.25 * s, ay - 1.25 * s, ay + 1.25 * s};
  const double height = kTop + kSide + 90;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kFigW << "\" height=\"" << height << "\" viewBox=\"0 0 " << kFigW << " " << height
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<defs><clipPath id=\"plot\"><rect x=\"" << px(f.left) << "\" y=\"" << px(f.top) << "\" width=\"" << px(kSide) << "\" height=\"" << px(kSide)
      << "\"/></clipPath><pattern id=\"hatch\" width=\"8\" height=\"8\" patternUnits=\"userSpaceOnUse\" patternTransform=\"rotate(45)\">"
      << "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" stroke=\"#bbb\" stroke-width=\"2\"/></pattern>"
      << "<marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"8\" markerHeight=\"8\" orient=\"auto-start-reverse\">"
      << "<path d=\"M0 0 L10 5 L0 10 z\" fill=\"#222\"/></marker></defs>\n";
  const std::string what = input ? "which u at rest (qd = 0) give which mode" : "which qd⁻ go to which mode";
  text(out, kLeft, 24, esc(spec.name) + ": the guard of mode " + esc(Il) + " at q = " + esc(point_text(fig["q"])) + ": " + what,
       " font-size=\"15\" font-weight=\"bold\" fill=\"#222\"");
  text(out, kLeft, 44,
       esc((input || fig["u"].empty() ? std::string("") : "u = " + point_text(fig["u"]) + ", ") + "touching " + set_text(K, fig["touching"]) +
           "; each region is labelled with the modes the guard (5) admits there (rational, exact)"),
       " font-size=\"12\" fill=\"#333\"");
  text(out, kLeft, 62,
       esc(input ? "the regions are cones about u₀ = " + point_text(fig["apex"]) + ", where the force Y₀ + G u is zero; boundary rays drawn thick"
                 : std::string("the regions are cones: qd⁻ and 2 qd⁻ have the same answer; boundary rays drawn thick in their own answer's colour")),
       " font-size=\"12\" fill=\"#333\"");
  axes(out, f, axis_name(fig["plane"][0].get<std::string>(), input), axis_name(fig["plane"][1].get<std::string>(), input));

  const double R = 2 * s;  // past the frame's corners: the wedges are clipped to it
  const auto Xd = [&](double r, double th) { return f.X(ax + r * std::cos(th)); };
  const auto Yd = [&](double r, double th) { return f.Y(ay + r * std::sin(th)); };
  const auto X = [&](double r, double th) { return px(Xd(r, th)); };
  const auto Y = [&](double r, double th) { return px(Yd(r, th)); };
  const json& items = fig["items"];
  const auto answer_of = [&](const json& it) { return it["answer"].get<std::size_t>(); };
  std::string labels;
  out << "<g clip-path=\"url(#plot)\">\n";
  if (fig["domain"] != "plane")
    out << "<rect x=\"" << px(f.left) << "\" y=\"" << px(f.top) << "\" width=\"" << px(kSide) << "\" height=\"" << px(kSide) << "\" fill=\"url(#hatch)\"/>\n";
  for (const auto& it : items) {
    if (it["type"] != "cone") continue;
    const auto [fx, fy] = unit(it["from"]);
    const auto [tx, ty] = unit(it["to"]);
    const double a = std::atan2(fy, fx);
    double b = std::atan2(ty, tx);
    while (b <= a + 1e-12) b += 2 * kPi;
    std::string d = "M" + px(f.X(ax)) + " " + px(f.Y(ay));
    for (int i = 0, n = static_cast<int>(std::ceil((b - a) / 0.02)); i <= n; ++i) d += " L" + X(R, a + (b - a) * i / n) + " " + Y(R, a + (b - a) * i / n);
    out << "<path d=\"" << d << " z\" fill=\"" << paint(answer_of(it)) << "\" fill-opacity=\"0.28\"/>\n";
    const double mid = (a + b) / 2;
    // Farther out in a narrow cone (past the rays' own labels at 0.8) or along a normal's arrow and name.
    bool crowded = false;
    for (const auto& n : fig["normals"]) {
      const auto [nx, ny] = unit(n["direction"]);
      crowded = crowded || std::abs(std::remainder(mid - std::atan2(ny, nx), 2 * kPi)) < 0.45;
    }
    const double r = (b - a) < 0.6 ? 1.12 * s : crowded ? 0.95 * s : 0.62 * s;
    labels += "<text x=\"" + X(r, mid) + "\" y=\"" + px(Yd(r, mid) + 5) + "\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\" fill=\"" +
              paint(answer_of(it)) + "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" + esc(label(K, answers[answer_of(it)])) +
              (it["constant"].get<bool>() ? "" : " (not constant)") + "</text>\n";
  }
  for (const auto& n : fig["normals"]) {  // the line A_k x = 0, dashed
    const auto [nx, ny] = unit(n["direction"]);
    out << "<line x1=\"" << X(R, std::atan2(nx, -ny)) << "\" y1=\"" << Y(R, std::atan2(nx, -ny)) << "\" x2=\"" << X(R, std::atan2(-nx, ny)) << "\" y2=\""
        << Y(R, std::atan2(-nx, ny)) << "\" stroke=\"#666\" stroke-width=\"1\" stroke-dasharray=\"5,4\"/>\n";
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    const json& it = items[i];
    if (it["type"] != "ray") continue;
    const auto [dx, dy] = unit(it["direction"]);
    const double th = std::atan2(dy, dx);
    out << "<line x1=\"" << px(f.X(ax)) << "\" y1=\"" << px(f.Y(ay)) << "\" x2=\"" << X(R, th) << "\" y2=\"" << Y(R, th) << "\" stroke=\""
        << paint(answer_of(it)) << "\" stroke-width=\"4\"/>\n";
    const std::size_t prev = answer_of(items[(i + items.size() - 1) % items.size()]), next = answer_of(items[(i + 1) % items.size()]);
    if (fig["domain"] != "plane" || (prev != answer_of(it) && next != answer_of(it)))  // a ray with an answer of its own
      labels += "<text x=\"" + px(Xd(0.8 * s, th) - 11 * std::sin(th)) + "\" y=\"" + px(Yd(0.8 * s, th) - 11 * std::cos(th) + 4) + "\" text-anchor=\"middle\" font-size=\"12\" font-weight=\"bold\" fill=\"" +
                paint(answer_of(it)) + "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" + esc(label(K, answers[answer_of(it)])) + "</text>\n";
  }
  out << "</g>\n";
  for (const auto& n : fig["normals"]) {
    const auto [nx, ny] = unit(n["direction"]);
    const double th = std::atan2(ny, nx);
    out << "<line x1=\"" << px(f.X(ax)) << "\" y1=\"" << px(f.Y(ay)) << "\" x2=\"" << X(0.45 * s, th) << "\" y2=\"" << Y(0.45 * s, th)
        << "\" stroke=\"#222\" stroke-width=\"1.6\" marker-end=\"url(#arrow)\"/>\n";
    out << "<text x=\"" << X(0.53 * s, th) << "\" y=\"" << px(Yd(0.53 * s, th) + 4) << "\" text-anchor=\"middle\" font-size=\"12\" font-style=\"italic\" fill=\"#222\" "
        << "stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" << row_name(n["constraint"].get<std::string>(), input) << "</text>\n";
  }
  const std::size_t o = fig["origin"]["answer"].get<std::size_t>();
  out << "<circle cx=\"" << px(f.X(ax)) << "\" cy=\"" << px(f.Y(ay)) << "\" r=\"5\" fill=\"" << paint(o) << "\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
  out << "<text x=\"" << px(f.X(ax) + 8) << "\" y=\"" << px(f.Y(ay) - 8) << "\" font-size=\"12\" font-weight=\"bold\" fill=\"" << paint(o)
      << "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\">" << esc(label(K, answers[o])) << "</text>\n" << labels;

  // The legend: each answer, its case and scope, the guards it is in, the chapter's equations.
  double y = kTop + 10;
  text(out, kLegendX, y, "answers of the guard", " font-size=\"12\" font-weight=\"bold\" fill=\"#333\"");
  y += 20;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const json& a = answers[i];
    const bool iv = a["case"] == "impulsive";
    std::string guards;
    for (const auto& c : a["admissible"])
      guards += (guards.empty() ? "" : ", ") + (K.mode(c["mode"].get<std::vector<std::string>>()) == I ? "stays in " + Il : "G_{" + Il + "," + mode_text(K, c) + "}");
    const std::string& w = where[i];
    if (w.find('c') != std::string::npos)  // a cone's box, a ray's thick line, the apex's dot
      out << "<rect x=\"" << px(kLegendX) << "\" y=\"" << px(y - 10) << "\" width=\"16\" height=\"12\" fill=\"" << paint(i)
          << "\" fill-opacity=\"0.5\" stroke=\"" << paint(i) << "\"/>\n";
    else if (w.find('r') != std::string::npos)
      out << "<line x1=\"" << px(kLegendX) << "\" y1=\"" << px(y - 4) << "\" x2=\"" << px(kLegendX + 16) << "\" y2=\"" << px(y - 4) << "\" stroke=\""
          << paint(i) << "\" stroke-width=\"4\"/>\n";
    else
      out << "<circle cx=\"" << px(kLegendX + 8) << "\" cy=\"" << px(y - 4) << "\" r=\"5\" fill=\"" << paint(i) << "\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
    const std::string place = w.find('c') != std::string::npos ? "" : w.find('r') != std::string::npos ? ", on a ray" : ", at the apex only";
    text(out, kLegendX + 24, y, esc(label(K, a)) + "  <tspan font-weight=\"normal\" fill=\"#333\">" + esc(a["case"].get<std::string>() + place) + "</tspan>",
         (" font-size=\"12\" font-weight=\"bold\" fill=\"" + std::string(paint(i)) + "\"").c_str());
    const bool stays = a["stays"].get<bool>(), outlet = a["outlet"].get<bool>();
    text(out, kLegendX + 24, y + 15,
         esc((guards.empty() ? "no admissible mode" : guards) +
             (outlet ? "; in the outlet (8)" : stays ? "" : "; " + Il + " not admissible, yet not in the outlet (8)")),
         " font-size=\"11\" fill=\"#333\"");
    text(out, kLegendX + 24, y + 29, esc("(5) with scope " + set_text(K, a["scope"]) + (iv ? " by (6); qd⁺, P̂ by (9)" : " by (7); q̈, λ by (4)")),
         " font-size=\"11\" fill=\"#666\"");
    y += 48;
  }
  y += 6;
  out << "<line x1=\"" << px(kLegendX) << "\" y1=\"" << px(y) << "\" x2=\"" << px(kLegendX + 22) << "\" y2=\"" << px(y) << "\" stroke=\"#222\" stroke-width=\"1.6\" marker-end=\"url(#arrow)\"/>\n";
  text(out, kLegendX + 30, y + 4, esc(input ? "the row A_k M⁻¹G of a touching wall k: A_k q̈ > 0 leaves it" : "the row A_k of a touching wall k: A_k qd⁻ < 0 impacts it"),
       " font-size=\"11\" fill=\"#333\"");
  y += 18;
  out << "<line x1=\"" << px(kLegendX) << "\" y1=\"" << px(y) << "\" x2=\"" << px(kLegendX + 22) << "\" y2=\"" << px(y) << "\" stroke=\"#666\" stroke-dasharray=\"5,4\"/>\n";
  text(out, kLegendX + 30, y + 4, esc(input ? "A_k M⁻¹G u = 0" : "A_k qd⁻ = 0: the case and the scope change, (6), (7)"), " font-size=\"11\" fill=\"#333\"");
  y += 18;
  out << "<circle cx=\"" << px(kLegendX + 11) << "\" cy=\"" << px(y) << "\" r=\"4\" fill=\"#fff\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
  text(out, kLegendX + 30, y + 4, esc(input ? "u = u₀: no force (the apex)" : "qd⁻ = 0 (the apex)"), " font-size=\"11\" fill=\"#333\"");
  if (fig["domain"] != "plane") {
    y += 18;
    out << "<rect x=\"" << px(kLegendX + 3) << "\" y=\"" << px(y - 6) << "\" width=\"16\" height=\"12\" fill=\"url(#hatch)\" stroke=\"#999\"/>\n";
    text(out, kLegendX + 30, y + 4, esc("not in D_" + Il + " (3): A_" + Il + " qd⁻ ≠ 0"), " font-size=\"11\" fill=\"#333\"");
  }
  text(out, kLeft, kTop + kSide + 56,
       esc("Each open cone's answer is rbhd guard's (rational) at an interior direction, checked at three directions; every"),
       " font-size=\"11\" fill=\"#555\"");
  text(out, kLeft, kTop + kSide + 70,
       esc("condition of (5) is linear in " + std::string(input ? "the force M⁻¹f" : "qd⁻") + ", so it changes sign only on lines through the apex: the rays drawn."),
       " font-size=\"11\" fill=\"#555\"");
  out << "</svg>\n";
}

}  // namespace rbhd
