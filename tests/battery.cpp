// The battery of ordinary scenes: the seeded generator and the per-run checker (see battery.hpp).
#include "battery.hpp"

#include "rbhd/io/expression_model.hpp"
#include "rbhd/io/model_file.hpp"
#include "rbhd/rbhd.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>

namespace rbhd::battery {
namespace {

// ---- the generator ------------------------------------------------------------------------------

/// Every number of a scene is a multiple of 10⁻⁴, drawn as an integer count of such units, so its
/// text is an exact decimal and the run reproduces from the command line.
constexpr std::int64_t unit = 10000;

std::string fixed(std::int64_t units) {
  const bool negative = units < 0;
  const std::int64_t a = negative ? -units : units;
  std::string frac = std::to_string(a % unit);
  frac.insert(0, 4 - frac.size(), '0');
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  return (negative ? "-" : "") + std::to_string(a / unit) + (frac.empty() ? "" : "." + frac);
}

/// Seeded draws mapped to numbers by our own arithmetic (not std::uniform_*_distribution, whose
/// mapping the standard leaves to the library), so a seed gives the same battery everywhere.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  /// A uniform integer in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(rng_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  /// A multiple of 10⁻⁴ in [lo, hi], in units.
  std::int64_t units(double lo, double hi) {
    return integer(static_cast<std::int64_t>(std::ceil(lo * unit)), static_cast<std::int64_t>(std::floor(hi * unit)));
  }
  std::string decimal(double lo, double hi) { return fixed(units(lo, hi)); }
  template <class T> const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(integer(0, static_cast<std::int64_t>(v.size()) - 1))]; }

 private:
  std::mt19937_64 rng_;
};

double value(const std::string& text) { return static_cast<double>(parse_scalar<mp100>(text)); }
/// The smallest multiple of 10⁻⁴ at or above x, in units.
std::int64_t ceil_units(double x) { return static_cast<std::int64_t>(std::ceil(x * unit)); }

/// A quantity derived from a scene's numbers (a contact height, a velocity in a contact's kernel),
/// computed in mp100 and written with all the digits of the scene's scalar.
std::string derived(const mp100& x, const std::string& scalar) {
  if (x == 0) return "0";  // not "-0"
  if (scalar == "double") return to_string<double>(static_cast<double>(x));
  if (scalar == "mp50") return to_string<mp50>(mp50(x));
  return to_string<mp100>(x);
}
mp100 exact(const std::string& text) { return parse_scalar<mp100>(text); }

/// How a scene is sized: full runs in double; brief ones (lower heights, shorter until) in mp.
struct Budget {
  std::string scalar;
  double until_scale = 1;  ///< until is drawn, then multiplied by this
  bool brief = false;
  std::string tol;
};

std::string until_text(Draw& d, double lo, double hi, const Budget& b) {
  return fixed(std::max<std::int64_t>(ceil_units(0.05), static_cast<std::int64_t>(static_cast<double>(d.units(lo, hi)) * b.until_scale)));
}
/// Time to fall a height y from rest under g = 9.81, plus a margin drawn in [lo, hi].
std::string fall_until(Draw& d, double y, double lo, double hi, const Budget& b) {
  return fixed(ceil_units(std::sqrt(2 * y / 9.81)) + d.units(lo * b.until_scale, hi * b.until_scale));
}

Scene base(const std::string& family, const std::string& model, const Budget& b) {
  Scene s;
  s.family = family;
  s.model = model;
  s.scalar = b.scalar;
  s.tol = b.tol;
  return s;
}

