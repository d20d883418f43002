// Explicit instantiation of `simulate` for one model type (the definitions: rbhd/hybrid/simulate/).
#pragma once

#include "rbhd/hybrid/simulate.hpp"

#define RBHD_INSTANTIATE_SIMULATE(MODEL)                                                            \
  namespace rbhd {                                                                                  \
  template Simulation<MODEL::Scalar> simulate<MODEL>(const MODEL&, Mode, const State<MODEL::Scalar>&, \
                                                     const InputFunction<MODEL::Scalar>&,           \
                                                     const MODEL::Scalar&,                          \
                                                     const SimulationOptions<MODEL::Scalar>&,       \
                                                     const MODEL::Scalar&);                         \
  template std::optional<Root<MODEL::Scalar>> arc_root<MODEL>(const MODEL&, const InputFunction<MODEL::Scalar>&, \
                                                              const RootQuery<MODEL::Scalar>&,      \
                                                              const SimulationOptions<MODEL::Scalar>&); \
  }
