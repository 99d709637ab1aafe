#include "dpem/problems/pneumatic_engine_config.hpp"

namespace dpem::problems {

void PneumaticEngineConfig::Declare(base::ParameterSet& s, const std::string& t) {
  models::PneumaticEngineParams& p = params;
  auto key = [&](const char* name) { return t + "." + name; };
  s.Section(t,
            "Pneumatic hybrid engine (book 5.6, case study 8.8): a Willans-line SI engine with a "
            "valve to the air\ntank; modes conventional, supercharged, pneumatic motor and pump "
            "(models/pneumatic_engine.hpp).");
  s.Number(key("displacement"), &p.displacement, 1e-5, 0.1, "m^3", "Displacement V_d");
  s.Number(key("willans_efficiency"), &p.willans_efficiency, 0.01, 1.0, "-",
           "Willans efficiency e");
  s.Number(key("friction_pressure"), &p.friction_pressure, 0.0, 1e7, "Pa",
           "Friction mean effective pressure p_me0");
  s.Number(key("idle_speed"), &p.idle_speed, 1.0, 1000.0, "rad/s",
           "Idle speed: the lowest running speed in every mode (the clutch slips below it)");
  s.Number(key("max_speed"), &p.max_speed, 1.0, 3000.0, "rad/s", "Highest speed");
  s.Number(key("lower_heating_value"), &p.lower_heating_value, 1e6, 2e8, "J/kg",
           "Lower heating value of the fuel");
  s.Number(key("fuel_density"), &p.fuel_density, 1.0, 2000.0, "kg/m^3", "Fuel density");
  s.Number(key("inertia"), &p.inertia, 0.0, 100.0, "kg m^2", "Engine inertia");
  s.Number(key("stoichiometric_ratio"), &p.stoichiometric_ratio, 1.0, 100.0, "-",
           "Stoichiometric air/fuel ratio L_st (the engine runs at lambda = 1)");
  s.Number(key("volumetric_efficiency"), &p.volumetric_efficiency, 0.01, 1.5, "-",
           "Volumetric efficiency lambda_v when naturally aspirated");
  s.Number(key("intake_temperature"), &p.intake_temperature, 150.0, 500.0, "K",
           "Intake air temperature");
  s.Number(key("max_boost_pressure"), &p.max_boost_pressure, 1e4, 1e7, "Pa",
           "Supercharged mode: highest intake pressure (at least the ambient pressure)");
  s.Number(key("valve_pressure_drop"), &p.valve_pressure_drop, 0.0, 1e7, "Pa",
           "Supercharged mode: the tank must exceed the boost pressure by this");
  s.Number(key("motor_efficiency"), &p.motor_efficiency, 0.01, 1.0, "-",
           "Pneumatic motor: (brake + friction) work per unit of air exergy, e_pm");
  s.Number(key("pump_efficiency"), &p.pump_efficiency, 0.01, 1.0, "-",
           "Pneumatic pump: stored air exergy per unit of braking work beyond friction, e_pp");
  s.Number(key("motor_pressure_factor"), &p.motor_pressure_factor, 0.01, 10.0, "-",
           "Pneumatic motor: indicated mean effective pressure at most k_pm (p_t - p_a)");
  s.Number(key("pump_pressure_factor"), &p.pump_pressure_factor, 0.01, 10.0, "-",
           "Pneumatic pump: braking mean effective pressure at most k_pp (p_t - p_a) + p_me0");
}

}  // namespace dpem::problems
