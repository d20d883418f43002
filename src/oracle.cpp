#include "rbhd/io/oracle.hpp"

#include "rbhd/io/expression_model.hpp"
#include "rbhd/rbhd.hpp"
#include "rbhd/solve/witness.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <tuple>

namespace rbhd {

using json = nlohmann::json;

bool is_query_error(const std::string& code) {
  return code != "parse_error" && code != "model_invalid" && code != "usage";
}

namespace {

template <class S> json number(const S& x) {
  if constexpr (std::is_same_v<S, double>) return json(x);
  else return json(to_string(x));
}
template <class S> json numbers(const Vec<S>& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
  return a;
}
json names(const ConstraintSet& K, Mode I) { return json(K.names(I)); }
template <class S> json by_name(const ConstraintSet& K, Mode J, const Vec<S>& values) {
  json o = json::object();
  const auto rows = J.indices();
  for (std::size_t r = 0; r < rows.size(); ++r) o[K[rows[r]].name] = number(values[static_cast<Eigen::Index>(r)]);
  return o;
}
json slips(const ConstraintSet& K, const Slip& s) {
  json o = json::object();
  for (const auto& [i, sign] : s) o[K[i].name] = sign;
  return o;
}

// JSON text written directly, byte for byte as nlohmann::json::dump() writes the same values (the
// guard's answer, the hot path of `rbhd query`): objects in std::map order of their keys, strings
// escaped as dump escapes them, doubles as its dump_float writes them (Grisu2, "null" if not finite).

/// Appends s as a JSON string.
void put_string(std::string& o, const std::string& s) {
  const bool plain = std::all_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u >= 0x20 && u < 0x80 && c != '"' && c != '\\';
  });
  if (!plain) {
    o += json(s).dump();  // escapes and UTF-8: nlohmann's own rules
    return;
  }
  o += '"';
  o += s;
  o += '"';
}
template <class S> void put_number(std::string& o, const S& x) {
  if constexpr (std::is_same_v<S, double>) {
    if (!std::isfinite(x)) {
      o += "null";
      return;
    }
    std::array<char, 64> buf;  // the size of nlohmann's serializer buffer
    const char* end = nlohmann::detail::to_chars(buf.data(), buf.data() + buf.size(), x);
    o.append(buf.data(), static_cast<std::size_t>(end - buf.data()));
  } else {
    put_string(o, to_string(x));
  }
}
template <class S> void put_numbers(std::string& o, const Vec<S>& v) {
  o += '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) o += ',';
    put_number(o, v[i]);
  }
  o += ']';
}
void put_bool(std::string& o, bool b) { o += b ? "true" : "false"; }

/// K's names as JSON text, for answers written directly: each name quoted and escaped, and the
/// indices in the order of the names (a JSON object keyed by name is written in that order).
struct NameText {
  std::vector<std::string> quoted;
  std::vector<std::size_t> sorted;
  explicit NameText(const ConstraintSet& K) {
    for (std::size_t i = 0; i < K.size(); ++i) {
      quoted.push_back(json(K[i].name).dump());
      sorted.push_back(i);
    }
    std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) { return K[a].name < K[b].name; });
  }
  /// names(K, I): an array in declaration order.
  void names(std::string& o, Mode I) const {
    o += '[';
    bool first = true;
    for (std::uint64_t b = I.bits(); b != 0; b &= b - 1) {
      if (!first) o += ',';
      first = false;
      o += quoted[static_cast<std::size_t>(__builtin_ctzll(b))];
    }
    o += ']';
  }
  /// by_name(K, J, values): {name: value}, values[r] belonging to J's r-th row.
  template <class S> void by_name(std::string& o, Mode J, const Vec<S>& values) const {
    o += '{';
    bool first = true;
    for (std::size_t k : sorted) {
      if (!J.contains(k)) continue;
      if (!first) o += ',';
      first = false;
      o += quoted[k];
      o += ':';
      const int r = Mode(J.bits() & ((std::uint64_t{1} << k) - 1)).size();  // k's position in J
      put_number(o, values[r]);
    }
    o += '}';
  }
  /// slips(K, s): {name: ±1}.
  void slips(std::string& o, const Slip& s) const {
    o += '{';
    bool first = true;
    for (std::size_t k : sorted) {
      const auto it = s.find(k);
      if (it == s.end()) continue;
      if (!first) o += ',';
      first = false;
      o += quoted[k];
      o += ':';
      o += std::to_string(it->second);
    }
    o += '}';
  }
};

