// Model validation, the oracle's `check` op: M symmetric positive definite at sample configurations
// (q = 0 and the corners and centre of the configuration box), the gaps, rows and potential force
// finite there, derived Jacobians against central differences in mp100, and the polyhedral
// structure. Constants out of their range (a friction μ < 0, …) are refused when the model is read
// (src/model_file.cpp), so every op refuses them, check included.
#include "oracle/context.hpp"

#include <algorithm>

namespace rbhd::oracle {

namespace {

/// The configurations where the model is checked. (An empty interval of the box is refused when the
/// model is read, src/model_file.cpp.)
template <class S> std::vector<Vec<S>> samples(const ModelSpec& spec) {
  std::vector<Vec<S>> samples{Vec<S>::Zero(spec.n())};
  if (spec.configuration_box.empty()) return samples;
  Vec<S> lo = Vec<S>::Zero(spec.n()), hi = lo;
  for (Eigen::Index i = 0; i < spec.n(); ++i) {
    const std::string& name = spec.coordinates[static_cast<std::size_t>(i)];
    auto it = spec.configuration_box.find(name);
    if (it == spec.configuration_box.end()) continue;
    lo[i] = parse_scalar<S>(it->second.first);
    hi[i] = parse_scalar<S>(it->second.second);
  }
  samples.push_back((lo + hi) / S(2));
  for (std::uint64_t c = 0; c < (std::uint64_t{1} << std::min<Eigen::Index>(spec.n(), 10)); ++c) {
    Vec<S> q(spec.n());
    for (Eigen::Index i = 0; i < spec.n(); ++i) q[i] = ((c >> i) & 1u) ? hi[i] : lo[i];
    samples.push_back(q);
  }
  return samples;
}

template <class S> std::string point(const Vec<S>& q) {
  std::string s = "q = (";
  for (Eigen::Index i = 0; i < q.size(); ++i) s += (i ? ", " : "") + to_string<S>(q[i]);
  return s + ")";
}

/// Problems, each reported once: at the first sample point where it shows, with the count of the others.
class Problems {
 public:
  void add(const std::string& code, const std::string& what, const std::string& detail, const std::string& where) {
    for (auto& p : list_)
      if (p.code == code && p.what == what) {
        ++p.more;
        return;
      }
    list_.push_back({code, what, detail, where, 0});
  }
  template <class W> void write(W& w) const {
    w.begin_array();
    for (const auto& p : list_) {
      w.begin_object();
      w.key("code"), w.string(p.code);
      w.key("message"), w.string(p.what + (p.detail.empty() ? "" : ": " + p.detail) + (p.where.empty() ? "" : " at " + p.where) +
                                 (p.more ? " (and at " + std::to_string(p.more) + " more sample points)" : ""));
      w.end_object();
    }
    w.end_array();
  }
  bool empty() const { return list_.empty(); }

 private:
  struct Entry {
    std::string code, what, detail, where;
    std::size_t more;
  };
  std::vector<Entry> list_;
};

/// Adds a problem for each entry of `v` that is NaN or ±∞: `what(i)` names it.
template <class S, class F> void finite(Problems& problems, const Vec<S>& v, F&& what, const std::string& where) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const std::string name = what(static_cast<std::size_t>(i));
    if (!name.empty() && is_not_finite(v[i])) problems.add("model_invalid", name + " is not a finite number", "= " + to_string<S>(v[i]), where);
  }
}

}  // namespace

