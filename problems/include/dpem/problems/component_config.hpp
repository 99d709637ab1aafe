// Configurable components shared by the problems: each block declares its TOML keys in one table
// and builds the model it describes. Defaults are the mid-size parallel HEV of
// ../shared/data/vehicles/README.md unless a problem sets others.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dpem/base/parameter_set.hpp"
#include "dpem/models/battery.hpp"
#include "dpem/models/electric_machine.hpp"
#include "dpem/models/engine.hpp"
#include "dpem/models/engine_willans.hpp"
#include "dpem/models/gearbox.hpp"
#include "dpem/models/vehicle.hpp"

namespace dpem::problems {

struct VehicleConfig {
  models::VehicleParams params;
  void Declare(base::ParameterSet& set, const std::string& table);
};

struct GearboxConfig {
  models::GearboxParams params;
  // How the gear of each stage is chosen: a shift schedule that keeps the engine speed in a band,
  // the cycle's gear column, or the DP itself (a discrete input).
  std::string choice = "schedule";
  // The schedule's engine-speed band (rad/s): shift up above the high, down below the low speed.
  double shift_low_speed = 1200.0 * 3.14159265358979323846 / 30.0;
  double shift_high_speed = 2500.0 * 3.14159265358979323846 / 30.0;
  void Declare(base::ParameterSet& set, const std::string& table);
};

struct EngineConfig {
  std::string model = "willans";  // "willans" or "map"
  models::WillansEngineParams willans;
  double efficiency = 0.4;           // the Willans efficiency e, constant
  double friction_pressure = 1.0e5;  // p_me0 (Pa), constant
  double max_torque = 115.0;         // full-load torque (N m), constant
  std::string fuel_map;              // map model: the long-format fuel-rate CSV
  std::string max_torque_curve;      // map model: the full-load (and closed-throttle) torque CSV
  double map_drag_torque = -20.0;    // map model without a closed-throttle column (N m)
  void Declare(base::ParameterSet& set, const std::string& table);
  // Throws ConfigError or models::DataError.
  std::shared_ptr<const models::Engine> Make() const;
};

struct MachineConfig {
  // "constant" efficiency, an efficiency "map", or a loss "polynomial" (models::ElectricMachine)
  std::string model = "constant";
  double efficiency = 0.9;
  double max_torque = 400.0;   // N m, both quadrants
  double max_power = 50e3;     // W, both quadrants
  double max_speed = 1e9;      // rad/s
  double inertia = 0.0;        // kg m^2
  std::string efficiency_map;  // map model: the long-format efficiency CSV
  std::string torque_curve;    // map model: the max-torque CSV
  // Map model: leave out the w = 0 row and the T = 0 column (placeholders in ADVISOR maps such as
  // the Prius MG2's; models::EfficiencyMapFileOptions).
  bool map_drop_placeholders = false;
  // Polynomial model: P_loss = k00 + k10 |w| + k20 w^2 + k02 T^2 + k11 |w| |T| (W; the terms of
  // models::MachineLossPolynomial that a fit usually needs).
  double loss_constant = 0.0;            // k00 (W)
  double loss_per_speed = 0.0;           // k10 (W s/rad)
  double loss_per_speed_squared = 0.0;   // k20 (W s^2/rad^2)
  double loss_per_torque_squared = 0.0;  // k02 (W/(N m)^2)
  double loss_per_speed_torque = 0.0;    // k11 (W s/(rad N m))
  void Declare(base::ParameterSet& set, const std::string& table, const std::string& what);
  models::ElectricMachine Make() const;

 private:
  std::string table_ = "motor";  // for messages: the table the keys were declared in
};

struct BatteryConfig {
  std::string model = "constant";  // constant U_oc and R, or a "table" over SOC
  double open_circuit_voltage = 300.0;
  double discharge_resistance = 0.65;
  double charge_resistance = 0.65;
  double capacity_ah = 6.5;
  double max_discharge_current = 200.0;
  double max_charge_current = 200.0;
  double coulombic_efficiency = 1.0;
  std::string table;  // table model: soc, ocv_V, r_discharge_ohm, r_charge_ohm per module
  int modules_in_series = 1;
  int strings_in_parallel = 1;
  void Declare(base::ParameterSet& set, const std::string& table_name);
  models::Battery Make() const;
};

// The SOC grid's window, the start and the final box (charge sustaining by default).
struct SocConfig {
  double initial = 0.5;
  double min = 0.4;
  double max = 0.6;
  double final_min = 0.5;
  double final_max = 0.6;
  void Declare(base::ParameterSet& set, const std::string& table);
  // Throws ConfigError when the window, start and box are inconsistent.
  void Check() const;
};

}  // namespace dpem::problems
