#include "instantiate.hpp"
RBHD_INSTANTIATE(mp100)
