#include "instantiate.hpp"
RBHD_INSTANTIATE(mp50)