/// The guard's answer object, {"admissible": …, "ok": true, …}, with `id` (JSON text) if given.
template <class S> void put_guard(std::string& o, const NameText& K, const GuardResult<S>& g, const std::string* id) {
  const bool iv = g.kind == Case::impulsive;
  o += "{\"admissible\":[";
  for (std::size_t i = 0; i < g.admissible.size(); ++i) {
    const Candidate<S>& c = g.admissible[i];
    if (i) o += ',';
    o += "{\"force_unique\":";
    put_bool(o, c.force_unique);
    o += iv ? ",\"impulse\":" : ",\"lambda\":";
    K.by_name(o, c.mode, c.force);
    o += ",\"margin\":";
    if (c.margin) put_number(o, *c.margin);
    else o += "null";
    o += ",\"mode\":";
    K.names(o, c.mode);
    o += ",\"motion_unique\":";
    put_bool(o, c.motion_unique);
    o += iv ? ",\"qd_plus\":" : ",\"qdd\":";
    put_numbers(o, c.motion);
    o += ",\"slip\":";
    K.slips(o, c.slip);
    o += '}';
  }
  o += iv ? "],\"case\":\"impulsive\"" : "],\"case\":\"non-impulsive\"";
  if (id) {
    o += ",\"id\":";
    o += *id;
  }
  o += ",\"in_domain\":true,\"next\":[";
  for (std::size_t i = 0; i < g.next.size(); ++i) {
    if (i) o += ',';
    K.names(o, g.next[i]);
  }
  o += "],\"ok\":true,\"outlet\":";
  put_bool(o, g.outlet);
  o += ",\"scope\":";
  K.names(o, g.scope);
  o += ",\"stays\":";
  put_bool(o, g.stays);
  o += ",\"touching\":";
  K.names(o, g.touching);
  o += ",\"trend_decided\":";
  put_bool(o, g.decided);
  o += ",\"trend_order\":";
  o += std::to_string(g.trend_order);
  o += '}';
}

std::string text_of(const json& j, const std::string& field) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number()) return j.dump();
  throw Error("not_a_number", field + " must be a number or a string, got " + std::string(j.type_name()));
}

template <class S> Vec<S> vector_of(const json& req, const char* key, Eigen::Index size, bool optional) {
  if (!req.contains(key)) {
    RBHD_THROW_UNLESS(optional, "dimension_mismatch", "the request needs \"" << key << "\" with " << size << " entries");
    return Vec<S>::Zero(size);
  }
  const json& a = req[key];
  RBHD_THROW_UNLESS(a.is_array(), "dimension_mismatch", "\"" << key << "\" must be an array");
  RBHD_THROW_UNLESS(static_cast<Eigen::Index>(a.size()) == size, "dimension_mismatch",
                    "\"" << key << "\" has " << a.size() << " entries, the model needs " << size);
  Vec<S> v(size);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string field = std::string(key) + "[" + std::to_string(i) + "]";
    try {
      if constexpr (std::is_same_v<S, double>) {
        if (a[i].is_number()) {  // nlohmann reads JSON numbers correctly rounded
          v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
          continue;
        }
      }
      v[static_cast<Eigen::Index>(i)] = parse_scalar<S>(text_of(a[i], field));
    } catch (const Error& e) {
      throw Error("not_a_number", field + ": " + e.what());
    }
  }
  return v;
}

Mode mode_of(const ConstraintSet& K, const json& req, const char* key) {
  RBHD_THROW_UNLESS(req.contains(key), "not_a_mode", "the request needs \"" << key << "\", an array of constraint names");
  const json& a = req[key];
  RBHD_THROW_UNLESS(a.is_array(), "not_a_mode", "\"" << key << "\" must be an array of constraint names");
  std::vector<std::string> n;
  for (const auto& x : a) {
    RBHD_THROW_UNLESS(x.is_string(), "not_a_mode", "\"" << key << "\" must hold constraint names");
    n.push_back(x.get<std::string>());
  }
  Mode I;
  for (const auto& name : n) I = I.with(K.index(name));  // names only: labels are for people
  return I;
}

Slip slip_of(const ConstraintSet& K, const json& req) {
  Slip s;
  if (!req.contains("slip")) return s;
  RBHD_THROW_UNLESS(req["slip"].is_object(), "slip_required", "\"slip\" must be an object {name: ±1}");
  for (const auto& [name, value] : req["slip"].items()) {
    RBHD_THROW_UNLESS(value.is_number_integer() && (value.get<int>() == 1 || value.get<int>() == -1), "slip_required",
                      "slip of '" << name << "' must be 1 or -1");
    const std::size_t i = K.index(name);
    RBHD_THROW_UNLESS(!K.is_normal(i), "slip_required", "'" << name << "' is a normal constraint; only tangential rows slip");
    s[i] = value.get<int>();
  }
  return s;
}

