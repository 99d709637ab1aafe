#include "dpem/problems/air_tank_config.hpp"

#include <sstream>

namespace dpem::problems {

void AirTankConfig::Declare(base::ParameterSet& s, const std::string& t) {
  models::AirTankParams& p = params;
  auto key = [&](const char* name) { return t + "." + name; };
  s.Section(
      t,
      "Air tank (isothermal ideal gas, m = p V / (R T)); its pressure is the DP's state, on a "
      "grid from\nmin_pressure to max_pressure.");
  s.Number(key("volume"), &p.volume, 1e-4, 10.0, "m^3", "Tank volume V_t");
  s.Number(key("temperature"), &p.temperature, 150.0, 500.0, "K", "Air temperature in the tank");
  s.Number(key("gas_constant"), &p.gas_constant, 1.0, 1e4, "J/(kg K)",
           "Specific gas constant of air R");
  s.Number(key("ambient_pressure"), &p.ambient_pressure, 1e3, 1e6, "Pa", "Ambient pressure p_a");
  s.Number(key("min_pressure"), &p.min_pressure, 1e3, 1e8, "Pa",
           "Lowest usable pressure (above ambient): the grid's lower end");
  s.Number(key("max_pressure"), &p.max_pressure, 1e3, 1e8, "Pa",
           "Highest pressure (the tank's design limit): the grid's upper end");
  s.Number(key("initial_pressure"), &initial_pressure, 1e3, 1e8, "Pa", "Pressure at the start");
  s.Number(key("final_min_pressure"), &final_min_pressure, 1e3, 1e8, "Pa",
           "Final pressure box, lower end (charge sustaining: the initial pressure)");
  s.Number(key("final_max_pressure"), &final_max_pressure, 1e3, 1e8, "Pa",
           "Final pressure box, upper end");
}

void AirTankConfig::Check() const {
  const models::AirTankParams& p = params;
  auto text = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  if (!(p.min_pressure > p.ambient_pressure)) {
    throw base::ConfigError("tank.min_pressure must exceed tank.ambient_pressure (" +
                            text(p.ambient_pressure) + " Pa)");
  }
  if (!(p.max_pressure > p.min_pressure)) {
    throw base::ConfigError("tank.max_pressure must exceed tank.min_pressure");
  }
  if (initial_pressure < p.min_pressure || initial_pressure > p.max_pressure) {
    throw base::ConfigError(
        "tank.initial_pressure must lie in [tank.min_pressure, tank.max_pressure] = [" +
        text(p.min_pressure) + ", " + text(p.max_pressure) + "] Pa");
  }
  if (final_min_pressure > final_max_pressure) {
    throw base::ConfigError("tank.final_min_pressure must not exceed tank.final_max_pressure");
  }
  if (final_max_pressure < p.min_pressure || final_min_pressure > p.max_pressure) {
    throw base::ConfigError(
        "the final box [tank.final_min_pressure, tank.final_max_pressure] must "
        "overlap [tank.min_pressure, tank.max_pressure]");
  }
}

}  // namespace dpem::problems
