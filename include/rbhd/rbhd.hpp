// rbhd — rigid-body hybrid dynamics with plastic impact: the whole public interface.
#pragma once

#include "rbhd/hybrid/explain.hpp"
#include "rbhd/hybrid/simulate.hpp"
#include "rbhd/hybrid/system.hpp"
