// The pneumatic hybrid engine's parameters (models::PneumaticEngineParams, book 5.6 and case
// study 8.8) as a TOML table.
#pragma once

#include <string>

#include "dpem/base/parameter_set.hpp"
#include "dpem/models/pneumatic_engine.hpp"

namespace dpem::problems {

struct PneumaticEngineConfig {
  models::PneumaticEngineParams params;
  void Declare(base::ParameterSet& set, const std::string& table);
};

}  // namespace dpem::problems
