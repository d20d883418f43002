// The partition of the plane of qd⁻ (or of u at rest) by a guard at a corner (rbhd/io/figure.hpp):
// the boundary lines of every condition of (5), exact in rational, and the guard asked on each cone
// and ray between them.
#include "rbhd/io/figure.hpp"

#include "rbhd/core/error.hpp"
#include "rbhd/io/expression_model.hpp"
#include "rbhd/io/operations.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace rbhd {

namespace {

using json = nlohmann::json;
using R = rational;
using Row = Eigen::Matrix<R, 1, 2>;

struct Dir {
  R x, y;
};
R cross(const Dir& a, const Dir& b) { return a.x * b.y - a.y * b.x; }
int half(const Dir& d) { return d.y > 0 || (d.y == 0 && d.x > 0) ? 0 : 1; }
/// Counter-clockwise order of directions from the positive x axis, exactly.
bool before(const Dir& a, const Dir& b) { return half(a) != half(b) ? half(a) < half(b) : cross(a, b) > 0; }
bool same(const Dir& a, const Dir& b) { return half(a) == half(b) && cross(a, b) == 0; }
Dir operator+(const Dir& a, const Dir& b) { return {a.x + b.x, a.y + b.y}; }
Dir operator*(int k, const Dir& a) { return {R(k) * a.x, R(k) * a.y}; }

/// The primitive integer vector along d (d ≠ 0), for text people read: (1, 2), not (1/4, 1/2).
Dir primitive(const Dir& d) {
  using boost::multiprecision::cpp_int;
  const cpp_int l = boost::multiprecision::lcm(denominator(d.x), denominator(d.y));
  const cpp_int a = numerator(d.x) * (l / denominator(d.x)), b = numerator(d.y) * (l / denominator(d.y));
  const cpp_int g = boost::multiprecision::gcd(abs(a), abs(b));
  return {R(cpp_int(a / g)), R(cpp_int(b / g))};
}

json text(const Dir& d) { return json::array({to_string(d.x), to_string(d.y)}); }

/// The rows ℓ (in x) of every condition of (5) of every candidate (J, s) (|J| ≤ 2 = n) whose contact matrix
/// A_J M⁻¹ B_J is invertible: with W = A_J M⁻¹ B_J, the impulse (or force) −W⁻¹ A_J x and the
/// velocity (or acceleration) x + M⁻¹ B_J (−W⁻¹ A_J x) (docs/conventions.md §2, §4). A candidate whose
/// matrix is singular has a set of solutions; its boundaries are not listed, and the samples' check
/// (figure()) is what would show them.
std::vector<Row> condition_rows(const PolyhedralModel<R>& P, const std::vector<std::size_t>& rows, const Mat<R>& Minv) {
  const ConstraintSet& K = P.constraints();
  const Mat<R>& A = P.gap_matrix();
  std::vector<Row> out;
  for (std::size_t r : rows) out.push_back(A.row(static_cast<Eigen::Index>(r)));  // the case and the scope: A_i x = 0
  const std::size_t c = rows.size();
  for (std::size_t p = 0; p < c * c; ++p) {  // J = {rows[i], rows[j]}, i ≤ j: with n = 2 a larger J has W singular
    const std::size_t i = p / c, j = p % c;
    if (j < i) continue;
    std::vector<std::size_t> J{rows[i]}, sliding;
    if (j > i) J.push_back(rows[j]);
    const auto in_J = [&](std::size_t k) { return std::find(J.begin(), J.end(), k) != J.end(); };
    if (std::any_of(J.begin(), J.end(), [&](std::size_t k) { return !in_J(K.alpha(k)); })) continue;  // α(J) ⊆ J
    for (std::size_t r : rows)
      if (!K.is_normal(r) && !in_J(r) && in_J(K.alpha(r))) sliding.push_back(r);
    RBHD_THROW_UNLESS(sliding.size() <= 16, "not_supported", "figure: " << sliding.size() << " sliding rows at one contact set: too many slip signs");
    const auto m = static_cast<Eigen::Index>(J.size());
    Mat<R> AJ(m, 2);
    for (Eigen::Index j = 0; j < m; ++j) AJ.row(j) = A.row(static_cast<Eigen::Index>(J[static_cast<std::size_t>(j)]));
    for (std::uint64_t signs = 0; signs < (std::uint64_t{1} << sliding.size()); ++signs) {
      Mat<R> B = AJ.transpose();
      if (P.sliding_friction() == SlidingFriction::coulomb)
        for (std::size_t s = 0; s < sliding.size(); ++s) {
          const std::size_t i = sliding[s];
          const auto col = static_cast<Eigen::Index>(std::find(J.begin(), J.end(), K.alpha(i)) - J.begin());
          const R sign = ((signs >> s) & 1u) ? R(-1) : R(1);
          B.col(col) -= (P.friction(i) * sign) * A.row(static_cast<Eigen::Index>(i)).transpose();
        }
      const Mat<R> W = AJ * Minv * B;
      Mat<R> Winv(m, m);
      if (m == 1) {
        if (W(0, 0) == 0) continue;
        Winv(0, 0) = R(R(1) / W(0, 0));
      } else {
        const R det = W(0, 0) * W(1, 1) - W(0, 1) * W(1, 0);
        if (det == 0) continue;
        Winv << R(W(1, 1) / det), R(-W(0, 1) / det), R(-W(1, 0) / det), R(W(0, 0) / det);
      }
      const Mat<R> LP = -(Winv * AJ);
      const Mat<R> Lplus = Mat<R>::Identity(2, 2) + Minv * B * LP;
      for (Eigen::Index j = 0; j < m; ++j) {
        const std::size_t k = J[static_cast<std::size_t>(j)];
        if (K.is_normal(k)) {
          out.push_back(LP.row(j));  // U_k = the normal impulse or force
        } else {                     // U_i = μ_i x_α(i) − |x_i|: two lines
          const auto a = static_cast<Eigen::Index>(std::find(J.begin(), J.end(), K.alpha(k)) - J.begin());
          out.push_back(P.friction(k) * LP.row(a) - LP.row(j));
          out.push_back(P.friction(k) * LP.row(a) + LP.row(j));
        }
      }
      for (std::size_t r : rows)
        if (!in_J(r)) out.push_back(A.row(static_cast<Eigen::Index>(r)) * Lplus);  // A_k qd⁺ or A_k q̈ (+ Ȧ qd = 0)
    }
  }
  return out;
}

/// What of the guard's answer a region shows: the case, the scope and the admissible (J, s).
json summary(const json& a) {
  json adm = json::array();
  for (const auto& c : a["admissible"]) adm.push_back({{"mode", c["mode"]}, {"slip", c["slip"]}});
  return {{"case", a["case"]}, {"scope", a["scope"]}, {"admissible", adm}, {"stays", a["stays"]}, {"next", a["next"]}, {"outlet", a["outlet"]}};
}

}  // namespace

