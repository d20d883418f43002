// The explanations (rbhd/hybrid/explain.hpp) for every scalar, in their own translation unit so the
// guard's instantiations (src/instantiate_*.cpp) are not rebuilt for them.
#include "rbhd/impl/explain.ipp"

#define RBHD_INSTANTIATE_EXPLAIN(S)                                                                   \
  namespace rbhd {                                                                                    \
  template GuardExplanation<S> explain_guard<S>(const Snapshot<S>&, Mode, int);                       \
  template std::vector<Condition<S>> explain_domain<S>(const Snapshot<S>&, Mode);                     \
  template ResetExplanation<S> explain_reset<S>(const Snapshot<S>&, Mode, Mode);                      \
  template std::string farkas_sentence<S>(const PolyhedralModel<S>&, const ModeExclusion<S>&);        \
  template std::string not_achievable_reason<S>(const ConstraintSet&, const NotAchievable<S>&);       \
  }
RBHD_INSTANTIATE_EXPLAIN(double)
RBHD_INSTANTIATE_EXPLAIN(mp50)
RBHD_INSTANTIATE_EXPLAIN(mp100)
RBHD_INSTANTIATE_EXPLAIN(rational)