/// The fields of a request that a guard in double reads, from a line of the simple form
/// {"key": value, …} — each value a string without escapes (ASCII), a number, true, false, null, or
/// an array of such — read without building a JSON tree (Oracle::answer_text). Anything else —
/// escapes, objects in the request, arrays in arrays, a repeated field, a field of an unexpected
/// type, a number out of range, text that is not JSON — makes read() false, and the line then takes
/// the general way, json::parse and answer(), which answers (or reports) it as before. A line read
/// here is valid JSON, and its values are those json::parse reads. Kept between lines to reuse its
/// storage.
class GuardFields {
 public:
  enum Field : unsigned { op, scalar, mode, q, qd, u, t, id, other };
  /// A number of q, qd or u as the JSON line gives it: an integer, a float, or a string to parse.
  struct Entry {
    enum Kind { integer, unsigned_integer, floating, text } kind = integer;
    std::int64_t i = 0;
    std::uint64_t n = 0;
    double x = 0;
    std::string s;
  };

  /// Reads `line`; false unless it is one simple object (then the fields hold its values).
  bool read(const std::string& line) {
    p_ = line.data();
    end_ = p_ + line.size();
    seen_ = 0;
    op_.clear();
    scalar_.clear();
    mode_.clear();
    for (auto* v : {&q_, &qd_, &u_}) v->clear();
    t_ = json();
    id_ = json();
    if (!next('{')) return false;
    if (!next('}')) {
      do {
        std::string_view key;
        if (!next('"') || !string(key) || !next(':')) return false;
        if (key == "max_trend_order") return false;  // read by the general way
        const Field f = field_of(key);
        if (f != other && has(f)) return false;  // repeated: json::parse keeps the last
        seen_ |= 1u << f;
        if (!value(f)) return false;
      } while (next(','));
      if (!next('}')) return false;
    }
    space();
    return p_ == end_;
  }
  bool has(Field f) const { return (seen_ >> f) & 1u; }
  const std::string& op_name() const { return op_; }
  const std::string& scalar_name() const { return scalar_; }
  const std::vector<std::string>& mode_names() const { return mode_; }
  const std::vector<Entry>& entries(Field f) const { return f == q ? q_ : f == qd ? qd_ : u_; }
  const json& t_value() const { return t_; }
  const json& id_value() const { return id_; }

 private:
  static Field field_of(std::string_view k) {
    return k == "op" ? op : k == "scalar" ? scalar : k == "mode" ? mode : k == "q" ? q : k == "qd" ? qd
         : k == "u" ? u : k == "t" ? t : k == "id" ? id : other;
  }
  static bool is_list(Field f) { return f == mode || f == q || f == qd || f == u; }
  static bool digit(char c) { return c >= '0' && c <= '9'; }
  void space() {
    while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
  }
  /// Skips white space, then `c` if it is next.
  bool next(char c) {
    space();
    if (p_ == end_ || *p_ != c) return false;
    ++p_;
    return true;
  }
  /// The rest of a string after its opening quote: printable ASCII without escapes.
  bool string(std::string_view& s) {
    const char* start = p_;
    while (p_ != end_ && *p_ != '"') {
      const auto c = static_cast<unsigned char>(*p_);
      if (c < 0x20 || c >= 0x80 || c == '\\') return false;
      ++p_;
    }
    if (p_ == end_) return false;
    s = std::string_view(start, static_cast<std::size_t>(p_++ - start));
    return true;
  }
  /// A JSON number, typed as json::parse types it: an integer if it has no fraction or exponent and
  /// fits std::int64_t (negative) or std::uint64_t, otherwise the nearest double (both round to
  /// nearest, as strtod does).
  bool number(Entry& e) {
    const char* start = p_;
    if (p_ != end_ && *p_ == '-') ++p_;
    if (p_ == end_ || !digit(*p_)) return false;
    if (*p_ == '0') ++p_;
    else while (p_ != end_ && digit(*p_)) ++p_;
    bool integral = true;
    if (p_ != end_ && *p_ == '.') {
      integral = false;
      if (++p_ == end_ || !digit(*p_)) return false;
      while (p_ != end_ && digit(*p_)) ++p_;
    }
    if (p_ != end_ && (*p_ == 'e' || *p_ == 'E')) {
      integral = false;
      if (++p_ != end_ && (*p_ == '+' || *p_ == '-')) ++p_;
      if (p_ == end_ || !digit(*p_)) return false;
      while (p_ != end_ && digit(*p_)) ++p_;
    }
    if (integral && *start == '-' && std::from_chars(start, p_, e.i).ec == std::errc()) e.kind = Entry::integer;
    else if (integral && *start != '-' && std::from_chars(start, p_, e.n).ec == std::errc()) e.kind = Entry::unsigned_integer;
    else if (std::from_chars(start, p_, e.x).ec == std::errc()) e.kind = Entry::floating;
    else return false;  // out of range
    return true;
  }
  static json json_of(const Entry& e) {
    return e.kind == Entry::integer ? json(e.i) : e.kind == Entry::unsigned_integer ? json(e.n) : json(e.x);
  }
  /// true, false or null.
  bool literal(json& v) {
    const auto word = [&](std::string_view w) {
      if (static_cast<std::size_t>(end_ - p_) < w.size() || std::string_view(p_, w.size()) != w) return false;
      p_ += w.size();
      return true;
    };
    if (word("true")) v = true;
    else if (word("false")) v = false;
    else if (word("null")) v = nullptr;
    else return false;
    return true;
  }
  /// The value of field f.
  bool value(Field f) {
    if (next('[')) {
      if (!is_list(f) && f != other) return false;  // an array where one value is read
      if (next(']')) return true;
      do {
        if (!element(f)) return false;
      } while (next(','));
      return next(']');
    }
    if (is_list(f)) return false;  // not an array: the general way reports it
    std::string_view s;
    Entry e;
    json v;
    if (next('"')) {
      if (!string(s)) return false;
      if (f == op) op_ = s;
      else if (f == scalar) scalar_ = s;
      else if (f == t) t_ = std::string(s);
      else if (f == id) id_ = std::string(s);
      return true;
    }
    if (number(e)) {
      if (f == t) t_ = json_of(e);
      else if (f == id) id_ = json_of(e);
      return f == t || f == id || f == other;
    }
    if (literal(v)) {
      if (f == id) id_ = std::move(v);
      return f == id || f == other;
    }
    return false;
  }
  /// One element of the array of field f.
  bool element(Field f) {
    space();
    std::string_view s;
    Entry e;
    json v;
    if (next('"')) {
      if (!string(s)) return false;
      if (f == mode) mode_.emplace_back(s);
      else if (f != other) list(f).push_back(Entry{Entry::text, 0, 0, 0, std::string(s)});
      return true;
    }
    if (number(e)) {
      if (f == mode) return false;  // not a name: the general way reports it
      if (f != other) list(f).push_back(std::move(e));
      return true;
    }
    return f == other && literal(v);
  }
  std::vector<Entry>& list(Field f) { return f == q ? q_ : f == qd ? qd_ : u_; }