json figure(Oracle& oracle, const json& request) {
  const ModelSpec& spec = oracle.spec();
  const std::string kind = request.value("kind", std::string());
  RBHD_THROW_UNLESS(kind == "velocity" || kind == "input", "usage", "figure: the kind is velocity or input, not '" << kind << "'");
  RBHD_THROW_UNLESS(spec.n() == 2, "not_supported",
                    "figure: the model has " << spec.n() << " coordinates; the figures are of planar models (2 coordinates), "
                                             "whose velocities and inputs form a plane");
  RBHD_THROW_UNLESS(spec.polyhedral(), "not_supported",
                    "figure: the model is not polyhedral (a curved gap, a mass matrix or force depending on the state): its "
                    "guard's regions are not cones bounded by lines, which is what the figure draws");
  const PolyhedralModel<R> P = polyhedral_model<R>(spec);
  const ConstraintSet& K = P.constraints();
  const Mode I = K.mode(request.at("mode").get<std::vector<std::string>>());
  Vec<R> q(2);
  RBHD_THROW_UNLESS(request.at("q").size() == 2, "dimension_mismatch", "figure: q has " << request["q"].size() << " entries, the model 2");
  for (Eigen::Index i = 0; i < 2; ++i) {
    const json& x = request["q"][static_cast<std::size_t>(i)];
    q[i] = parse_scalar<R>(x.is_string() ? x.get<std::string>() : x.dump());
  }
  const Mat<R> Minv = P.mass_inverse(q);
  const Vec<R> gaps = P.gaps(q);
  std::vector<std::size_t> rows;  // every row whose normal touches: the impulsive scope (6), and the scope at rest (7)
  json touching = json::array();
  for (std::size_t k = 0; k < K.size(); ++k)
    if (gaps[static_cast<Eigen::Index>(K.alpha(k))] == 0) {
      rows.push_back(k);
      if (K.is_normal(k)) touching.push_back(K[k].name);
    }

  // The plane: x = T (v − apex) with v the plane's point (qd⁻, or u).
  Mat<R> T = Mat<R>::Identity(2, 2);
  Dir apex{R(0), R(0)};
  json u = request.value("u", json::array());
  if (kind == "input") {
    const Mat<R>& G = P.input_matrix();
    RBHD_THROW_UNLESS(G.cols() == 2, "not_supported", "figure input: the model has " << G.cols() << " inputs; the input plane needs 2");
    const R det = G(0, 0) * G(1, 1) - G(0, 1) * G(1, 0);
    RBHD_THROW_UNLESS(det != 0, "not_supported", "figure input: the input matrix G is singular: the inputs do not span the plane of forces");
    Vec<R> Y0 = P.constant_force().size() == 2 ? P.constant_force() : Vec<R>(Vec<R>::Zero(2));
    Mat<R> Ginv(2, 2);
    Ginv << R(G(1, 1) / det), R(-G(0, 1) / det), R(-G(1, 0) / det), R(G(0, 0) / det);
    const Vec<R> u0 = -(Ginv * Y0);
    apex = {u0[0], u0[1]};
    T = Minv * G;
  } else if (u.empty()) {
    for (Eigen::Index i = 0; i < P.inputs(); ++i) u.push_back("0");
  }
  std::vector<Dir> dirs = {{R(1), R(0)}, {R(0), R(1)}, {R(-1), R(0)}, {R(0), R(-1)}};
  for (const Row& l : condition_rows(P, rows, Minv)) {
    const Row m = l * T;
    if (m(0) == 0 && m(1) == 0) continue;
    dirs.push_back({-m(1), m(0)}), dirs.push_back({m(1), -m(0)});
  }
  std::sort(dirs.begin(), dirs.end(), before);
  dirs.erase(std::unique(dirs.begin(), dirs.end(), same), dirs.end());

  json base{{"op", operation(Op::guard).name}, {"scalar", "rational"}, {"mode", request["mode"]}, {"q", request["q"]}, {"max_trend_order", 0}};
  if (request.contains("t")) base["t"] = request["t"];
  json answers = json::array();
  const auto ask = [&](const Dir& d) {  // the index of the guard's answer at the plane's point apex + d
    json r = base;
    const json v = text(apex + d);
    if (kind == "velocity") r["qd"] = v, r["u"] = u;
    else r["qd"] = json::array({"0", "0"}), r["u"] = v;
    if (r["u"].empty()) r.erase("u");
    const json a = oracle.answer(r);
    if (!a["ok"].get<bool>()) throw Error(a["error"]["code"].get<std::string>(), "figure: " + a["error"]["message"].get<std::string>());
    const json s = summary(a);
    const auto at = std::find(answers.begin(), answers.end(), s);
    if (at != answers.end()) return static_cast<std::size_t>(at - answers.begin());
    answers.push_back(s);
    return answers.size() - 1;
  };
  json items = json::array();
  const json origin{{"answer", ask({R(0), R(0)})}};
  std::string domain = "plane";
  const auto ray = [&](const Dir& d) { return json{{"type", "ray"}, {"direction", text(primitive(d))}, {"sample", text(apex + d)}, {"answer", ask(d)}}; };
  if (kind == "velocity" && !I.empty()) {  // D_I holds qd⁻ with A_I qd⁻ = 0: a line or only 0
    std::vector<Dir> in;
    for (std::size_t k : I.indices()) in.push_back({P.gap_matrix()(static_cast<Eigen::Index>(k), 0), P.gap_matrix()(static_cast<Eigen::Index>(k), 1)});
    const Dir r = *std::find_if(in.begin(), in.end(), [](const Dir& d) { return d.x != 0 || d.y != 0; });
    const bool line = std::all_of(in.begin(), in.end(), [&](const Dir& d) { return cross(d, r) == 0; });
    domain = line ? "line" : "point";
    if (line) {
      Dir a{-r.y, r.x}, b{r.y, -r.x};
      if (before(b, a)) std::swap(a, b);
      items.push_back(ray(a)), items.push_back(ray(b));
    }
  } else {
    const std::size_t m = dirs.size();
    std::vector<json> rays(m), cones(m);
    for (std::size_t i = 0; i < m; ++i) {
      rays[i] = ray(dirs[i]);
      const Dir &a = dirs[i], &b = dirs[(i + 1) % m];
      const std::size_t s = ask(a + b), s1 = ask(3 * a + b), s2 = ask(a + 3 * b);
      cones[i] = {{"type", "cone"}, {"from", text(primitive(a))}, {"to", text(primitive(b))}, {"sample", text(apex + a + b)},
                  {"answer", s}, {"checked", 3}, {"constant", s == s1 && s == s2}};
    }
    // Ray i is no boundary when it and both cones beside it have one answer: merge them.
    std::vector<bool> keep(m);
    for (std::size_t i = 0; i < m; ++i) keep[i] = !(rays[i]["answer"] == cones[(i + m - 1) % m]["answer"] && rays[i]["answer"] == cones[i]["answer"]);
    const auto first = std::find(keep.begin(), keep.end(), true);
    const std::size_t start = first == keep.end() ? 0 : static_cast<std::size_t>(first - keep.begin());
    for (std::size_t n = 0; n < m; ++n) {
      const std::size_t i = (start + n) % m;
      if (keep[i]) items.push_back(rays[i]);
      if (keep[i] || n == 0) {
        items.push_back(cones[i]);
      } else {  // continue the last cone over cone i
        json& c = items.back();
        c["to"] = cones[i]["to"];
        c["checked"] = c["checked"].get<int>() + 3;
        c["constant"] = c["constant"].get<bool>() && cones[i]["constant"].get<bool>() && cones[i]["answer"] == c["answer"];
      }
    }
  }
  json normals = json::array();
  for (std::size_t k : rows)
    if (K.is_normal(k)) {
      const Row n = P.gap_matrix().row(static_cast<Eigen::Index>(k)) * T;
      normals.push_back({{"constraint", K[k].name}, {"direction", text(primitive({n(0), n(1)}))}});
    }
  json plane = json::array();
  for (std::size_t i = 0; i < 2; ++i) plane.push_back(kind == "velocity" ? spec.coordinates[i] : spec.inputs[i]);
  return {{"kind", kind}, {"mode", request["mode"]}, {"q", request["q"]}, {"u", kind == "velocity" ? u : json(nullptr)},
          {"t", request.value("t", json(nullptr))}, {"touching", touching}, {"apex", text(apex)}, {"plane", plane}, {"domain", domain},
          {"normals", normals}, {"answers", answers}, {"items", items}, {"origin", origin}};
}

}  // namespace rbhd
