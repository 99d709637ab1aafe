// The traction side of the problems whose wheels are driven by one electric motor through a fixed
// reduction (series HEV, fuel-cell HEV): wheels, reduction, motor and friction brakes per stage,
// independent of the DP's inputs, so it is evaluated for all stages once when a problem is built.
//
//   wheels     T_w, w_w from the road load (models::Vehicle), w_m = gamma w_w
//   reduction  T_red = T_w / (gamma eta) driving, T_thr eta / gamma braking (T_thr the part of the
//              wheel braking torque the motor takes), loss T_red w_m - T_thr w_w
//   motor      T_m = T_red + Theta_m gamma a / r_w (rotor inertia); P_m = motor(w_m, T_m)
//   braking    regenerative within the motor's generating torque and power limits (after braking
//              its own rotor) and, where a small battery must take it, the electric power it can
//              absorb (max_regen_power at the motor's terminals); the friction brakes take the rest
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "dpem/base/parameter_set.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/models/electric_machine.hpp"
#include "dpem/models/vehicle.hpp"
#include "dpem/problems/component_config.hpp"

namespace dpem::problems::detail {

// What the traction needs to know about the drive.
struct ElectricDrive {
  models::VehicleParams vehicle;
  double reduction_ratio = 1.0;       // motor speed / wheel speed
  double reduction_efficiency = 1.0;  // both directions
  double rotor_inertia = 0.0;         // kg m^2, the motor's
  bool regenerative_braking = true;   // false: the friction brakes take all braking
  // The most electric power braking may generate at the motor's terminals (W, > 0; infinite: the
  // motor's limits only).
  double max_regen_power = std::numeric_limits<double>::infinity();
};

// Per stage (one entry per stage of the cycle).
struct ElectricTraction {
  models::Array vehicle_speed, wheel_speed, wheel_torque, wheel_power, acceleration;
  models::Array motor_speed, motor_torque, motor_electric_power, brake_power, reduction_loss,
      inertia_power;
  models::Mask motor_feasible;
};

ElectricTraction MakeElectricTraction(const ElectricDrive& drive, const models::Cycle& cycle,
                                      const models::ElectricMachine& motor);

// The exogenous columns of these problems: vehicle_speed, acceleration, wheel_speed,
// wheel_torque and bus_demand_power (the motor's electric power plus the auxiliaries, W: what a
// rule-based strategy balances with the bus's sources).
dp::ExogenousTable TractionExogenous(const ElectricTraction& traction, double auxiliary_power);
std::vector<std::string> TractionExogenousNames();

// The drive's TOML tables: [vehicle], [reduction] (ratio, efficiency) and [motor].
void DeclareElectricDrive(base::ParameterSet& set, VehicleConfig& vehicle, double* reduction_ratio,
                          double* reduction_efficiency, MachineConfig& motor);

}  // namespace dpem::problems::detail
