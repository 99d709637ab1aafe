// The air tank of a pneumatic hybrid (models::AirTankParams) as a TOML table, with the start
// pressure and the final pressure box of the DP (charge sustaining by default: p_N >= p_0).
#pragma once

#include <string>

#include "dpem/base/parameter_set.hpp"
#include "dpem/models/air_tank.hpp"

namespace dpem::problems {

struct AirTankConfig {
  models::AirTankParams params;
  double initial_pressure = 10.0e5;    // Pa
  double final_min_pressure = 10.0e5;  // Pa, the final box's lower end
  double final_max_pressure = 20.0e5;  // Pa, the final box's upper end
  void Declare(base::ParameterSet& set, const std::string& table);
  // Throws ConfigError when the limits, the start and the box are inconsistent.
  void Check() const;
};

}  // namespace dpem::problems