// Boxes: four aspect ratios × μ ∈ {0, 0.2, 0.5, 1} × four ways of release — dropped flat, dropped
// tilted, thrown (tilted, moving, spinning), dropped from high up (to 100) with a spin.
Scene box(Draw& d, int k, const Budget& b) {
  static const std::vector<std::pair<std::string, std::string>> aspects{{"0.4", "0.2"}, {"0.3", "0.3"}, {"0.2", "0.6"}, {"0.5", "0.1"}};
  static const std::vector<std::string> mus{"0", "0.2", "0.5", "1"};
  Scene s = base("box", "box.json", b);
  const auto& [w, h] = aspects[static_cast<std::size_t>(k % 4)];
  s.params = {{"w", w}, {"h", h}, {"mu", mus[static_cast<std::size_t>((k / 4) % 4)]}};
  const int kind = (k / 16) % 4;
  const std::string theta = kind == 0 ? "0" : d.decimal(kind == 3 ? -0.5 : -0.8, kind == 3 ? 0.5 : 0.8);
  const double lowest = std::abs(value(w) * std::sin(value(theta))) + std::abs(value(h) * std::cos(value(theta)));
  std::int64_t clearance = d.units(0.01, b.brief ? 0.5 : 1.5);
  if (kind == 3 && !b.brief) clearance = d.units(2, 100);
  const std::string y = fixed(ceil_units(lowest) + clearance);
  s.q = {d.decimal(-1, 1), y, theta};
  if (kind <= 1) s.qd = {"0", "0", "0"};
  else if (kind == 2) s.qd = {d.decimal(-3, 3), d.decimal(-2, 2), d.decimal(-8, 8)};
  else s.qd = {d.decimal(-1, 1), "0", d.decimal(-3, 3)};
  s.until = kind == 3 ? fall_until(d, value(y), 0.5, 2, b) : until_text(d, 1.5, 3, b);
  return s;
}

// The shipped bar: flat, slightly and steeply tilted, tilted and spinning, from heights in four
// decades up to 100 above the floor.
Scene bar(Draw& d, int k, const Budget& b) {
  Scene s = base("bar", "bar.json", b);
  const int kind = k % 4;
  const std::string theta = kind == 0 ? "0" : kind == 1 ? d.decimal(-0.3, 0.3) : d.decimal(-1.5, 1.5);
  static const std::vector<std::pair<double, double>> decades{{0.01, 0.1}, {0.1, 1}, {1, 10}, {10, 100}};
  const auto [lo, hi] = decades[static_cast<std::size_t>((k / 4) % (b.brief ? 2 : 4))];
  const std::string y = fixed(ceil_units(0.5 * std::abs(std::sin(value(theta)))) + d.units(lo, hi));
  s.q = {"0", y, theta};
  s.qd = {"0", "0", kind == 3 ? d.decimal(-5, 5) : "0"};
  s.until = fall_until(d, value(y), 0.5, 2, b);
  return s;
}

// The rod, end A frictional (μ ∈ {0, 0.2, 0.5, 1}), end B frictionless: leaning on A at rest,
// leaning and falling with A sticking, A sliding, dropped onto A, thrown spinning, dropped onto B,
// and nearly upright on A.
Scene rod(Draw& d, int k, const Budget& b) {
  static const std::vector<std::string> mus{"0", "0.2", "0.5", "1"};
  Scene s = base("rod", "rod.json", b);
  s.params = {{"mu", mus[static_cast<std::size_t>(k % 4)]}};
  const int kind = (k / 4) % 7;
  const std::string theta = kind == 5 ? d.decimal(-1.3, -0.2) : kind == 6 ? d.decimal(1.3, 1.55) : d.decimal(0.2, 1.3);
  const mp100 th = exact(theta), l("0.5");
  using std::cos;
  using std::sin;
  if (kind == 0 || kind == 1 || kind == 2 || kind == 6) {  // on A: y = l sin θ, A's gap velocity zero
    const std::string thetad = kind == 1 || kind == 2 ? d.decimal(-2, 0) : "0";
    const mp100 w = exact(thetad);
    const std::string xd = kind == 2 ? d.decimal(-2, 2) : derived(mp100(-l * sin(th) * w), s.scalar);
    s.mode = kind == 2 ? std::vector<std::string>{"A"} : std::vector<std::string>{"A", "A_t"};
    s.q = {"0", derived(mp100(l * sin(th)), s.scalar), theta};
    s.qd = {xd, derived(mp100(l * cos(th) * w), s.scalar), thetad};
  } else {
    const std::string y = fixed(ceil_units(0.5 * std::abs(std::sin(value(theta)))) + d.units(0.01, b.brief ? 0.4 : 1.5));
    s.q = {"0", y, theta};
    s.qd = kind == 4 ? std::vector<std::string>{d.decimal(-2, 2), d.decimal(-2, 1), d.decimal(-10, 10)} : std::vector<std::string>{"0", "0", "0"};
  }
  s.until = until_text(d, 1.5, 3, b);
  return s;
}