template <class S, class W> void check_op(const ModelSpec& spec, W& w) {
  const std::vector<Vec<S>> at = samples<S>(spec);
  Problems problems;
  const ExpressionModel<S> e(spec);
  for (const auto& q : at) {
    const std::string why = spd_failure<S>(e.mass(q));
    if (!why.empty()) problems.add("model_invalid", "the mass matrix M(q) is " + why.substr(0, why.find(':')), why.substr(why.find(':') + 2), point(q));
  }
  // The gaps, the rows A(q) and the potential force N(q) = ∂V/∂q must be finite numbers at each sample
  // (docs/model-format.md §13.1). A function rational cannot evaluate (not_exact) is the scalar's
  // limit, not the model's (§3): it is checked in the floating scalars.
  const auto constraint = [&](std::size_t k) { return "constraint '" + spec.K[k].name + "'"; };
  for (const auto& q : at) {
    try {
      finite<S>(problems, e.gaps(q), [&](std::size_t k) { return spec.K.is_normal(k) ? "gap of " + constraint(k) : ""; }, point(q));
      const Mat<S> A = e.rows(q);
      for (std::size_t k = 0; k < spec.K.size(); ++k)
        finite<S>(problems, Vec<S>(A.row(static_cast<Eigen::Index>(k)).transpose()),
                  [&](std::size_t j) { return "row A(q) of " + constraint(k) + ", ∂/∂" + spec.coordinates[j]; }, point(q));
      finite<S>(problems, e.potential_force(q), [&](std::size_t j) { return "potential force ∂V/∂" + spec.coordinates[j]; }, point(q));
    } catch (const Error& err) {
      if (err.code() != "not_exact") problems.add(err.code(), err.what(), "", point(q));
    }
  }
  // Derived Jacobians ∂a_k/∂q against central differences in mp100 (h = 1e-30: error O(h²)); an
  // entry that is not finite is reported above, not again here.
  const ExpressionModel<mp100> hi(spec);
  const mp100 h("1e-30"), tolerance("1e-40");
  for (const auto& q : at) {
    const Vec<mp100> x = vec_cast<mp100>(q);
    Mat<mp100> A;
    try {
      A = hi.rows(x);
    } catch (const Error& err) {
      problems.add(err.code(), err.what(), "", point(q));
      continue;
    }
    for (Eigen::Index j = 0; j < x.size(); ++j) {
      Vec<mp100> step = Vec<mp100>::Zero(x.size());
      step[j] = h;
      const Vec<mp100> fd = (hi.gaps(Vec<mp100>(x + step)) - hi.gaps(Vec<mp100>(x - step))) / (2 * h);
      for (std::size_t k = 0; k < spec.K.size(); ++k) {
        const auto kk = static_cast<Eigen::Index>(k);
        if (spec.K.is_normal(k) && !is_not_finite(A(kk, j)) && abs(A(kk, j) - fd[kk]) > tolerance * (1 + abs(fd[kk])))
          problems.add("model_invalid",
                       "gap of '" + spec.K[k].name + "': ∂/∂" + spec.coordinates[static_cast<std::size_t>(j)] +
                           " by AD differs from central differences",
                       to_string(A(kk, j)) + " against " + to_string(fd[kk]), point(q));
      }
    }
  }
  w.begin_object();
  w.key("polyhedral"), w.boolean(spec.polyhedral());
  w.key("problems"), problems.write(w);
  w.key("valid"), w.boolean(problems.empty());
  // A nonlinear model is checked at q = 0 only, and its modes need a box to search (docs/model-format.md).
  w.key("warnings"), w.begin_array();
  if (!spec.polyhedral() && spec.configuration_box.empty()) {
    w.begin_object();
    w.key("code"), w.string("no_configuration_box");
    w.key("message"), w.string("the model is nonlinear and has no configuration_box: check tests it at q = 0 only, and "
                               "modes, transitions and achievable need the box to search for witnesses");
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

#define RBHD_CHECK_OP(S)                                   \
  template void check_op<S, AnswerWriter>(const ModelSpec&, AnswerWriter&); \
  template void check_op<S, TextWriter>(const ModelSpec&, TextWriter&);
RBHD_CHECK_OP(double)
RBHD_CHECK_OP(mp50)
RBHD_CHECK_OP(mp100)
RBHD_CHECK_OP(rational)
#undef RBHD_CHECK_OP

}  // namespace rbhd::oracle
