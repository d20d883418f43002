// A realistic mix of guard requests on examples/models/chapter.json, as JSON lines, for measuring
// `rbhd query` (docs/performance.md §1; issue 13 §4). Seeded and portable: std::mt19937_64 is specified
// by the standard and its outputs are mapped to doubles by hand, so a seed gives the same file on
// every platform.
//
//   ./build/rbhd_guard_mix [lines = 200000] [seed = 20261215] > guards_mix.jsonl
//
// The chapter's parallelogram: gaps a1 = 1 − y, a2 = −2x + y + 3, a3 = y + 1, a4 = 2x − y + 3, with
// gradients n_k = ∇a_k (pointing into the free region) n1 = (0, −1), n2 = (−2, 1), n3 = (0, 1),
// n4 = (2, −1); corners 12 = (2, 1), 23 = (1, −1), 34 = (−2, −1), 41 = (−1, 1). Every request has u = (0, −1) (gravity) and an integer id. Each line is one of:
//
//   30%  open face: q inside the parallelogram (a fifth of them within 1e-6…1e-3 of a wall), mode {},
//        qd uniform in [−5, 5]².
//   40%  a wall k (a point of the edge between its corners): mode {} with qd into the wall
//        (n_k·qd < 0), along it (n_k·qd = 0) or away from it (n_k·qd > 0), a third each; or mode {k}
//        with qd along the wall (a tenth at rest).
//   30%  a corner kl: mode {} with qd into, along or away from the two walls (a random direction, or
//        one along either wall); mode {k} or {l} with qd along that wall, towards or away from the
//        other; or mode {k, l} at rest.
//
// Every state is in the domain of its mode, so every line is answered (no error answers); speeds are
// uniform in [0.1, 5], positions and velocities full double precision, written shortest.
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

namespace {

struct V {
  double x, y;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y}; }
V operator*(double s, V a) { return {s * a.x, s * a.y}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y; }
V unit(V a) { return (1 / std::sqrt(dot(a, a))) * a; }
V tangent(V n) { return unit(V{n.y, -n.x}); }

constexpr std::array<V, 4> normal{V{0, -1}, V{-2, 1}, V{0, 1}, V{2, -1}};  // ∇a_k, k = 1…4
// Wall k runs from corner[k] to corner[k + 1]: wall 1 from 41 to 12, wall 2 from 12 to 23, …
constexpr std::array<V, 5> corner{V{-1, 1}, V{2, 1}, V{1, -1}, V{-2, -1}, V{-1, 1}};

class Mix {
 public:
  explicit Mix(std::uint64_t seed) : g_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * std::ldexp(static_cast<double>(g_() >> 11), -53); }
  int pick(int n) { return static_cast<int>(g_() % static_cast<std::uint64_t>(n)); }
  double speed() { return uniform(0.1, 5); }
  double sign() { return pick(2) ? 1.0 : -1.0; }
  /// A velocity into (−1), along (0) or away from (+1) the wall with normal n.
  V relative(V n, int how) {
    const V t = tangent(n), m = unit(n);
    if (how == 0) return (sign() * speed()) * t;
    return (how * speed()) * m + uniform(-3, 3) * t;
  }

  /// One request line: mode (names), q, qd.
  std::string line(long id) {
    std::string mode;
    V q{}, qd{};
    const int kind = pick(10);
    if (kind < 3) {  // open face
      const double s = uniform(0.05, 0.95), t = uniform(0.05, 0.95);
      q = corner[3] + s * (corner[2] - corner[3]) + t * (corner[0] - corner[3]);
      if (pick(5) == 0) {  // just off a wall
        const int k = pick(4);
        q = corner[k] + uniform(0.05, 0.95) * (corner[k + 1] - corner[k]) +
            std::pow(10.0, uniform(-6, -3)) * unit(normal[static_cast<std::size_t>(k)]);
      }
      qd = V{uniform(-5, 5), uniform(-5, 5)};
    } else if (kind < 7) {  // a wall
      const int k = pick(4);
      const V n = normal[static_cast<std::size_t>(k)];
      q = corner[k] + uniform(0.05, 0.95) * (corner[k + 1] - corner[k]);
      if (pick(2)) {
        qd = relative(n, pick(3) - 1);
      } else {
        mode = name(k);
        qd = pick(10) == 0 ? V{0, 0} : relative(n, 0);
      }
    } else {  // a corner: walls k and l = k + 1 meet at corner[k + 1]
      const int k = pick(4), l = (k + 1) % 4;
      const V nk = normal[static_cast<std::size_t>(k)], nl = normal[static_cast<std::size_t>(l)];
      q = corner[k + 1];
      switch (pick(4)) {
        case 0:  // mode {}: a random direction, or along either wall
          qd = pick(2) ? speed() * unit(V{uniform(-1, 1), uniform(-1, 1)}) : relative(pick(2) ? nk : nl, 0);
          break;
        case 1:
          mode = name(k);
          qd = relative(nk, 0);
          break;
        case 2:
          mode = name(l);
          qd = relative(nl, 0);
          break;
        default:
          mode = name(k) + "," + name(l);
          qd = V{0, 0};
      }
    }
    std::string o = R"({"op":"guard","mode":[)" + mode + R"(],"q":[)";
    put(o, q.x), o += ',', put(o, q.y), o += R"(],"qd":[)";
    put(o, qd.x), o += ',', put(o, qd.y), o += R"(],"u":[0,-1],"id":)" + std::to_string(id) + "}\n";
    return o;
  }

 private:
  static std::string name(int k) { return "\"" + std::to_string(k + 1) + "\""; }
  static void put(std::string& o, double x) {
    if (x == 0) x = 0;  // no "-0"
    std::array<char, 32> b;
    o.append(b.data(), static_cast<std::size_t>(std::to_chars(b.data(), b.data() + b.size(), x).ptr - b.data()));
  }
  std::mt19937_64 g_;
};

}  // namespace

int main(int argc, char** argv) {
  const long lines = argc > 1 ? std::stol(argv[1]) : 200000;
  const std::uint64_t seed = argc > 2 ? std::stoull(argv[2]) : 20261215;
  Mix mix(seed);
  for (long i = 0; i < lines; ++i) std::fputs(mix.line(i).c_str(), stdout);
  return 0;
}