// The double pendulum swung at the wall x = 6/5: every other scene frictionless, the rest with
// μ ∈ {0.2, 0.5, 1} along the wall.
Scene double_pendulum(Draw& d, int k, const Budget& b) {
  static const std::vector<std::string> mus{"0.2", "0.5", "1"};
  Scene s = base("double_pendulum", "double_pendulum_wall.json", b);
  s.params = {{"mu", k % 2 == 0 ? "0" : mus[static_cast<std::size_t>((k / 2) % 3)]}};
  std::string t1, t2;
  do {  // the tip at least 0.05 left of the wall
    t1 = d.decimal(-0.3, 0.6);
    t2 = d.decimal(-0.3, 0.9);
  } while (std::sin(value(t1)) + std::sin(value(t2)) > 1.15);
  s.q = {t1, t2};
  s.qd = {d.decimal(0, 4), d.decimal(-1, 5)};
  s.until = until_text(d, 1.5, 3, b);
  return s;
}

// The disk: sliding with back- or topspin, spinning in place, dropped spinning, already rolling;
// r ∈ {1/4, 1/2}, μ ∈ {0.1, 0.3, 0.6, 1}.
Scene disk(Draw& d, int k, const Budget& b) {
  static const std::vector<std::string> mus{"0.1", "0.3", "0.6", "1"};
  Scene s = base("disk", "disk.json", b);
  const std::string r = d.pick<std::string>({"0.25", "0.5"});
  s.params = {{"r", r}, {"mu", mus[static_cast<std::size_t>((k / 4) % 4)]}};
  const int kind = k % 4;
  if (kind == 2) {
    s.q = {"0", fixed(ceil_units(value(r)) + d.units(0.01, b.brief ? 0.4 : 1)), d.decimal(-3, 3)};
    s.qd = {d.decimal(-3, 3), d.decimal(-2, 1), d.decimal(-20, 20)};
  } else {
    s.q = {"0", r, "0"};
    std::string xd, phid;
    do {
      xd = kind == 1 ? "0" : d.decimal(0.5, 4);
      phid = kind == 1 ? d.decimal(2, 20) : d.decimal(-20, 20);
    } while (value(xd) + value(r) * value(phid) == 0);  // sliding, so mode {floor} is the start's
    if (kind == 3) xd = derived(mp100(-exact(r) * exact(phid)), s.scalar);
    s.mode = kind == 3 ? std::vector<std::string>{"floor", "roll"} : std::vector<std::string>{"floor"};
    s.qd = {xd, "0", phid};
  }
  s.until = until_text(d, 1, 3, b);
  return s;
}

// The point in a V-groove: four opening angles (unit normals from Pythagorean triples), μ ∈ {0,
// 0.2, 0.5, 1}, thrown from above the walls.
Scene vgroove(Draw& d, int k, const Budget& b) {
  static const std::vector<std::pair<std::string, std::string>> normals{{"3/5", "4/5"}, {"4/5", "3/5"}, {"5/13", "12/13"}, {"12/13", "5/13"}};
  static const std::vector<std::string> mus{"0", "0.2", "0.5", "1"};
  Scene s = base("vgroove", "vgroove.json", b);
  const auto& [nx, ny] = normals[static_cast<std::size_t>(k % 4)];
  s.params = {{"nx", nx}, {"ny", ny}, {"mu", mus[static_cast<std::size_t>((k / 4) % 4)]}};
  const std::string x = d.decimal(-1, 1);
  const double slope = value(nx) / value(ny);
  s.q = {x, fixed(ceil_units(slope * std::abs(value(x))) + d.units(0.05, b.brief ? 0.5 : 1.5))};
  s.qd = {d.decimal(-3, 3), d.decimal(-3, 1)};
  s.until = until_text(d, 1, 3, b);
  return s;
}

