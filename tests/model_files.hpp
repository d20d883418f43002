// The example model files for the tests that read them (RBHD_MODELS names examples/models).
#pragma once

#include <string>

#ifndef RBHD_MODELS
#error "RBHD_MODELS must name examples/models"
#endif

namespace rbhd::testing {

inline std::string model_path(const std::string& name) { return std::string(RBHD_MODELS) + "/" + name; }

}  // namespace rbhd::testing
