// The codec's readers (src/oracle/codec.hpp): requests as nlohmann::json trees (the general way, with
// the error messages) and request lines by simdjson On-Demand (the fast way).
#include "oracle/codec.hpp"

#include "rbhd/io/oracle.hpp"

#include <algorithm>
#include <simdjson.h>

namespace rbhd::oracle {

// ---- the general way -----------------------------------------------------------------------------

const char* JsonRequest::declared(const char* key) const {
  if (!op_.reads(key))
    throw std::logic_error("rbhd internal invariant violated: op " + std::string(op_.name) + " reads the field \"" + key +
                           "\", which its entry in the registry of operations (src/oracle/operations.cpp) does not declare");
  return key;
}

Mode JsonRequest::mode(const ConstraintSet& K, const char* key) const {
  RBHD_THROW_UNLESS(r_.contains(declared(key)), "not_a_mode", "the request needs \"" << key << "\", an array of constraint names");
  const json& a = r_[key];
  RBHD_THROW_UNLESS(a.is_array(), "not_a_mode", "\"" << key << "\" must be an array of constraint names");
  for (const auto& x : a) RBHD_THROW_UNLESS(x.is_string(), "not_a_mode", "\"" << key << "\" must hold constraint names");
  Mode I;
  for (const auto& x : a) I = I.with(K.index(x.get<std::string>()));  // names only: labels are for people
  return I;
}

template <class S> Vec<S> JsonRequest::vector(const char* key, Eigen::Index size, bool optional) const {
  if (!r_.contains(declared(key))) {
    RBHD_THROW_UNLESS(optional, "dimension_mismatch", "the request needs \"" << key << "\" with " << size << " entries");
    return Vec<S>::Zero(size);
  }
  const json& a = r_[key];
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

Slip JsonRequest::slip(const ConstraintSet& K) const {
  Slip s;
  if (!r_.contains(declared("slip"))) return s;
  RBHD_THROW_UNLESS(r_["slip"].is_object(), "slip_required", "\"slip\" must be an object {name: ±1}");
  for (const auto& [name, value] : r_["slip"].items()) {
    RBHD_THROW_UNLESS(value.is_number_integer() && (value.get<int>() == 1 || value.get<int>() == -1), "slip_required",
                      "slip of '" << name << "' must be 1 or -1");
    const std::size_t i = K.index(name);
    RBHD_THROW_UNLESS(!K.is_normal(i), "slip_required", "'" << name << "' is a normal constraint; only tangential rows slip");
    s[i] = value.get<int>();
  }
  return s;
}

int JsonRequest::integer_in(const char* key, int lo, int hi) const {
  const json& v = r_[declared(key)];
  RBHD_THROW_UNLESS(v.is_number_integer() && v.get<long long>() >= lo && v.get<long long>() <= hi, "usage",
                    key << " must be an integer from " << lo << " to " << hi << ", not " << json_text(v));
  return v.get<int>();
}

// ---- the fast way --------------------------------------------------------------------------------

namespace od = simdjson::ondemand;

struct FastRequest::Parser {
  od::parser parser;
  std::vector<char> buffer;  // the line and simdjson's padding
};

FastRequest::FastRequest() : parser_(std::make_unique<Parser>()) {}
FastRequest::~FastRequest() = default;

namespace {

/// A number, typed as json::parse types it (Number): simdjson checks the grammar and the range
/// (1e400 is an error, as for json::parse), types integers by whether they fit 64 bits and rounds
/// the others to nearest, as strtod does. (-0 is the integer 0 for both.)
bool read_number(od::value& v, Number& n) {
  od::number x;
  if (v.get_number().get(x)) return false;
  switch (x.get_number_type()) {
    case od::number_type::signed_integer: n.kind = Number::integer, n.i = x.get_int64(); break;
    case od::number_type::unsigned_integer: n.kind = Number::unsigned_integer, n.u = x.get_uint64(); break;
    default: n.kind = Number::floating, n.x = x.get_double();
  }
  return true;
}

bool read_scalar(od::value& v, Scalar& s) {
  od::json_type type;
  if (v.type().get(type)) return false;
  switch (type) {
    case od::json_type::string: s.kind = Scalar::string; return !v.get_string().get(s.s);
    case od::json_type::number: s.kind = Scalar::number; return read_number(v, s.n);
    case od::json_type::boolean: s.kind = Scalar::boolean; return !v.get_bool().get(s.b);
    case od::json_type::null: {
      bool null = false;
      s.kind = Scalar::null;
      return !v.is_null().get(null) && null;
    }
    default: return false;  // an array or object inside a field: the general way
  }
}

}  // namespace

bool FastRequest::read(const std::string& line) {
  count_ = 0;
  id_text_.clear();
  auto& buffer = parser_->buffer;
  if (buffer.size() < line.size() + simdjson::SIMDJSON_PADDING) buffer.resize(line.size() + simdjson::SIMDJSON_PADDING);
  std::copy(line.begin(), line.end(), buffer.begin());
  od::document doc;
  od::object object;
  if (parser_->parser.iterate(buffer.data(), line.size(), buffer.size()).get(doc) || doc.get_object().get(object)) return false;
  for (auto member : object) {
    od::field f;
    std::string_view key;
    if (std::move(member).get(f) || f.unescaped_key().get(key) || find(key)) return false;  // a key twice: json::parse keeps the last
    if (count_ == fields_.size()) fields_.emplace_back();
    Field& field = fields_[count_++];
    field.key = key;
    field.items.clear();
    field.keys.clear();
    od::value v = f.value();
    od::json_type type;
    if (v.type().get(type)) return false;
    if (type == od::json_type::array) {
      field.shape = Field::array;
      od::array a;
      if (v.get_array().get(a)) return false;
      for (auto element : a) {
        od::value e;
        if (std::move(element).get(e) || !read_scalar(e, field.items.emplace_back())) return false;
      }
    } else if (type == od::json_type::object) {
      field.shape = Field::object;
      od::object o;
      if (v.get_object().get(o)) return false;
      for (auto m : o) {
        od::field g;
        std::string_view k;
        if (std::move(m).get(g) || g.unescaped_key().get(k) || std::find(field.keys.begin(), field.keys.end(), k) != field.keys.end())
          return false;
        field.keys.push_back(k);
        od::value e = g.value();
        if (!read_scalar(e, field.items.emplace_back())) return false;
      }
    } else {
      field.shape = Field::scalar;
      if (!read_scalar(v, field.value)) return false;
    }
  }
  const char* after = nullptr;
  if (doc.current_location().get(after) != simdjson::OUT_OF_BOUNDS) return false;  // text after the object
  if (const Field* id = find("id")) {
    if (id->shape != Field::scalar) return false;
    if (id->value.kind != Scalar::null) put_scalar(id_text_, id->value);
  }
  return true;
}

const FastRequest::Field* FastRequest::find(std::string_view key) const {
  for (std::size_t i = 0; i < count_; ++i)
    if (fields_[i].key == key) return &fields_[i];
  return nullptr;
}

const Scalar& FastRequest::scalar_field(const char* key) const {
  const Field* f = find(key);
  if (!f || f->shape != Field::scalar) throw NotFast();
  return f->value;
}

std::string_view FastRequest::op() const {
  const Scalar& s = scalar_field("op");
  if (s.kind != Scalar::string) throw NotFast();
  return s.s;
}

std::string_view FastRequest::scalar() const {
  if (!has("scalar")) return "auto";
  const Scalar& s = scalar_field("scalar");
  if (s.kind != Scalar::string) throw NotFast();
  return s.s;
}

Mode FastRequest::mode(const ConstraintSet& K, const char* key) const {
  const Field* f = find(key);
  if (!f || f->shape != Field::array) throw NotFast();
  Mode I;
  for (const Scalar& s : f->items) {
    if (s.kind != Scalar::string) throw NotFast();
    I = I.with(K.index(std::string(s.s)));  // unknown_constraint: the general way answers it
  }
  return I;
}

template <class S> Vec<S> FastRequest::vector(const char* key, Eigen::Index size, bool optional) const {
  const Field* f = find(key);
  if (!f) {
    if (!optional) throw NotFast();
    return Vec<S>::Zero(size);
  }
  if (f->shape != Field::array || static_cast<Eigen::Index>(f->items.size()) != size) throw NotFast();
  Vec<S> v(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    const Scalar& s = f->items[static_cast<std::size_t>(i)];
    if constexpr (std::is_same_v<S, double>) {
      if (s.kind == Scalar::number) {
        v[i] = s.n.value();
        continue;
      }
    }
    v[i] = parse_scalar<S>(text_of(s));
  }
  return v;
}

template <class S> S FastRequest::scalar(const char* key) const { return parse_scalar<S>(text_of(scalar_field(key))); }

Slip FastRequest::slip(const ConstraintSet& K) const {
  Slip s;
  const Field* f = find("slip");
  if (!f) return s;
  if (f->shape != Field::object) throw NotFast();
  for (std::size_t j = 0; j < f->keys.size(); ++j) {
    const Scalar& v = f->items[j];
    const std::size_t i = K.index(std::string(f->keys[j]));
    if (v.kind != Scalar::number || K.is_normal(i)) throw NotFast();
    if (!(v.n.kind == Number::integer && v.n.i == -1) && !(v.n.kind == Number::unsigned_integer && v.n.u == 1)) throw NotFast();
    s[i] = v.n.kind == Number::integer ? -1 : 1;
  }
  return s;
}

namespace {
/// An integer in [lo, hi], or NotFast.
std::int64_t integer(const Scalar& s, std::int64_t lo, std::int64_t hi) {
  if (s.kind != Scalar::number) throw NotFast();
  const Number& n = s.n;
  if (n.kind == Number::integer && n.i >= lo && n.i <= hi) return n.i;
  if (n.kind == Number::unsigned_integer && hi >= 0 && n.u <= static_cast<std::uint64_t>(hi)) return static_cast<std::int64_t>(n.u);
  throw NotFast();
}
}  // namespace

int FastRequest::integer_in(const char* key, int lo, int hi) const { return static_cast<int>(integer(scalar_field(key), lo, hi)); }
int FastRequest::to_int(const char* key) const {
  return static_cast<int>(integer(scalar_field(key), std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}
std::size_t FastRequest::to_size(const char* key) const {
  return static_cast<std::size_t>(integer(scalar_field(key), 0, std::numeric_limits<std::int64_t>::max()));
}
bool FastRequest::flag(const char* key, bool otherwise) const {
  if (!has(key)) return otherwise;
  const Scalar& s = scalar_field(key);
  if (s.kind != Scalar::boolean) throw NotFast();
  return s.b;
}
std::string FastRequest::text(const char* key, const std::string& otherwise) const {
  if (!has(key)) return otherwise;
  const Scalar& s = scalar_field(key);
  if (s.kind != Scalar::string) throw NotFast();
  return std::string(s.s);
}

#define RBHD_READ(S)                                                                              \
  template Vec<S> JsonRequest::vector<S>(const char*, Eigen::Index, bool) const;                 \
  template Vec<S> FastRequest::vector<S>(const char*, Eigen::Index, bool) const;                 \
  template S FastRequest::scalar<S>(const char*) const;
RBHD_READ(double)
RBHD_READ(mp50)
RBHD_READ(mp100)
RBHD_READ(rational)
#undef RBHD_READ

}  // namespace rbhd::oracle