// Rocking blocks of four aspect ratios released on corner L at a tilt below the toppling angle
// atan(w/h), at rest or with a small angular velocity (sticking: qd in the kernel of L and Lt).
Scene rocking(Draw& d, int k, const Budget& b) {
  static const std::vector<std::pair<std::string, std::string>> aspects{{"0.5", "1"}, {"0.3", "1.2"}, {"0.25", "1"}, {"0.4", "0.8"}};
  Scene s = base("rocking", "rocking_block.json", b);
  const auto& [w, h] = aspects[static_cast<std::size_t>(k % 4)];
  s.params = {{"w", w}, {"h", h}};
  const double alpha = std::atan(value(w) / value(h));
  const std::string theta = d.decimal(0.05 * alpha, 0.9 * alpha);
  const std::string thetad = (k / 4) % 2 == 1 ? d.decimal(-0.5, 0) : "0";
  const mp100 th = exact(theta), om = exact(thetad), W = exact(w), H = exact(h);
  using std::cos;
  using std::sin;
  s.mode = {"L", "Lt"};
  s.q = {"0", derived(mp100(W * sin(th) + H * cos(th)), s.scalar), theta};
  s.qd = {derived(mp100(-(W * sin(th) + H * cos(th)) * om), s.scalar), derived(mp100((W * cos(th) - H * sin(th)) * om), s.scalar), thetad};
  s.until = until_text(d, 2, 4, b);
  return s;
}

using Maker = std::function<Scene(Draw&, int, const Budget&)>;
struct FamilyMaker {
  std::string name;
  Maker make;
  int doubles, mp50s, mp100s;  ///< scenes per scalar
};
const std::vector<FamilyMaker>& makers() {
  static const std::vector<FamilyMaker> m{{"box", box, 64, 4, 2},        {"bar", bar, 32, 3, 2},
                                          {"rod", rod, 28, 3, 2},        {"double_pendulum", double_pendulum, 24, 3, 2},
                                          {"disk", disk, 20, 3, 2},      {"vgroove", vgroove, 20, 3, 2},
                                          {"rocking", rocking, 24, 3, 2}};
  return m;
}

}  // namespace

std::vector<std::string> families() {
  std::vector<std::string> f;
  for (const auto& m : makers()) f.push_back(m.name);
  return f;
}

std::vector<Scene> generate(std::uint64_t seed) {
  // Tolerances from the loosest to the tightest a user may ask for; "0" is the scalar's default.
  const std::vector<std::string> doubles{"1e-6", "1e-8", "1e-10", "1e-12", "1e-13", "1e-14", "0"};
  const std::vector<std::string> mp50s{"1e-20", "1e-30", "1e-40", "1e-45", "0"};
  const std::vector<std::string> mp100s{"1e-40", "1e-60", "1e-80", "1e-90", "0"};
  std::vector<Scene> all;
  Draw d(seed);
  std::map<std::string, std::size_t> used;  // scenes of each scalar so far: the tolerances cycle over them all
  for (const auto& f : makers()) {
    const auto add = [&](const std::string& scalar, int count, const std::vector<std::string>& tols, double until_scale, bool brief) {
      for (int k = 0; k < count; ++k) {
        const std::string& tol = tols[used[scalar]++ % tols.size()];
        // mp scenes: variants drawn among the double ones (aspect, μ and kind come from the variant).
        const int variant = brief ? static_cast<int>(d.integer(0, f.doubles - 1)) : k;
        Scene s = f.make(d, variant, Budget{scalar, until_scale, brief, tol});
        s.index = all.size();
        all.push_back(std::move(s));
      }
    };
    add("double", f.doubles, doubles, 1, false);
    add("mp50", f.mp50s, mp50s, 0.4, true);
    add("mp100", f.mp100s, mp100s, 0.25, true);
  }
  return all;
}