  const char* p_ = nullptr;
  const char* end_ = nullptr;
  unsigned seen_ = 0;  // bit f: field f was read
  std::string op_, scalar_;
  std::vector<std::string> mode_;
  std::vector<Entry> q_, qd_, u_;
  json t_, id_;
};

/// A guard request's optional "max_trend_order": an integer from 0 to 64 (default 6, rbhd/hybrid/trend.hpp).
int max_trend_order_of(const json& req) {
  if (!req.contains("max_trend_order")) return default_trend_order;
  const json& v = req["max_trend_order"];
  RBHD_THROW_UNLESS(v.is_number_integer() && v.get<long long>() >= 0 && v.get<long long>() <= 64, "usage",
                    "max_trend_order must be an integer from 0 to 64, not " << v.dump());
  return v.get<int>();
}

template <class S> struct Models {
  std::optional<PolyhedralModel<S>> polyhedral;
  std::optional<ExpressionModel<S>> expressions;
  std::optional<ModeSet<S>> modes;
};

}  // namespace

struct Oracle::Impl {
  explicit Impl(ModelSpec s) : spec(std::move(s)), names_text(spec.K) {}
  ModelSpec spec;
  NameText names_text;
  GuardFields fields;  // answer_text's reader, reused between lines
  std::optional<SearchedModes<double>> searched;  // 𝒥 of a nonlinear model, by witness search
  std::tuple<Models<double>, Models<mp50>, Models<mp100>, Models<rational>> models;

  template <class S> Models<S>& get() {
    Models<S>& m = std::get<Models<S>>(models);
    if (!m.polyhedral && !m.expressions) {
      if (spec.polyhedral()) m.polyhedral.emplace(polyhedral_model<S>(spec));
      else m.expressions.emplace(spec);
    }
    return m;
  }

  template <class S> const PolyhedralModel<S>& polyhedral(const std::string& op) {
    Models<S>& m = get<S>();
    RBHD_THROW_UNLESS(m.polyhedral.has_value(), "not_supported",
                      op << ": this model is not polyhedral (its mass, gaps or forces vary with the state)");
    return *m.polyhedral;
  }

