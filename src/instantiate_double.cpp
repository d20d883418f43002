#include "instantiate.hpp"
RBHD_INSTANTIATE(double)