std::string Scene::command(const std::string& models_dir, const std::string& until_override) const {
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
  };
  std::string c = "./build/rbhd simulate " + models_dir + "/" + model;
  for (const auto& [k, v] : params) c += " --param " + k + "=" + v;
  c += " --mode " + (mode.empty() ? std::string("{}") : join(mode)) + " --q=" + join(q) + " --qd=" + join(qd) + " --until " +
       (until_override.empty() ? until : until_override);
  if (scalar != "double") c += " --scalar " + scalar;
  if (tol != "0") c += " --tol " + tol;
  return c;
}

std::string Scene::name() const {
  return family + "#" + std::to_string(index) + " (" + scalar + ", tol " + (tol == "0" ? std::string("default") : tol) + ")";
}

// ---- the checker --------------------------------------------------------------------------------

namespace {

/// The tolerance a run uses when the scene gives none: the simulator's own default.
template <class S> S default_tolerance() { return detail::default_simulation_tolerance<S>(); }

template <class S> Vec<S> parse_vector(const std::vector<std::string>& texts) {
  Vec<S> v(static_cast<Eigen::Index>(texts.size()));
  for (std::size_t i = 0; i < texts.size(); ++i) v[static_cast<Eigen::Index>(i)] = parse_scalar<S>(texts[i]);
  return v;
}

template <class S> std::string text(const S& x) {
  if constexpr (std::is_same_v<S, double>) {
    return to_string<double>(x);
  } else {
    std::ostringstream o;  // 6 digits are enough to read a residual
    o << std::setprecision(6) << x;
    return o.str();
  }
}

/// E = ½ qdᵀ M(q) qd + V(q) of a model file without inputs.
template <class S, class Mdl> struct Energy {
  const Mdl& m;
  const ModelSpec& spec;
  std::vector<S> params;

  Energy(const Mdl& model, const ModelSpec& s) : m(model), spec(s) {
    for (const auto& p : spec.parameter_values) params.push_back(parse_scalar<S>(p));
  }
  S kinetic(const Vec<S>& q, const Vec<S>& qd) const { return S(qd.dot(m.mass(q) * qd) / S(2)); }
  S potential(const Vec<S>& q) const {
    std::vector<S> values(q.data(), q.data() + q.size());
    values.resize(static_cast<std::size_t>(2 * spec.n() + spec.p()), S(0));  // qd and u do not enter V
    values.insert(values.end(), params.begin(), params.end());
    values.push_back(S(0));  // t
    return spec.potential.template evaluate<S>(values);
  }
  S total(const Vec<S>& q, const Vec<S>& qd) const { return S(kinetic(q, qd) + potential(q)); }
};

/// The guard asked again at a stop state, in T (rational for polyhedral models, else mp100), with
/// the state first put on its contacts to T's precision: q by Newton steps along M⁻¹Aᵀ onto every
/// normal within `near` of zero, qd M-orthogonally onto the kernel of I's rows and of every touching
/// row whose velocity is within `near` of zero (the ties the run's own rounding left open). The
/// trends are read up to the default order. Returns the modes of the admissible set.
template <class T, class Mdl> std::vector<Mode> admissible_again(const Mdl& m, Mode I, State<T> x, const T& t, const T& near) {
  const ConstraintSet& K = m.constraints();
  const auto project = [&](const std::vector<Eigen::Index>& Z, const Snapshot<T>& s, const Vec<T>& r) -> std::optional<Vec<T>> {
    Mat<T> A(static_cast<Eigen::Index>(Z.size()), s.n());
    for (std::size_t k = 0; k < Z.size(); ++k) A.row(static_cast<Eigen::Index>(k)) = s.A.row(Z[k]);
    const auto y = solve_affine<T>(Mat<T>(A * s.Minv * A.transpose()), r);
    if (!y.consistent) return std::nullopt;
    return Vec<T>(s.Minv * A.transpose() * y.particular);
  };
  std::vector<Eigen::Index> Zq;
  {
    const Snapshot<T> s = snapshot(m, x, Input<T>{t, {}});
    for (std::size_t k = 0; k < K.size(); ++k)
      if (K.is_normal(k) && (I.contains(k) || abs_value(T(s.gap[static_cast<Eigen::Index>(k)])) <= near * (T(1) + s.gap_scale(k))))
        Zq.push_back(static_cast<Eigen::Index>(k));
  }
  for (int iteration = 0; iteration < 40 && !Zq.empty(); ++iteration) {
    const Snapshot<T> s = snapshot(m, x, Input<T>{t, {}});
    Vec<T> r(static_cast<Eigen::Index>(Zq.size()));
    T largest(0);
    for (std::size_t k = 0; k < Zq.size(); ++k) {
      r[static_cast<Eigen::Index>(k)] = s.gap[Zq[k]];
      largest = std::max<T>(largest, abs_value(T(s.gap[Zq[k]])));
    }
    if (largest == T(0) || (!ScalarTraits<T>::is_exact && largest <= Tolerance<T>::relative() * T(1e-3))) break;
    const auto d = project(Zq, s, r);
    if (!d) break;
    x.q -= *d;
  }
  std::vector<Eigen::Index> Zv;
  {
    const Snapshot<T> s = snapshot(m, x, Input<T>{t, {}});
    for (std::size_t k = 0; k < K.size(); ++k) {
      const bool on = std::find(Zq.begin(), Zq.end(), static_cast<Eigen::Index>(K.alpha(k))) != Zq.end();
      const T scale = dot_scale<T>(s.A.row(static_cast<Eigen::Index>(k)).transpose(), x.qd);
      if (I.contains(k) || (on && abs_value(s.velocity(k)) <= near * (T(1) + scale))) Zv.push_back(static_cast<Eigen::Index>(k));
    }
  }
  for (int iteration = 0; iteration < 2 && !Zv.empty(); ++iteration) {
    const Snapshot<T> s = snapshot(m, x, Input<T>{t, {}});
    Vec<T> r(static_cast<Eigen::Index>(Zv.size()));
    for (std::size_t k = 0; k < Zv.size(); ++k) r[static_cast<Eigen::Index>(k)] = s.velocity(static_cast<std::size_t>(Zv[k]));
    if (const auto d = project(Zv, s, r)) x.qd -= *d;
  }
  std::vector<Mode> modes;
  for (const auto& c : guard(m, I, x, Input<T>{t, {}}, default_trend_order).admissible) modes.push_back(c.mode);
  return modes;
}

template <class T, class S> State<T> lift(const State<S>& x) { return {vec_cast<T>(x.q), vec_cast<T>(x.qd)}; }

template <class S, class Mdl> Outcome check(const Scene& sc, const ModelSpec& spec, const Mdl& m) {
  Outcome out;
  const auto fail = [&](const std::string& check, const std::string& reason) { out.failures.push_back({check, reason}); };
  const ConstraintSet& K = spec.K;
  const Mode I0 = K.mode(sc.mode);
  const State<S> x0{parse_vector<S>(sc.q), parse_vector<S>(sc.qd)};
  SimulationOptions<S> o;
  o.tol = parse_scalar<S>(sc.tol);
  const ExpressionModel<mp50> wide(spec);
  if constexpr (std::is_same_v<S, double>) o.refine = refinement(wide);  // as `rbhd simulate` runs in double
  const S until = parse_scalar<S>(sc.until);
  // The unit of integration error: the run's tolerance, but never below the scalar's rounding.
  const S err = std::max<S>(o.tol == S(0) ? default_tolerance<S>() : o.tol, Tolerance<S>::relative());

  const auto start = std::chrono::steady_clock::now();
  const Simulation<S> r = simulate(m, I0, x0, InputFunction<S>{}, until, o);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.status = to_string(r.status);
  out.message = r.message;
  out.events = r.events.size();
  out.t_final = text(r.t);

  // 1. The status means something.
  if (r.status == SimulationStatus::step_failure || r.status == SimulationStatus::instantaneous_cycle) {
    fail("status", out.status + " at t = " + text(r.t) + " in mode " + K.label(r.mode) + ": " + r.message);
  } else if (r.status == SimulationStatus::ambiguous || r.status == SimulationStatus::no_admissible_mode) {
    const bool empty = r.status == SimulationStatus::no_admissible_mode;
    const S near = S(1000) * err;
    std::vector<Mode> again;
    std::string where;
    try {
      if (spec.polyhedral()) {
        where = "rational";
        again = admissible_again<rational>(polyhedral_model<rational>(spec), r.mode, lift<rational>(r.x), scalar_cast<rational>(r.t),
                                       scalar_cast<rational>(near));
      } else {
        where = "mp100";
        again = admissible_again<mp100>(ExpressionModel<mp100>(spec), r.mode, lift<mp100>(r.x), scalar_cast<mp100>(r.t),
                                    scalar_cast<mp100>(near));
      }
      if (empty ? !again.empty() : again.size() < 2) {
        std::string list;
        for (Mode J : again) list += (list.empty() ? "" : ", ") + K.label(J);
        fail("recheck", out.status + " at t = " + text(r.t) + " from mode " + K.label(r.mode) + ", but the guard in " + where +
                            " at that state admits " + std::to_string(again.size()) + " mode(s)" + (list.empty() ? "" : ": " + list));
      }
    } catch (const Error& e) {
      fail("recheck", out.status + " at t = " + text(r.t) + ": the guard in " + where + " at that state fails: " + e.code() + ": " +
                          e.what());
    }
  }

  // 2. Energy never grows: across each event, and along the samples against every earlier one.
  const Energy<S, Mdl> E(m, spec);
  S scale = S(1) + abs_value(E.kinetic(x0.q, x0.qd)) + abs_value(E.potential(x0.q));
  for (const auto& p : r.trajectory) scale = std::max<S>(scale, S(S(1) + E.kinetic(p.q, p.qd) + abs_value(E.potential(p.q))));
  for (const auto& e : r.events) {
    const S before = E.kinetic(e.q, e.qd_minus), after = E.kinetic(e.q, e.qd_plus);
    if (after > before + Tolerance<S>::relative() * scale) {
      fail("event_energy", "at the event t = " + text(e.t) + " (" + K.label(e.from) + " → " + K.label(e.to) + ", " + to_string(e.cause) +
                               ") the kinetic energy grows from " + text(before) + " to " + text(after));
      break;
    }
  }
  {
    S lowest = E.total(x0.q, x0.qd), worst(0), at(0);
    for (const auto& p : r.trajectory) {
      const S now = E.total(p.q, p.qd);
      if (now - lowest > worst) worst = now - lowest, at = p.t;
      lowest = std::min(lowest, now);
    }
    // The energy a run may gain: integration error of err (relative) on each of its steps, of the
    // energy's scale, at least 10³ err (a run of one step).
    const S allowed = err * scale * S(std::max<std::size_t>(1000, r.stats.steps));
    if (worst > allowed)
      fail("energy", "E rises by " + text(worst) + " (at t = " + text(at) + ") above an earlier value; allowed " + text(allowed) +
                         " = tol · scale " + text(scale) + " · " + std::to_string(std::max<std::size_t>(1000, r.stats.steps)));
  }

  // 3. No gap below −(integration error) at any event.
  for (const auto& e : r.events) {
    const Snapshot<S> s = snapshot(m, State<S>{e.q, e.qd_minus});
    bool bad = false;
    for (std::size_t k = 0; k < K.size() && !bad; ++k) {
      if (!K.is_normal(k)) continue;
      const S a = s.gap[static_cast<Eigen::Index>(k)], allowed = S(10) * err * (S(1) + s.gap_scale(k));
      if (a < -allowed) {
        fail("gap", "at the event t = " + text(e.t) + " (" + K.label(e.from) + " → " + K.label(e.to) + ") a_" + K[k].name + " = " +
                        text(a) + " < −" + text(allowed));
        bad = true;
      }
    }
    if (bad) break;
  }

  // 4. Prefix consistency: stop at T′ between two event instants (or at half the time reached).
  std::vector<S> instants;
  for (const auto& e : r.events)
    if (instants.empty() || instants.back() < e.t) instants.push_back(e.t);
  S T = r.t / S(2);
  if (instants.size() >= 2) {
    const std::size_t i = instants.size() / 2;
    T = (instants[i - 1] + instants[i]) / S(2);
  } else if (instants.size() == 1) {
    T = instants[0] < r.t ? S((instants[0] + r.t) / S(2)) : S(instants[0] / S(2));
  }
  out.prefix_until = to_string<S>(T);
  if (T > S(0)) {
    SimulationOptions<S> o2 = o;
    o2.record = false;
    const Simulation<S> r2 = simulate(m, I0, x0, InputFunction<S>{}, T, o2);
    std::vector<const Event<S>*> before;
    for (const auto& e : r.events)
      if (e.t < T) before.push_back(&e);
    if (r2.status != SimulationStatus::reached_time) {
      fail("prefix", "with until T′ = " + out.prefix_until + " the run stops with " + to_string(r2.status) + " at t = " + text(r2.t) +
                         " (" + r2.message + "), while with until T it passed T′");
    } else if (r2.events.size() != before.size()) {
      fail("prefix", "with until T′ = " + out.prefix_until + " the run has " + std::to_string(r2.events.size()) +
                         " events, with until T it has " + std::to_string(before.size()) + " before T′");
    } else {
      for (std::size_t i = 0; i < before.size(); ++i) {
        const Event<S>& a = *before[i];
        const Event<S>& b = r2.events[i];
        const bool same = a.from == b.from && a.to == b.to && a.cause == b.cause &&
                          abs_value(S(a.t - b.t)) <= S(100) * err * std::max<S>(S(1), abs_value(a.t));
        if (!same) {
          fail("prefix", "event " + std::to_string(i + 1) + ": with until T " + K.label(a.from) + " → " + K.label(a.to) + " (" +
                             to_string(a.cause) + ") at t = " + text(a.t) + ", with until T′ = " + out.prefix_until + " " +
                             K.label(b.from) + " → " + K.label(b.to) + " (" + to_string(b.cause) + ") at t = " + text(b.t));
          break;
        }
      }
    }
  }
  return out;
}

template <class S> Outcome run_in(const Scene& sc, const ModelSpec& spec) {
  if (spec.polyhedral()) return check<S>(sc, spec, polyhedral_model<S>(spec));
  return check<S>(sc, spec, ExpressionModel<S>(spec));
}

}  // namespace

Outcome run(const Scene& scene, const std::string& models_dir) {
  try {
    const ModelSpec spec = load_model(models_dir + "/" + scene.model, scene.params);
    if (scene.scalar == "double") return run_in<double>(scene, spec);
    if (scene.scalar == "mp50") return run_in<mp50>(scene, spec);
    if (scene.scalar == "mp100") return run_in<mp100>(scene, spec);
    throw Error("usage", "unknown scalar '" + scene.scalar + "'");
  } catch (const Error& e) {  // before the start: the scene itself is wrong (the battery's bug)
    Outcome out;
    out.status = "error";
    out.failures.push_back({"start", std::string(e.code()) + ": " + e.what()});
    return out;
  }
}

}  // namespace rbhd::battery
