// The oracle (rbhd/io/oracle.hpp): the dispatch of a request to its op (by the registry,
// rbhd/io/operations.hpp) and scalar, and the answer's envelope ("ok", "id", errors). Reading and
// writing JSON is src/oracle/codec.hpp; each op is in src/oracle/op_*.cpp, model validation in
// src/model_check.cpp.
#include "rbhd/io/oracle.hpp"

#include "oracle/context.hpp"
#include "rbhd/io/operations.hpp"

namespace rbhd {

bool is_query_error(const std::string& code) {
  return code != "parse_error" && code != "model_invalid" && code != "usage";
}

namespace oracle {

const SearchedModes<double>& Context::search() {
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

namespace {

template <class S, class R, class W> void answer_op(Context& c, const Operation& op, const R& r, W& w) {
  switch (op.op) {
    case Op::modes:
    case Op::transitions: modes_op<S>(c, op.name, r, w); return;
    case Op::achievable: achievable_op<S>(c, r, w); return;
    case Op::domain: domain_op<S>(c, r, w); return;
    case Op::flow: flow_op<S>(c, r, w); return;
    case Op::reset: reset_op<S>(c, r, w); return;
    case Op::guard: guard_op<S>(c, r, w); return;
    case Op::simulate: simulate_op<S>(c, r, w); return;
    case Op::check: check_op<S>(c.spec, w); return;
    case Op::compare:
      if constexpr (std::is_same_v<R, JsonRequest>) compare_op<S>(c, r, w);
      else throw NotFast();  // its rows are arrays of arrays: the JSON tree reads them
      return;
  }
}

/// The op of a request's "op" (unknown_op if the registry, rbhd/io/operations.hpp, has none).
const Operation& operation_named(std::string_view name) {
  if (const Operation* op = find_operation(name)) return *op;
  throw Error("unknown_op", "unknown op '" + std::string(name) + "' (" + operation_names() + ")");
}

/// A field the op does not read (its registry entry) is a usage error: a misspelt "uu" must not
/// leave u at zero.
template <class R> void check_fields(const Operation& op, const R& r) {
  r.for_each_key([&](std::string_view key) {
    for (const Field& f : envelope_fields())
      if (f.name == key) return;
    if (op.reads(key)) return;
    if constexpr (std::is_same_v<R, FastRequest>) throw NotFast();  // the general way words the error
    std::string reads;
    for (const Field& f : envelope_fields()) reads += (reads.empty() ? "" : ", ") + std::string(f.name);
    for (const Field& f : op.fields) reads += ", " + std::string(f.name);
    throw Error("usage", "unknown field \"" + std::string(key) + "\" for op " + std::string(op.name) + " (it reads: " + reads + ")");
  });
}

/// "auto" (the default): rational for the set-valued ops of a polyhedral model, which are then exact,
/// double otherwise.
std::string_view resolve(std::string_view scalar, const Operation& op, const ModelSpec& spec) {
  if (scalar != "auto") return scalar;
  return op.set_valued && spec.polyhedral() ? "rational" : "double";
}

template <class R, class W> void answer_op(Context& c, const Operation& op, std::string_view requested, const R& r, W& w) {
  check_fields(op, r);
  const std::string_view scalar = resolve(requested, op, c.spec);
  if (scalar == "double") answer_op<double>(c, op, r, w);
  else if (scalar == "mp50") answer_op<mp50>(c, op, r, w);
  else if (scalar == "mp100") answer_op<mp100>(c, op, r, w);
  else if (scalar == "rational") answer_op<rational>(c, op, r, w);
  else throw Error("usage", "unknown scalar '" + std::string(scalar) + "' (auto, double, mp50, mp100, rational)");
}

json error(const std::string& code, const std::string& message) {
  return json{{"ok", false}, {"error", {{"code", code}, {"message", message}}}};
}

}  // namespace
}  // namespace oracle

struct Oracle::Impl : oracle::Context {
  using Context::Context;
};

Oracle::Oracle(ModelSpec spec) : impl_(std::make_unique<Impl>(std::move(spec))) {}
Oracle::~Oracle() = default;
const ModelSpec& Oracle::spec() const { return impl_->spec; }
void Oracle::on_progress(std::function<void(const std::string&, std::size_t)> f) { impl_->progress = std::move(f); }

void Oracle::write(const nlohmann::json& request, AnswerWriter& w) {
  using oracle::json;
  try {
    RBHD_THROW_UNLESS(request.is_object(), "parse_error", "a request is a JSON object");
    RBHD_THROW_UNLESS(request.contains("op") && request["op"].is_string(), "unknown_op", "the request needs \"op\"");
    const std::string name = request["op"].get<std::string>();
    const std::string scalar = request.value("scalar", std::string("auto"));
    const Operation& op = oracle::operation_named(name);
    oracle::answer_op(*impl_, op, scalar, oracle::JsonRequest(request, op), w);
  } catch (const Error&) {
    throw;
  } catch (const json::exception& e) {
    throw Error("parse_error", e.what());
  } catch (const std::exception& e) {  // an internal invariant: report it, keep the stream going
    throw Error("internal_error", e.what());
  }
}

nlohmann::json Oracle::answer(const nlohmann::json& request) {
  using oracle::json;
  json id = request.is_object() && request.contains("id") ? request["id"] : json();
  json out;
  try {
    oracle::TreeWriter w(impl_->names);
    write(request, w);
    out = w.take();
    out["ok"] = true;
  } catch (const Error& e) {
    out = oracle::error(e.code(), e.what());
  }
  if (!id.is_null()) out["id"] = id;
  return out;
}

nlohmann::json Oracle::answer_line(const std::string& line) {
  nlohmann::json request;
  try {
    request = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number out of range (1e400)
    return oracle::error("parse_error", std::string("malformed JSON: ") + e.what());
  }
  return answer(request);
}

void Oracle::answer_text(const std::string& line, std::string& out) {
  using oracle::json;
  // The fast way: a flat request line read by simdjson, its answer written directly. Any error, or
  // any line it does not read, takes the general way, whose answer it would have been.
  oracle::FastRequest& r = impl_->fast;
  const std::size_t start = out.size();
  if (r.read(line)) {
    try {
      oracle::TextWriter w(out, impl_->names);
      if (!r.id_text().empty()) w.add_top_level("id", r.id_text());
      w.add_top_level("ok", "true");
      oracle::answer_op(*impl_, oracle::operation_named(r.op()), r.scalar(), r, w);
      return;
    } catch (const oracle::NotFast&) {
      out.resize(start);
    } catch (const Error&) {
      out.resize(start);
    } catch (const std::exception& e) {  // a failed internal invariant: the general way's answer, without doing the op again
      out.resize(start);
      json a = oracle::error("internal_error", e.what());
      if (!r.id_text().empty()) a["id"] = json::parse(r.id_text());
      out += json_text(a);
      return;
    }
  }
  out += json_text(answer_line(line));
}

}  // namespace rbhd
