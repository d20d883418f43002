#pragma once

// The tree over complementarity decisions shared by the guard and Γ̃ (proofs/guard_search.md §1–§3):
// a decision per row of a scope (a normal in J or separating; a tangential sticking or sliding with a
// sign), a subtree entered only when the partial system of the decisions so far may have a solution.
// The guard's motion is fixed by its state; Γ̃'s has the velocity among the variables (y below).

#include "rbhd/hybrid/contact.hpp"
#include "rbhd/solve/linear.hpp"

#include <algorithm>
#include <vector>

namespace rbhd {
namespace detail {
/// A decision on one row of the scope; `open` until the search makes it.
enum class Choice : signed char { open, in, out, slide_up, slide_down };

/// The motion of a partial system: m = base + E y + M⁻¹ B λ, with y free variables placed before the
/// forces λ (the velocity qd in Γ̃, none in the guard), and v_r = A_r m + d_r the quantity of row r.
template <class S> struct PartialMotion {
  Vec<S> base;
  Mat<S> E;
  Vec<S> d;
  Vec<S> base_terms;  ///< the size of the terms of each entry of base (|qd⁻|, or the terms of M⁻¹ f)
};

/// The partial system of `choice` (proofs/guard_search.md §1) in the variables (y, λ): forces λ of the
/// rows not out (λ_k ≥ 0 for normals, μ λ_{α(i)} ± λ_i ≥ 0 for tangentials still open or sticking),
/// sliding rows folded into their normal's direction (rows beside the scope with their sign in
/// `beside`), and v_r = 0 on rows in J, > 0 (≥ 0 unless `strict`) on decided separating rows, ≥ 0 on
/// open normals.
template <class S>
LinearSystem<S> partial_system(const Snapshot<S>& x, Mode scope, const std::vector<Choice>& choice, const Slip& beside,
                               const PartialMotion<S>& pm, bool strict) {
  const ConstraintSet& K = x.constraints();
  const bool coulomb = x.sliding == SlidingFriction::coulomb;
  std::vector<std::size_t> var;  // the row of each force variable
  std::vector<Eigen::Index> column(K.size(), -1);
  const auto add = [&](std::size_t r) {
    column[r] = static_cast<Eigen::Index>(var.size());
    var.push_back(r);
  };
  for (auto k : (scope & K.normals()).indices())
    if (choice[k] != Choice::out) add(k);
  for (auto i : (scope & K.tangentials()).indices())
    if (column[K.alpha(i)] >= 0 && (choice[i] == Choice::open || choice[i] == Choice::in)) add(i);
  const auto nv = static_cast<Eigen::Index>(var.size()), ny = pm.E.cols();
  Mat<S> D(x.n(), nv), D_terms(x.n(), nv);  // B: each force's direction, and the size of its terms
  for (Eigen::Index v = 0; v < nv; ++v) D.col(v) = x.A.row(static_cast<Eigen::Index>(var[static_cast<std::size_t>(v)])).transpose();
  D_terms = abs_values(D);
  if (coulomb)
    for (auto i : K.tangentials().indices()) {
      const Eigen::Index c = column[K.alpha(i)];
      if (c < 0 || !scope.contains(K.alpha(i))) continue;
      int s = 0;
      if (!scope.contains(i)) {
        const auto b = beside.find(i);
        s = b == beside.end() ? 0 : b->second;
      } else if (choice[i] == Choice::slide_up) {
        s = 1;
      } else if (choice[i] == Choice::slide_down) {
        s = -1;
      }
      if (s == 0) continue;
      D.col(c) -= x.mu[static_cast<Eigen::Index>(i)] * S(s) * x.A.row(static_cast<Eigen::Index>(i)).transpose();
      D_terms.col(c) += abs_value(S(x.mu[static_cast<Eigen::Index>(i)])) * abs_values(Vec<S>(x.A.row(static_cast<Eigen::Index>(i)).transpose()));
    }
  const Mat<S> MD = x.Minv * D;
  Mat<S> G(x.A.rows(), ny + nv);
  G.leftCols(ny) = x.A * pm.E;
  G.rightCols(nv) = x.A * MD;
  Vec<S> h = x.A * pm.base + pm.d;
  Vec<S> h_terms = Vec<S>::Zero(h.size());  // the size of the terms of h_r: Σ_j |A_rj base_j| + |d_r|
  if constexpr (!ScalarTraits<S>::is_exact) {
    // Cancellations to rounding noise are zeros (docs/conventions.md §7), each entry against the size
    // of its own terms, so that the test does not depend on the units (§8).
    // The terms of M⁻¹ D are those of M⁻¹ (inverse_terms) times D's, not |M⁻¹ D|, which may cancel.
    const Mat<S> absA = abs_values(x.A);
    const Mat<S> G_terms = absA * abs_values(pm.E);
    const Mat<S> GF_terms = absA * (inverse_terms<S>(x.Minv) * D_terms);
    h_terms = absA * pm.base_terms + abs_values(pm.d);
    for (Eigen::Index i = 0; i < G.rows(); ++i) {
      for (Eigen::Index j = 0; j < G.cols(); ++j)
        if (Tolerance<S>::is_zero(G(i, j), j < ny ? G_terms(i, j) : GF_terms(i, j - ny))) G(i, j) = S(0);
      if (Tolerance<S>::is_zero(h[i], h_terms[i])) h[i] = S(0);
    }
  }
  LinearSystem<S> lp(ny + nv);
  if (x.floor.q != S(0) || x.floor.qd != S(0)) lp.keep_scale();  // inside an execution (lp.hpp)
  for (Eigen::Index v = 0; v < nv; ++v) {
    const std::size_t r = var[static_cast<std::size_t>(v)];
    Vec<S> e = Vec<S>::Zero(ny + nv);
    if (K.is_normal(r)) {
      e[ny + v] = S(1);
      lp.at_least(e, S(0));
      continue;
    }
    const S mu = x.mu[static_cast<Eigen::Index>(r)];
    e[ny + column[K.alpha(r)]] = mu;
    for (int sign : {-1, 1}) {
      e[ny + v] = S(sign);
      lp.at_least(e, S(0));  // homogeneous: the LP scales it with the forces (LinearSystem::solve)
    }
  }
  for (auto r : scope.indices()) {
    const auto rr = static_cast<Eigen::Index>(r);
    const Vec<S> a = G.row(rr).transpose();
    const bool normal = K.is_normal(r);
    if (!normal && choice[K.alpha(r)] != Choice::in) continue;  // its normal is open or out: no condition
    const S hs = h_terms[rr];
    switch (choice[r]) {
      case Choice::in: lp.equal(a, h[rr], hs); break;
      case Choice::open: if (normal) lp.at_least(a, h[rr], hs); break;
      case Choice::out:
        if (normal) strict ? lp.greater(a, h[rr], hs) : lp.at_least(a, h[rr], hs);
        break;
      case Choice::slide_up: strict ? lp.greater(a, h[rr], hs) : lp.at_least(a, h[rr], hs); break;
      case Choice::slide_down: strict ? lp.greater(Vec<S>(-a), S(-h[rr]), hs) : lp.at_least(Vec<S>(-a), S(-h[rr]), hs); break;
    }
  }
  return lp;
}

/// A certificate of infeasibility that needs no LP (proofs/guard_search.md §3): with v_r = A_r m + d_r
/// the quantity of row r, the rows in J give v_e = 0; a strict row r whose [A_r d_r] lies in their
/// span has v_r = 0, and two rows r (strict) and s (strict, or an open normal's ≥ 0) with
/// [A_r d_r] + c [A_s d_s] in that span for some c > 0 have v_r + c v_s = 0. Either contradicts,
/// whatever the motion m is (so also with the velocity free, in Γ̃).
template <class S> bool implied_infeasible(const Snapshot<S>& x, Mode scope, const Vec<S>& d, const std::vector<Choice>& choice) {
  const ConstraintSet& K = x.constraints();
  const Eigen::Index n = x.n();
  std::vector<Vec<S>> equal, strict, weak;  // [σ A_r, σ d_r]
  for (auto r : scope.indices()) {
    const bool normal = K.is_normal(r);
    if (!normal && choice[K.alpha(r)] != Choice::in) continue;
    Vec<S> row(n + 1);
    row.head(n) = x.A.row(static_cast<Eigen::Index>(r)).transpose();
    row[n] = d[static_cast<Eigen::Index>(r)];
    switch (choice[r]) {
      case Choice::in: equal.push_back(row); break;
      case Choice::open: if (normal) weak.push_back(row); break;
      case Choice::out: if (normal) strict.push_back(row); break;
      case Choice::slide_up: strict.push_back(row); break;
      case Choice::slide_down: strict.push_back(-row); break;
    }
  }
  if (strict.empty()) return false;
  // Zero tests per column: the entries of a column (one coordinate's A, or d) share their units.
  Vec<S> scale = Vec<S>::Zero(n + 1);
  for (const auto* set : {&equal, &strict, &weak})
    for (const auto& v : *set) scale = scale.cwiseMax(abs_values(v));
  // Reduce every row modulo the span of the rows in J (Gauss–Jordan on the equalities).
  std::vector<std::pair<Eigen::Index, Vec<S>>> basis;  // (pivot column, row with 1 there)
  const auto reduce = [&](Vec<S> v) {
    for (const auto& [j, b] : basis)
      if (v[j] != S(0)) v -= S(v[j]) * b;
    for (Eigen::Index j = 0; j <= n; ++j)
      if (Tolerance<S>::is_zero(v[j], scale[j])) v[j] = S(0);
    return v;
  };
  for (const auto& e : equal) {
    Vec<S> v = reduce(e);
    Eigen::Index j = 0;
    while (j <= n && v[j] == S(0)) ++j;
    if (j > n) continue;
    v /= S(v[j]);
    for (auto& [jb, b] : basis)
      if (b[j] != S(0)) b -= S(b[j]) * v;
    basis.emplace_back(j, v);
  }
  std::vector<Vec<S>> rs, rw;
  for (const auto& v : strict) rs.push_back(reduce(v));
  for (const auto& v : weak) rw.push_back(reduce(v));
  const auto opposite = [&](const Vec<S>& a, const Vec<S>& b) {  // a = −c b for some c > 0
    Eigen::Index j = 0;
    while (j <= n && a[j] == S(0)) ++j;
    if (j > n || b[j] == S(0)) return false;
    const S c = -a[j] / b[j];
    if (!(c > S(0))) return false;
    for (Eigen::Index i = 0; i <= n; ++i)
      if (!Tolerance<S>::is_zero(S(a[i] + c * b[i]), scale[i])) return false;
    return true;
  };
  for (std::size_t r = 0; r < rs.size(); ++r) {
    bool zero = true;
    for (Eigen::Index j = 0; j <= n; ++j) zero = zero && rs[r][j] == S(0);
    if (zero) return true;
    for (std::size_t s2 = r + 1; s2 < rs.size(); ++s2)
      if (opposite(rs[r], rs[s2])) return true;
    for (const auto& w : rw)
      if (opposite(rs[r], w)) return true;
  }
  return false;
}

/// The search of proofs/guard_search.md §2 over the rows of `scope`: every normal first, then the
/// first tangential of each normal, then the second, … (rows of the same direction at different
/// contacts, a box's corners, are decided next to each other, so a slip direction no force can
/// sustain is cut before the other directions multiply it); branches in the order in, out / slide +,
/// slide −. A subtree is entered only when `feasible(choice)` (with `strict`, after §3's certificate
/// over the offsets d); each leaf calls leaf(J, slip) with the slips of the scope's sliding rows.
template <class S, class Feasible, class Leaf>
void search_candidates(const Snapshot<S>& x, Mode scope, bool strict, const Vec<S>& d, Feasible&& feasible, Leaf&& leaf) {
  const ConstraintSet& K = x.constraints();
  std::vector<std::size_t> rows = (scope & K.normals()).indices();
  std::vector<std::size_t> seen(K.size(), 0);  // tangentials of each normal placed so far
  std::vector<std::pair<std::size_t, std::size_t>> tangential;  // (level, row)
  for (auto i : (scope & K.tangentials()).indices()) tangential.emplace_back(seen[K.alpha(i)]++, i);
  std::stable_sort(tangential.begin(), tangential.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& t : tangential) rows.push_back(t.second);
  std::vector<Choice> choice(K.size(), Choice::open);
  // The next position at or after p that needs a decision (a tangential of a normal out needs none).
  const auto next = [&](std::size_t p) {
    while (p < rows.size() && !K.is_normal(rows[p]) && choice[K.alpha(rows[p])] == Choice::out) ++p;
    return p;
  };
  const auto at_leaf = [&] {
    Mode J;
    Slip slip;
    for (auto r : rows) {
      if (choice[r] == Choice::in) J = J.with(r);
      if (choice[r] == Choice::slide_up || choice[r] == Choice::slide_down) slip[r] = choice[r] == Choice::slide_up ? 1 : -1;
    }
    leaf(J, slip);
  };
  const auto descend = [&](const auto& self, std::size_t p) -> void {
    p = next(p);
    if (p == rows.size()) return at_leaf();
    const std::size_t r = rows[p];
    std::vector<Choice> options{Choice::in, Choice::out};
    if (!K.is_normal(r) && x.sliding == SlidingFriction::coulomb) options = {Choice::in, Choice::slide_up, Choice::slide_down};
    for (Choice o : options) {
      choice[r] = o;
      if (strict && implied_infeasible(x, scope, d, choice)) continue;
      if (next(p + 1) == rows.size() || feasible(choice)) self(self, p + 1);
    }
    choice[r] = Choice::open;
  };
  if (rows.empty() || feasible(choice)) descend(descend, 0);
}

/// The enumeration's position of a candidate (J, slip) of `scope`: J's bits, then its slip over the
/// scope's sliding rows as for_each_slip counts them.
inline std::pair<std::uint64_t, std::uint64_t> enumeration_key(const ConstraintSet& K, SlidingFriction sliding, Mode scope, Mode J,
                                                               const Slip& slip) {
  const auto rows = (sliding_rows(K, J, sliding) & scope).indices();
  std::uint64_t bits = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (slip.at(rows[r]) == -1) bits |= std::uint64_t{1} << r;
  return {J.bits(), bits};
}

/// The number of candidates of a scope, capped just above `cap`: each normal is out, or in with each
/// of its tangentials of the scope sticking or sliding ± (Coulomb) or free (none).
inline std::size_t candidate_count(const ConstraintSet& K, Mode scope, SlidingFriction sliding, std::size_t cap) {
  std::size_t count = 1;
  for (auto k : (scope & K.normals()).indices()) {
    std::size_t in = 1;
    for (auto i : (scope & K.tangentials()).indices())
      if (K.alpha(i) == k) in *= sliding == SlidingFriction::coulomb ? 3 : 2;
    count *= 1 + in;
    if (count > cap) return cap + 1;
  }
  return count;
}
}  // namespace detail
}  // namespace rbhd
