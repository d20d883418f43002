// `simulate` for polyhedral models in mp50 and mp100 (Gragg–Bulirsch–Stoer extrapolation).
#include "rbhd/model/polyhedral.hpp"
#include "simulate_instantiate.hpp"

using PolyhedralMp50 = rbhd::PolyhedralModel<rbhd::mp50>;
using PolyhedralMp100 = rbhd::PolyhedralModel<rbhd::mp100>;
RBHD_INSTANTIATE_SIMULATE(PolyhedralMp50)
RBHD_INSTANTIATE_SIMULATE(PolyhedralMp100)