  /// 𝒥 of a nonlinear model by the witness search over its configuration box (rbhd/solve/witness.hpp).
  const SearchedModes<double>& search() {
    if (searched) return *searched;
    Vec<double> lo(spec.n()), hi(spec.n());
    for (Eigen::Index i = 0; i < spec.n(); ++i) {
      const auto& name = spec.coordinates[static_cast<std::size_t>(i)];
      auto it = spec.configuration_box.find(name);
      RBHD_THROW_UNLESS(it != spec.configuration_box.end(), "model_invalid",
                        spec.source << ": configuration_box: the gaps are nonlinear, so modes are found by a witness "
                                       "search over the box, which needs bounds for '" << name << "'");
      lo[i] = parse_scalar<double>(it->second.first);
      hi[i] = parse_scalar<double>(it->second.second);
    }
    searched = search_modes(ExpressionModel<double>(spec), ExpressionModel<mp50>(spec), lo, hi);
    return *searched;
  }

  /// Calls f(model) with the model of S, polyhedral or not.
  template <class S, class F> json with_model(F&& f) {
    Models<S>& m = get<S>();
    return m.polyhedral ? f(*m.polyhedral) : f(*m.expressions);
  }

  template <class S> json answer(const std::string& op, const json& req) {
    const ConstraintSet& K = spec.K;
    const Eigen::Index n = spec.n();
    const auto x = [&] { return State<S>{vector_of<S>(req, "q", n, false), vector_of<S>(req, "qd", n, false)}; };
    const auto in = [&] {
      Input<S> i;
      if (req.contains("t")) i.t = parse_scalar<S>(text_of(req["t"], "t"));
      i.u = vector_of<S>(req, "u", spec.p(), true);
      return i;
    };
    json r;
    if (op == "modes" || op == "transitions") {
      std::vector<Mode> list;
      json modes_json = json::array(), excluded = json::array();
      bool exact = false;
      if (spec.polyhedral()) {
        Models<S>& m = get<S>();
        if (!m.modes) m.modes = modes(polyhedral<S>(op));
        for (const auto& w : m.modes->modes) {
          list.push_back(w.mode);
          modes_json.push_back({{"mode", names(K, w.mode)}, {"label", K.label(w.mode)}, {"witness", {{"q", numbers(w.q)}}}});
        }
        for (const auto& e : m.modes->excluded)
          excluded.push_back({{"normals", names(K, e.normals)}, {"farkas", numbers(e.farkas)}});
        exact = m.modes->exact;
      } else {
        const SearchedModes<double>& found = search();
        for (const auto& [mode, q] : found.modes) {
          list.push_back(mode);
          modes_json.push_back({{"mode", names(K, mode)}, {"label", K.label(mode)}, {"witness", {{"q", numbers(vec_cast<S>(q))}}}});
        }
        for (Mode N : found.no_witness_found) excluded.push_back({{"normals", names(K, N)}, {"reason", "no witness found"}});
      }
      if (op == "modes") {
        r["modes"] = modes_json;
        r["excluded"] = excluded;
        r["count"] = list.size();
        r["exact"] = exact;
      } else {
        const auto G = transitions(list);
        r["transitions"] = json::array();
        for (const auto& t : G) r["transitions"].push_back({{"from", names(K, t.from)}, {"to", names(K, t.to)}});
        r["count"] = G.size();
        r["exact"] = exact;
      }
    } else if (op == "achievable") {
      AchievableSet<S> A;
      if (spec.polyhedral()) {
        A = achievable(polyhedral<S>(op), in());
      } else {  // a lower bound, by the guard at searched states (rbhd/solve/witness.hpp)
        const SearchedModes<double>& found = search();
        std::vector<Mode> list;
        for (const auto& w : found.modes) list.push_back(w.first);
        A = search_achievable(*get<S>().expressions, found.modes, transitions(list), in());
      }
      r["achievable"] = json::array();
      for (const auto& t : A.transitions)
        r["achievable"].push_back({{"from", names(K, t.from)}, {"to", names(K, t.to)},
                                   {"case", t.kind == Case::impulsive ? "impulsive" : "non-impulsive"},
                                   {"witness", {{"q", numbers(t.q)}, {"qd", numbers(t.qd)}}}});
      r["count"] = A.transitions.size();
      r["exact"] = A.exact;
    } else if (op == "domain") {
      const Mode I = mode_of(K, req, "mode");
      return with_model<S>([&](const auto& model) {
        const auto d = domain(model, I, x());
        json o{{"in_domain", d.in_domain}, {"violations", json::array()}};
        for (const auto& v : d.violations)
          o["violations"].push_back({{"constraint", K[v.constraint].name},
                                     {"kind", v.kind == DomainViolation<S>::Kind::gap ? "gap" : "velocity"},
                                     {"value", number(v.value)}});
        return o;
      });
    } else if (op == "flow") {
      const Mode I = mode_of(K, req, "mode");
      const Slip s = slip_of(K, req);
      return with_model<S>([&](const auto& model) {
        const auto f = flow(model, I, x(), in(), s);
        return json{{"qdd", numbers(f.qdd)},          {"lambda", by_name(K, I, f.lambda)},
                    {"U", by_name(K, I, f.U)},        {"slip", slips(K, f.slip)},
                    {"motion_unique", f.motion_unique}, {"force_unique", f.force_unique}};
      });
    } else if (op == "reset") {
      const Mode I = mode_of(K, req, "from"), J = mode_of(K, req, "to");
      const Slip s = slip_of(K, req);
      return with_model<S>([&](const auto& model) {
        const auto R = reset(model, I, J, x(), s);
        return json{{"q", numbers(R.q)},           {"qd", numbers(R.qd)},
                    {"impulse", by_name(K, J, R.impulse)}, {"slip", slips(K, R.slip)},
                    {"motion_unique", R.motion_unique}, {"force_unique", R.force_unique}};
      });
    } else if (op == "guard") {
      const Mode I = mode_of(K, req, "mode");
      return with_model<S>([&](const auto& model) {
        std::string text;  // one writer for both paths: answer_text writes the same object directly
        put_guard(text, names_text, guard(model, I, x(), in(), max_trend_order_of(req)), nullptr);
        return json::parse(text);
      });
    } else if (op == "simulate") {
      if constexpr (ScalarTraits<S>::is_exact) {
        throw Error("not_supported", "simulate integrates flows and locates events in floating point: use scalar double, mp50 or mp100");
      } else {
        const Mode I = mode_of(K, req, "mode");
        return with_model<S>([&](const auto& model) { return simulation<S>(model, I, x(), in(), req); });
      }
    } else if (op == "check") {
      r = check<S>();
    } else {
      throw Error("unknown_op", "unknown op '" + op + "' (modes, transitions, achievable, domain, flow, reset, guard, simulate, check)");
    }
    return r;
  }

