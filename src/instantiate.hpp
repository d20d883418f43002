// Explicit instantiation of every component for one scalar (Drake's habit): a component that stops
// compiling for a scalar breaks the build. Each src/instantiate_<scalar>.cpp expands this once.
#pragma once

#include "rbhd/hybrid/system.hpp"
#include "rbhd/impl/all.ipp"

#define RBHD_INSTANTIATE(S)                                                                         \
  namespace rbhd {                                                                                  \
  template AffineSolution<S> solve_affine<S>(const Mat<S>&, const Vec<S>&);                         \
  template std::string spd_failure<S>(const Mat<S>&);                                               \
  template bool is_symmetric_positive_definite<S>(const Mat<S>&);                                   \
  template Mat<S> inverse<S>(const Mat<S>&);                                                        \
  template Mat<S> spd_inverse<S>(const Mat<S>&);                                                    \
  template Mat<S> inverse_terms<S>(const Mat<S>&);                                                  \
  template class LinearSystem<S>;                                                                   \
  template class PolyhedralModel<S>;                                                                \
  template Mat<S> detail::checked_mass_inverse<S>(const Mat<S>&, const Vec<S>&);                    \
  template ContactSystem<S> contact_system<S>(const Snapshot<S>&, Mode, const Slip&, Case);         \
  template void add_admissibility_rows<S>(LinearSystem<S>&, const Snapshot<S>&,                     \
                                          const std::vector<std::size_t>&, const Affine<S>&, const S&); \
  template void add_separation_rows<S>(LinearSystem<S>&, const Snapshot<S>&, Mode, Mode,            \
                                       const Slip&, const Affine<S>&, const Vec<S>&, const Vec<S>&, bool, const Mat<S>&); \
  template Vec<S> admissibility<S>(const Snapshot<S>&, const std::vector<std::size_t>&, const Vec<S>&); \
  template std::pair<Vec<S>, bool> admissible_witness<S>(const Snapshot<S>&, const ContactSystem<S>&); \
  template DomainReport<S> domain<S>(const Snapshot<S>&, Mode);                                     \
  template void detail::require_in_domain<S>(const Snapshot<S>&, Mode);                             \
  template Slip detail::default_slip<S>(const Snapshot<S>&, Mode, const Slip&);                     \
  template FlowResult<S> flow<S>(const Snapshot<S>&, Mode, const Slip&);                            \
  template ResetResult<S> reset<S>(const Snapshot<S>&, Mode, Mode, const Slip&);                    \
  template Mode touching<S>(const Snapshot<S>&);                                                    \
  template bool impact<S>(const Snapshot<S>&);                                                      \
  template Mode scope_iv<S>(const Snapshot<S>&);                                                    \
  template Mode scope_fa<S>(const Snapshot<S>&);                                                    \
  template GuardResult<S> guard<S>(const Snapshot<S>&, Mode, int);                                  \
  template bool outlet<S>(const Snapshot<S>&, Mode, int);                                           \
  template GuardResult<S> guard_by_enumeration<S>(const Snapshot<S>&, Mode, int);                   \
  template GuardResult<S> guard_by_search<S>(const Snapshot<S>&, Mode, int);                        \
  template std::optional<Projection<S>> project_onto_polyhedron<S>(const Mat<S>&, const Vec<S>&,    \
                                                                   const Mat<S>&, const Vec<S>&);   \
  template FlowJet<S> flow_jet<S>(const Snapshot<S>&, const ContactSystem<S>&, int);                \
  template Mat<S> detail::force_directions<S>(const Snapshot<S>&, const ContactSystem<S>&, const Mat<S>&); \
  template Mat<S> detail::force_direction_terms<S>(const Snapshot<S>&, const ContactSystem<S>&, const Mat<S>&); \
  template void detail::solve_forces<S>(ContactSystem<S>&, const Mat<S>&, const Vec<S>&, const Vec<S>&, const Mat<S>&); \
  template ModeSet<S> modes<S>(const PolyhedralModel<S>&);                                          \
  template ModeSet<S> modes_by_enumeration<S>(const PolyhedralModel<S>&);                           \
  template AchievableSet<S> achievable<S>(const PolyhedralModel<S>&, const Input<S>&, bool);        \
  template AchievableSet<S> achievable_by_enumeration<S>(const PolyhedralModel<S>&, const Input<S>&, bool); \
  template AchievableSet<S> achievable_by_search<S>(const PolyhedralModel<S>&, const Input<S>&, std::size_t); \
  }
