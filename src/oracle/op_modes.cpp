// The ops on the whole model: modes 𝒥 (1), transitions Γ (2) and achievable Γ̃ — exact for
// polyhedral models, by the witness search of rbhd/hybrid/witness.hpp otherwise ("exact": false).
#include "oracle/context.hpp"

namespace rbhd::oracle {

template <class S, class R, class W> void modes_op(Context& c, std::string_view op, const R& r, W& w) {
  const ConstraintSet& K = c.spec.K;
  std::vector<Mode> list;
  const ModeSet<S>* exact = nullptr;       // polyhedral: 𝒥 with Farkas certificates
  const SearchedModes<double>* searched = nullptr;  // otherwise: the witness search
  if (c.spec.polyhedral()) {
    Models<S>& m = c.get<S>();
    if (!m.modes) m.modes = modes(c.polyhedral<S>(op));
    exact = &*m.modes;
    for (const auto& x : exact->modes) list.push_back(x.mode);
  } else {
    searched = &c.search();
    for (const auto& x : searched->modes) list.push_back(x.first);
  }
  const auto mode = [&](Mode I, const Vec<S>& q) {
    w.begin_object();
    w.key("label"), w.string(K.label(I));
    w.key("mode"), names(w, I);
    w.key("witness"), w.begin_object(), w.key("q"), numbers(w, q), w.end_object();
    w.end_object();
  };
  w.begin_object();
  if (op == operation(Op::modes).name) {
    w.key("count"), w.unsigned_integer(list.size());
    w.key("exact"), w.boolean(exact && exact->exact);
    w.key("excluded"), w.begin_array();
    if (exact) {
      const bool explain = r.flag("explain", false);  // the certificate read as a sentence
      for (const auto& e : exact->excluded) {
        w.begin_object();
        w.key("farkas"), numbers(w, e.farkas);
        w.key("normals"), names(w, e.normals);
        if (explain) w.key("sentence"), w.string(farkas_sentence(c.polyhedral<S>(op), e));
        w.end_object();
      }
    } else {
      for (Mode N : searched->no_witness_found) {
        w.begin_object();
        w.key("normals"), names(w, N);
        w.key("reason"), w.string("no witness found");
        w.end_object();
      }
    }
    w.end_array();
    w.key(op), w.begin_array();  // a set-valued op's answer lists its set under the op's name (rbhd/io/operations.hpp)
    if (exact)
      for (const auto& x : exact->modes) mode(x.mode, x.q);
    else
      for (const auto& [I, q] : searched->modes) mode(I, vec_cast<S>(q));
    w.end_array();
    w.key("scalar"), w.string(ScalarTraits<S>::name);  // the arithmetic used ("auto" resolves, src/oracle/oracle.cpp)
  } else {
    const auto G = transitions(list);
    w.key("count"), w.unsigned_integer(G.size());
    w.key("exact"), w.boolean(exact && exact->exact);
    w.key("scalar"), w.string(ScalarTraits<S>::name);
    w.key(op), w.begin_array();
    for (const auto& t : G) {
      w.begin_object();
      w.key("from"), names(w, t.from);
      w.key("to"), names(w, t.to);
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
}

template <class S, class R, class W> void achievable_op(Context& c, const R& r, W& w) {
  AchievableSet<S> A;
  const bool why = r.flag("why", false);  // the reason for each pair of Γ outside Γ̃ (polyhedral models)
  RBHD_THROW_UNLESS(!why || c.spec.polyhedral(), "not_supported",
                    "achievable: why needs a polyhedral model (otherwise Γ̃ is a lower bound from a witness search, "
                    "and a pair it misses has no proof of absence)");
  if (c.spec.polyhedral()) {
    const Input<S> in = c.input<S>(r);
    A = achievable(c.polyhedral<S>(operation(Op::achievable).name), in, why);
  } else {  // a lower bound, by the guard at searched states (rbhd/hybrid/witness.hpp)
    const SearchedModes<double>& found = c.search();
    std::vector<Mode> list;
    for (const auto& x : found.modes) list.push_back(x.first);
    const Input<S> in = c.input<S>(r);  // before the model of S (not_exact)
    A = search_achievable(*c.get<S>().expressions, found.modes, transitions(list), in);
  }
  w.begin_object();
  w.key(operation(Op::achievable).name), w.begin_array();
  for (const auto& t : A.transitions) {
    w.begin_object();
    w.key("case"), w.string(t.kind == Case::impulsive ? "impulsive" : "non-impulsive");
    w.key("from"), names(w, t.from);
    w.key("margin");
    if (t.margin) w.number(*t.margin);
    else w.null();
    w.key("to"), names(w, t.to);
    w.key("witness"), w.begin_object();
    w.key("q"), numbers(w, t.q);
    w.key("qd"), numbers(w, t.qd);
    w.end_object();
    w.end_object();
  }
  w.end_array();
  w.key("count"), w.unsigned_integer(A.transitions.size());
  w.key("exact"), w.boolean(A.exact);
  if (why) {
    w.key("not_achievable"), w.begin_array();
    for (const NotAchievable<S>& na : A.not_achievable) {
      w.begin_object();
      w.key("certificate"), w.begin_array();
      for (const Refutation<S>& f : na.tried) {
        w.begin_object();
        w.key("candidate");
        if (f.candidate) names(w, *f.candidate);
        else w.null();
        w.key("case"), w.string(f.kind == Case::impulsive ? "impulsive" : "non-impulsive");
        w.key("scope"), names(w, f.scope);
        w.key("terms"), w.begin_array();
        for (Eigen::Index i = 0; i < f.certificate.size(); ++i) {
          if (f.certificate[i] == S(0)) continue;
          w.begin_object();
          w.key("condition"), w.string(f.rows[static_cast<std::size_t>(i)]);
          w.key("multiplier"), w.number(f.certificate[i]);
          w.end_object();
        }
        w.end_array();
        w.key("touching"), names(w, f.touching);
        w.end_object();
      }
      w.end_array();
      w.key("from"), names(w, na.from);
      w.key("reason"), w.string(not_achievable_reason(c.spec.K, na));
      w.key("to"), names(w, na.to);
      w.end_object();
    }
    w.end_array();
  }
  w.key("scalar"), w.string(ScalarTraits<S>::name);
  w.end_object();
}

#define RBHD_MODES_OP(S)                                                                                       \
  template void modes_op<S, JsonRequest, AnswerWriter>(Context&, std::string_view, const JsonRequest&, AnswerWriter&); \
  template void modes_op<S, FastRequest, TextWriter>(Context&, std::string_view, const FastRequest&, TextWriter&);
RBHD_MODES_OP(double)
RBHD_MODES_OP(mp50)
RBHD_MODES_OP(mp100)
RBHD_MODES_OP(rational)
RBHD_ORACLE_OPS(achievable_op)

}  // namespace rbhd::oracle