  /// answer_text's fast path: a guard request in double, read by `fields` and answered as text.
  /// False (and nothing written) unless `line` is such a request and its answer is not an error; the
  /// general way then answers it, so errors keep their order of checks and their messages.
  bool guard_text(const std::string& line, std::string& out) {
    using F = GuardFields;
    if (line.find("guard") == std::string::npos) return false;  // no need to read other ops twice
    if (!fields.read(line) || !fields.has(F::op) || fields.op_name() != "guard" ||
        (fields.has(F::scalar) && fields.scalar_name() != "double") || !fields.has(F::mode) || !fields.has(F::q) ||
        !fields.has(F::qd))
      return false;
    const auto sized = [&](F::Field f, Eigen::Index size) { return static_cast<Eigen::Index>(fields.entries(f).size()) == size; };
    if (!sized(F::q, spec.n()) || !sized(F::qd, spec.n()) || (fields.has(F::u) && !sized(F::u, spec.p()))) return false;
    const auto vector = [&](F::Field f) {  // as vector_of<double> reads the JSON values
      const auto& entries = fields.entries(f);
      Vec<double> v(static_cast<Eigen::Index>(entries.size()));
      for (std::size_t i = 0; i < entries.size(); ++i) {
        const F::Entry& e = entries[i];
        v[static_cast<Eigen::Index>(i)] = e.kind == F::Entry::integer            ? static_cast<double>(e.i)
                                          : e.kind == F::Entry::unsigned_integer ? static_cast<double>(e.n)
                                          : e.kind == F::Entry::floating         ? e.x
                                                                                 : parse_scalar<double>(e.s);
      }
      return v;
    };
    try {
      Mode I;
      for (const auto& name : fields.mode_names()) I = I.with(spec.K.index(name));
      const State<double> x{vector(F::q), vector(F::qd)};
      Input<double> in;
      if (fields.has(F::t)) in.t = parse_scalar<double>(text_of(fields.t_value(), "t"));
      in.u = fields.has(F::u) ? vector(F::u) : Vec<double>::Zero(spec.p());
      Models<double>& m = get<double>();
      const GuardResult<double> g = m.polyhedral ? guard(*m.polyhedral, I, x, in) : guard(*m.expressions, I, x, in);
      const std::string id = fields.id_value().is_null() ? std::string() : fields.id_value().dump();
      put_guard(out, names_text, g, id.empty() ? nullptr : &id);
      return true;
    } catch (const std::exception&) {
      return false;  // an error answer: the general way gives it
    }
  }

