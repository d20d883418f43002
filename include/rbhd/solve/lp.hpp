// rbhd — exact linear feasibility with strict inequalities (proofs/exact_lp.md).
//
// Decides whether {x : E x + e = 0, G x + g ≥ 0, H x + h > 0} is non-empty and returns a witness.
// Strict rows are handled by maximising a common slack t ≤ 1 in H x + h ≥ t: the set is non-empty
// iff the LP is feasible and (there are no strict rows or t* > 0). Solved by the two-phase dense
// simplex method with Bland's rule, which terminates; in rational arithmetic every step is exact, so
// the answer is exact. This one LP decides modes (1), candidate admissibility with redundant rows
// (docs/conventions.md §2, §5) and achievable transitions.
#pragma once

#include "rbhd/core/scalar.hpp"

#include <optional>
#include <vector>

namespace rbhd {

template <class S> struct Feasible {
  Vec<S> x;  ///< a witness
  S slack;   ///< t*: the common margin of the strict rows at x (1 when there are none)
  S growth = S(1);  ///< how far the tableau's entries grew above the rows' size: x meets the rows to 2¹⁰ε times it
};

template <class S> class LinearSystem {
 public:
  explicit LinearSystem(Eigen::Index variables) : n_(variables) { rows_.reserve(8); }  // one allocation for a typical candidate
  Eigen::Index variables() const { return n_; }
  /// The rows a·x + c = 0, ≥ 0, > 0. `scale` is the size of the terms that formed a and c (for the
  /// tolerance policy, docs/conventions.md §7); by default the size of a and c themselves.
  void equal(const Vec<S>& a, const S& c, const S& scale = S(0)) { add(Row::eq, a, c, scale); }
  void at_least(const Vec<S>& a, const S& c, const S& scale = S(0)) { add(Row::ge, a, c, scale); }
  void greater(const Vec<S>& a, const S& c, const S& scale = S(0)) { add(Row::gt, a, c, scale); }
  /// A witness with the largest common strict slack (capped at 1), or nothing if infeasible. In a
  /// floating scalar the rows and variables are equilibrated first (docs/conventions.md §8), so the
  /// slack is relative to each strict row's scale.
  std::optional<Feasible<S>> solve() const;
  /// The smallest value a·x + c over the inequality rows at x (nothing if there are none): the
  /// margin a decision had at its witness (docs/conventions.md §7).
  std::optional<S> smallest_inequality(const Vec<S>& x) const {
    std::optional<S> m;
    for (const auto& r : rows_)
      if (r.kind != Row::eq) {
        const S v = r.a.dot(x) + r.c;
        if (!m || v < *m) m = v;
      }
    return m;
  }
  /// The smallest of (a·x + c)/scale over the inequality rows at x, each row's value relative to the
  /// size of its terms (the largest of its `scale`, |c| and Σ|a_j x_j|): what the tolerance policy compares with
  /// Tolerance<S>::relative() to tell a zero margin, in any units (docs/conventions.md §8).
  std::optional<S> relative_margin(const Vec<S>& x) const;
  /// The same system with every ≥ row made strict: a witness of it has a positive margin.
  LinearSystem strictly() const {
    LinearSystem r = *this;
    for (auto& row : r.rows_)
      if (row.kind == Row::ge) row.kind = Row::gt;
    return r;
  }
  std::size_t size() const { return rows_.size(); }
  /// Solve with one tolerance relative to the largest entry of all rows instead of equilibrating them.
  /// Executions ask for it (their states carry the integration's error, far above ε, which the
  /// equilibrated tableau reads as real at ties: SimulateLookAhead.*, SimulateStart.*); the units
  /// invariance of docs/conventions.md §8 is then not guaranteed inside an execution.
  void keep_scale() { equilibrate_ = false; }
  /// Why the system has no solution (Motzkin's transposition theorem, proofs/exact_lp.md): multipliers
  /// y, one per row in the order added, y ≥ 0 on the inequality rows, with Σ y_i a_i = 0 and either
  /// Σ y_i c_i = −1, or Σ y_i c_i ≤ 0 with Σ y_i = 1 over the strict rows. Then Σ y_i (a_i·x + c_i) is
  /// the constant Σ y_i c_i for every x, which the rows would make ≥ 0 (> 0 with a strict row in the
  /// sum): impossible. Nothing when the system is feasible (or, in a floating scalar, when neither
  /// alternative is found within the tolerance).
  std::optional<Vec<S>> farkas() const;

 private:
  enum class Row { eq, ge, gt };
  struct Entry {
    Row kind;
    Vec<S> a;
    S c;
    S scale;
  };
  void add(Row kind, const Vec<S>& a, const S& c, const S& scale);
  static S row_scale(const Entry& r, const Vec<S>& x);
  std::optional<Feasible<S>> solve_tableau() const;  ///< the simplex method on the rows as they are
  Eigen::Index n_;
  std::vector<Entry> rows_;
  bool equilibrate_ = true;
};

}  // namespace rbhd
