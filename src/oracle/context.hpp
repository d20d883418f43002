// What the oracle's ops share: the model spec, its models in each scalar (built on first use), the
// witness search of a nonlinear model's modes, and K's names for the writers. Each op reads its
// request from R (JsonRequest or FastRequest) and writes its answer to W (AnswerWriter or TextWriter),
// src/oracle/codec.hpp; the dispatch is src/oracle/oracle.cpp.
#pragma once

#include "oracle/codec.hpp"

#include "rbhd/io/expression_model.hpp"
#include "rbhd/rbhd.hpp"
#include "rbhd/hybrid/snap.hpp"
#include "rbhd/hybrid/witness.hpp"

#include <functional>
#include <optional>
#include <string_view>
#include <tuple>

namespace rbhd::oracle {

template <class S> struct Models {
  std::optional<PolyhedralModel<S>> polyhedral;
  std::optional<ExpressionModel<S>> expressions;
  std::optional<ModeSet<S>> modes;
};

struct Context {
  explicit Context(ModelSpec s) : spec(std::move(s)), names(spec.K) {}
  ModelSpec spec;
  Names names;
  FastRequest fast;  // answer_text's reader, reused between lines
  std::optional<SearchedModes<double>> searched;
  std::tuple<Models<double>, Models<mp50>, Models<mp100>, Models<rational>> models;
  /// Where simulate reports its progress (Oracle::on_progress); empty: nowhere.
  std::function<void(const std::string& t, std::size_t events)> progress;

  template <class S> Models<S>& get() {
    Models<S>& m = std::get<Models<S>>(models);
    if (!m.polyhedral && !m.expressions) {
      if (spec.polyhedral()) m.polyhedral.emplace(polyhedral_model<S>(spec));
      else m.expressions.emplace(spec);
    }
    return m;
  }
  template <class S> const PolyhedralModel<S>& polyhedral(std::string_view op) {
    Models<S>& m = get<S>();
    RBHD_THROW_UNLESS(m.polyhedral.has_value(), "not_supported",
                      op << ": this model is not polyhedral (its mass, gaps or forces vary with the state)");
    return *m.polyhedral;
  }
  /// Calls f(model) with the model of S, polyhedral or not.
  template <class S, class F> decltype(auto) with_model(F&& f) {
    Models<S>& m = get<S>();
    return m.polyhedral ? f(*m.polyhedral) : f(*m.expressions);
  }
  /// 𝒥 of a nonlinear model by the witness search over its configuration box (rbhd/hybrid/witness.hpp).
  const SearchedModes<double>& search();

  /// A request's state (q, qd) and input (t, u).
  template <class S, class R> State<S> state(const R& r) const {
    return State<S>{r.template vector<S>("q", spec.n(), false), r.template vector<S>("qd", spec.n(), false)};
  }
  /// The request's state moved into D_I by snap (rbhd/hybrid/snap.hpp) when it asks: "snap": true,
  /// with "snap_distance" ρ (default default_snap_distance, 8·2⁻⁵² relative); `snapped` then holds
  /// the move, for the answer's "snapped". Without "snap", the state as given ("snap_distance" alone
  /// is a usage error: it would be silently ignored).
  template <class S, class R, class Mdl>
  State<S> state(const R& r, const Mdl& model, Mode I, const Input<S>& in, std::optional<Snapped<S>>& snapped) const {
    const bool asked = r.flag("snap", false);
    RBHD_THROW_UNLESS(asked || !r.has("snap_distance"), "usage", "\"snap_distance\" needs \"snap\": true");
    if (!asked) return state<S>(r);
    return snapped_state(r, model, I, in, snapped);
  }
  /// The request's state snapped into D_I whether or not it asks (an answer asked again in a wider
  /// scalar, oracle/op_state.cpp): with its "snap_distance" if it gives one.
  template <class S, class R, class Mdl>
  State<S> snapped_state(const R& r, const Mdl& model, Mode I, const Input<S>& in, std::optional<Snapped<S>>& snapped) const {
    const S rho = r.has("snap_distance") ? r.template scalar<S>("snap_distance") : default_snap_distance<S>();
    snapped = snap(model, I, state<S>(r), in, rho);
    return snapped->x;
  }
  template <class S, class R> Input<S> input(const R& r) const {
    Input<S> in;
    if (r.has("t")) in.t = r.template scalar<S>("t");
    in.u = r.template vector<S>("u", spec.p(), true);
    return in;
  }
};

/// "snapped": {"distance", "q", "qd"} of an answer whose request asked "snap" (nothing otherwise).
template <class S, class W> void write_snapped(W& w, const std::optional<Snapped<S>>& s) {
  if (!s) return;
  w.key("snapped"), w.begin_object();
  w.key("distance"), w.number(s->distance);
  w.key("q"), numbers(w, s->x.q);
  w.key("qd"), numbers(w, s->x.qd);
  w.end_object();
}

// The ops: each writes the object of its answer fields (the dispatch adds "ok" and "id").
template <class S, class R, class W> void modes_op(Context& c, std::string_view op, const R& r, W& w);  // modes, transitions
template <class S, class R, class W> void achievable_op(Context& c, const R& r, W& w);
template <class S, class R, class W> void domain_op(Context& c, const R& r, W& w);
template <class S, class R, class W> void flow_op(Context& c, const R& r, W& w);
template <class S, class R, class W> void reset_op(Context& c, const R& r, W& w);
template <class S, class R, class W> void guard_op(Context& c, const R& r, W& w);
template <class S, class R, class W> void simulate_op(Context& c, const R& r, W& w);
/// Ill-conditioned roots of a double execution asked again of the same model in mp50, from the arc's
/// start in double (SimulationOptions::refine; op_simulate.cpp).
RootRefinement<double> refinement_in_mp50(Context& c, const InputFunction<double>& u);
/// A candidate trajectory against the reference (src/oracle/op_compare.cpp); JSON requests only.
template <class S> void compare_op(Context& c, const JsonRequest& r, AnswerWriter& w);
/// Model validation (src/model_check.cpp).
template <class S, class W> void check_op(const ModelSpec& spec, W& w);

/// Instantiates op(S, R, W) for every scalar with the two (reader, writer) pairs the oracle uses.
#define RBHD_ORACLE_OP(op, S)                                                                        \
  template void op<S, JsonRequest, AnswerWriter>(Context&, const JsonRequest&, AnswerWriter&);     \
  template void op<S, FastRequest, TextWriter>(Context&, const FastRequest&, TextWriter&);
#define RBHD_ORACLE_OPS(op) RBHD_ORACLE_OP(op, double) RBHD_ORACLE_OP(op, mp50) RBHD_ORACLE_OP(op, mp100) RBHD_ORACLE_OP(op, rational)

}  // namespace rbhd::oracle