  /// The execution (rbhd/hybrid/simulate.hpp) from (mode, q, qd) at t with the constant input u,
  /// until `until`; options tol, max_step, samples, max_events, output_step and, with "trajectory":
  /// true, the dense output points.
  template <class S, class Mdl> json simulation(const Mdl& model, Mode I, const State<S>& x0, const Input<S>& in, const json& req) {
    const ConstraintSet& K = spec.K;
    const auto scalar = [&](const char* key, const S& otherwise) {
      return req.contains(key) ? parse_scalar<S>(text_of(req[key], key)) : otherwise;
    };
    RBHD_THROW_UNLESS(req.contains("until"), "dimension_mismatch", "simulate needs \"until\", the final time");
    const S until = scalar("until", S(0));
    SimulationOptions<S> o;
    o.tol = scalar("tol", S(0));
    o.max_step = scalar("max_step", S(0));
    o.output_step = scalar("output_step", S(0));
    if (req.contains("samples")) o.samples = req["samples"].get<int>();
    if (req.contains("max_events")) o.max_events = req["max_events"].get<std::size_t>();
    o.record = req.value("trajectory", false);
    RBHD_THROW_UNLESS(!(o.tol < S(0)) && !(o.max_step < S(0)) && !(o.output_step < S(0)) && o.samples >= 1, "usage",
                      "simulate: tol, max_step and output_step must be ≥ 0 and samples ≥ 1");
    const Vec<S> u = in.u;
    const InputFunction<S> input = [u](const S&) { return u; };
    const Simulation<S> run = simulate(model, I, x0, input, until, o, in.t);
    json events = json::array();
    for (const auto& e : run.events) {
      json j{{"t", number(e.t)}, {"j", e.j}, {"from", names(K, e.from)}, {"to", names(K, e.to)},
             {"case", e.kind == Case::impulsive ? "impulsive" : "non-impulsive"}, {"cause", to_string(e.cause)},
             {"q", numbers(e.q)}, {"qd_minus", numbers(e.qd_minus)}, {"qd_plus", numbers(e.qd_plus)},
             {"impulse", e.impulse.size() ? by_name(K, e.to, e.impulse) : json::object()}, {"slip", slips(K, e.slip)}};
      j["constraint"] = e.constraint ? json(K[*e.constraint].name) : json();
      events.push_back(std::move(j));
    }
    json arcs = json::array();
    for (const auto& a : run.arcs)
      arcs.push_back({{"t0", number(a.t0)}, {"t1", number(a.t1)}, {"j", a.j}, {"mode", names(K, a.mode)}, {"slip", slips(K, a.slip)}});
    json out{{"events", events}, {"arcs", arcs}, {"status", to_string(run.status)}, {"message", run.message},
             {"final", {{"t", number(run.t)}, {"mode", names(K, run.mode)}, {"q", numbers(run.x.q)}, {"qd", numbers(run.x.qd)}}},
             {"stats", {{"steps", run.stats.steps}, {"evaluations", run.stats.evaluations},
                        {"projections", run.stats.projections}, {"events", run.events.size()}}}};
    out["accumulation_time"] = run.accumulation_time ? number(*run.accumulation_time) : json();
    if (run.status == SimulationStatus::ambiguous || run.status == SimulationStatus::no_admissible_mode) {
      out["admissible"] = json::array();
      for (const auto& c : run.admissible) out["admissible"].push_back({{"mode", names(K, c.mode)}, {"slip", slips(K, c.slip)}});
    }
    if (o.record) {
      json tr = json::array();
      for (const auto& p : run.trajectory)
        tr.push_back({{"t", number(p.t)}, {"j", p.j}, {"mode", names(K, p.mode)}, {"q", numbers(p.q)}, {"qd", numbers(p.qd)},
                      {"lambda", by_name(K, p.mode, p.lambda)}, {"gaps", numbers(p.gaps)}});
      out["trajectory"] = std::move(tr);
    }
    return out;
  }

