// rbhd — how coarse the margin of an answer was (docs/conventions.md §7): each floating LP notes how
// far its tableau's entries grew above its rows' own size. Its tolerance grows with them (lp.ipp,
// Tableau::pivot), so a large growth is a coarse margin: the oracle then asks a double question again
// in mp50 (docs/protocol.md §4.14, "escalated").
#pragma once

namespace rbhd {

/// The largest growth noted on this thread while it lives (nested records each see their own and
/// pass it to the enclosing one). Without a live record, note() does nothing.
class ConditioningRecord {
 public:
  ConditioningRecord() : outer_(current_) { current_ = this; }
  ~ConditioningRecord() {
    current_ = outer_;
    note(worst_);
  }
  ConditioningRecord(const ConditioningRecord&) = delete;
  ConditioningRecord& operator=(const ConditioningRecord&) = delete;

  /// A growth (≥ 1): the tableau's largest entry over its rows' largest, at the end of a solve.
  static void note(double growth) {
    if (current_ && growth > current_->worst_) current_->worst_ = growth;
  }
  double worst() const { return worst_; }

 private:
  double worst_ = 1;
  ConditioningRecord* outer_;
  inline static thread_local ConditioningRecord* current_ = nullptr;
};

/// The growth above which double's margin, 2¹⁰ε times the growth, is coarser than 2³⁰ε ≈ 2.4e-7 of the
/// terms (docs/conventions.md §7): an answer decided through it is asked again in mp50.
inline constexpr double coarse_growth = 1 << 20;

}  // namespace rbhd
