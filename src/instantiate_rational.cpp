#include "instantiate.hpp"
RBHD_INSTANTIATE(rational)