  /// Model validation: M symmetric positive definite at sample configurations (q = 0 and the corners
  /// and centre of the configuration box), derived Jacobians against central differences in mp100,
  /// and the polyhedral structure.
  template <class S> json check() {
    json problems = json::array();
    std::vector<Vec<S>> samples{Vec<S>::Zero(spec.n())};
    if (!spec.configuration_box.empty()) {
      Vec<S> lo = Vec<S>::Zero(spec.n()), hi = lo;
      for (Eigen::Index i = 0; i < spec.n(); ++i) {
        auto it = spec.configuration_box.find(spec.coordinates[static_cast<std::size_t>(i)]);
        if (it == spec.configuration_box.end()) continue;
        lo[i] = parse_scalar<S>(it->second.first);
        hi[i] = parse_scalar<S>(it->second.second);
        if (!(lo[i] < hi[i])) problems.push_back({{"code", "model_invalid"}, {"message", "configuration_box." + spec.coordinates[static_cast<std::size_t>(i)] + " is empty"}});
      }
      samples.push_back((lo + hi) / S(2));
      for (std::uint64_t c = 0; c < (std::uint64_t{1} << std::min<Eigen::Index>(spec.n(), 10)); ++c) {
        Vec<S> q(spec.n());
        for (Eigen::Index i = 0; i < spec.n(); ++i) q[i] = ((c >> i) & 1u) ? hi[i] : lo[i];
        samples.push_back(q);
      }
    }
    const ExpressionModel<S> e(spec);
    for (const auto& q : samples) {
      const Mat<S> M = e.mass(q);
      if (!is_symmetric_positive_definite<S>(M)) {
        std::string where;
        for (Eigen::Index i = 0; i < q.size(); ++i) where += (i ? ", " : "") + to_string<S>(q[i]);
        problems.push_back({{"code", "model_invalid"}, {"message", "mass matrix is not symmetric positive definite at q = (" + where + ")"}});
      }
    }
    // Derived Jacobians ∂a_k/∂q against central differences in mp100 (h = 1e-30: error O(h²)).
    const ExpressionModel<mp100> hi(spec);
    const mp100 h("1e-30"), tolerance("1e-40");
    for (const auto& q : samples) {
      const Vec<mp100> x = vec_cast<mp100>(q);
      Mat<mp100> A;
      try {
        A = hi.rows(x);
      } catch (const Error& e) {
        problems.push_back({{"code", e.code()}, {"message", e.what()}});
        continue;
      }
      for (Eigen::Index j = 0; j < x.size(); ++j) {
        Vec<mp100> e = Vec<mp100>::Zero(x.size());
        e[j] = h;
        const Vec<mp100> fd = (hi.gaps(Vec<mp100>(x + e)) - hi.gaps(Vec<mp100>(x - e))) / (2 * h);
        for (std::size_t k = 0; k < spec.K.size(); ++k) {
          const auto kk = static_cast<Eigen::Index>(k);
          if (spec.K.is_normal(k) && abs(A(kk, j) - fd[kk]) > tolerance * (1 + abs(fd[kk])))
            problems.push_back({{"code", "model_invalid"},
                                {"message", "gap of '" + spec.K[k].name + "': ∂/∂" + spec.coordinates[static_cast<std::size_t>(j)] +
                                                " by AD differs from central differences at a sample point"}});
        }
      }
    }
    return json{{"valid", problems.empty()}, {"problems", problems}, {"polyhedral", spec.polyhedral()}};
  }
};

Oracle::Oracle(ModelSpec spec) : impl_(std::make_unique<Impl>(std::move(spec))) {}
Oracle::~Oracle() = default;
const ModelSpec& Oracle::spec() const { return impl_->spec; }

json Oracle::answer(const json& request) {
  json id = request.is_object() && request.contains("id") ? request["id"] : json();
  json out;
  try {
    RBHD_THROW_UNLESS(request.is_object(), "parse_error", "a request is a JSON object");
    RBHD_THROW_UNLESS(request.contains("op") && request["op"].is_string(), "unknown_op", "the request needs \"op\"");
    const std::string op = request["op"].get<std::string>();
    const std::string scalar = request.value("scalar", std::string("double"));
    if (scalar == "double") out = impl_->answer<double>(op, request);
    else if (scalar == "mp50") out = impl_->answer<mp50>(op, request);
    else if (scalar == "mp100") out = impl_->answer<mp100>(op, request);
    else if (scalar == "rational") out = impl_->answer<rational>(op, request);
    else throw Error("usage", "unknown scalar '" + scalar + "' (double, mp50, mp100, rational)");
    out["ok"] = true;
  } catch (const Error& e) {
    out = json{{"ok", false}, {"error", {{"code", e.code()}, {"message", e.what()}}}};
  } catch (const json::exception& e) {
    out = json{{"ok", false}, {"error", {{"code", "parse_error"}, {"message", e.what()}}}};
  } catch (const std::exception& e) {  // an internal invariant: report it, keep the stream going
    out = json{{"ok", false}, {"error", {{"code", "internal_error"}, {"message", e.what()}}}};
  }
  if (!id.is_null()) out["id"] = id;
  return out;
}

json Oracle::answer_line(const std::string& line) {
  json request;
  try {
    request = json::parse(line);
  } catch (const json::exception& e) {  // a syntax error, or a number out of range (1e400)
    return json{{"ok", false}, {"error", {{"code", "parse_error"}, {"message", std::string("malformed JSON: ") + e.what()}}}};
  }
  return answer(request);
}

void Oracle::answer_text(const std::string& line, std::string& out) {
  if (!impl_->guard_text(line, out)) out += answer_line(line).dump();
}

}  // namespace rbhd
