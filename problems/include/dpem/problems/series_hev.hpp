// The series hybrid electric vehicle, a 12 m diesel-electric city bus (Guzzella & Sciarretta
// ch. 4 and 7, the series-hybrid bus of case study 7): the engine drives only a generator; the
// traction motor drives the wheels through a fixed reduction; battery, generator, motor and the
// auxiliaries share the DC bus.
//
//   wheels     T_w, w_w from the road load (Vehicle), w_m = gamma w_w
//   reduction  T_red = T_w / (gamma eta) driving, T_thr eta / gamma braking (T_thr the part of
//              the wheel braking torque the motor takes), loss T_red w_m - T_thr w_w
//   motor      T_m = T_red + Theta_m gamma a / r_w (rotor inertia); P_m = motor(w_m, T_m)
//   braking    regenerative within the motor's generating torque and power limits; the friction
//              brakes take the rest
//   genset     input P_e, the engine's mechanical power: 0 is off; P_e > 0 runs the engine on its
//              optimal operating line (models::OptimalOperatingLine), w_e = w(P_e), T_e = P_e/w_e,
//              fuel m_f(P_e); the generator on the same shaft gives P_g = gen(w_e, -T_e) < 0
//   bus        P_b = P_m + P_aux + P_g at the battery terminals (internal-resistance battery)
//
// State: SOC, and with engine_state the engine's on/off state of the previous stage, so that a
// start costs start_fuel (a 2-state problem). With engine_state a second input, engine_on (0 or
// 1), lets the engine idle unloaded (P_e = 0, on) between two loaded phases instead of stopping
// and paying a restart; without it the engine runs exactly when P_e > 0 and starts are free.
// The genset's speed transients are not modelled (quasistatic genset, as in the book).
#pragma once

#include <memory>
#include <string>

#include "dpem/models/cycle.hpp"
#include "dpem/models/engine_operating_line.hpp"
#include "dpem/problems/component_config.hpp"
#include "dpem/problems/curve_engine_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

// The reference city bus, component by component (sources in series_hev.cpp and
// problems/README.md).
VehicleConfig CityBusVehicle();
CurveEngineConfig CityBusEngine();
MachineConfig CityBusGenerator();
MachineConfig CityBusMotor();
BatteryConfig CityBusBattery();
SocConfig CityBusSoc();

struct SeriesHevParams {
  VehicleConfig vehicle = CityBusVehicle();
  double reduction_ratio = 6.2;        // motor speed / wheel speed
  double reduction_efficiency = 0.95;  // both directions
  CurveEngineConfig engine = CityBusEngine();
  MachineConfig generator = CityBusGenerator();
  MachineConfig motor = CityBusMotor();
  BatteryConfig battery = CityBusBattery();
  SocConfig soc = CityBusSoc();
  bool regenerative_braking = true;  // false: the friction brakes take all braking
  int state_points = 401;            // default SOC grid points
  int input_points = 41;             // default genset power points, 0 .. max power
  bool engine_state = false;         // add the engine on/off state (start costs; 2 states)
  double start_fuel = 2e-3;          // kg per start when engine_state is on
  double auxiliary_power = 8e3;      // W, from the DC bus
  int line_points = 201;             // powers of the optimal operating line
  double soc_correction_efficiency = 0.35;
  double step = 1.0;  // s, the cycle is resampled to it when it differs
};

class SeriesHevProblem final : public PowertrainProblem {
 public:
  SeriesHevProblem() = default;
  explicit SeriesHevProblem(SeriesHevParams params) : params_(std::move(params)) {}

  std::string name() const override { return "series"; }
  std::string description() const override {
    return "series HEV, 12 m city bus: SOC state, engine-generator power input (on/off state "
           "with start costs as an option)";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  EnergyAccounting Accounting() const override;
  std::vector<std::string> Traits() const override;
  dp::Options DefaultOptions() const override;
  EngineEfficiencyMap EngineMap() const override;

  // The engine's optimal operating line as the genset uses it, and the range of the genset
  // power input: 0 .. min(the line's maximum power, the generator's power limit) (W).
  models::OperatingLine GensetLine() const;
  double GensetMaxPower() const;
  // The engine power (W) at which the genset turns fuel into electric power most efficiently
  // (the set point of a thermostat strategy), and that efficiency P_g / (m_f H_l).
  double GensetBestPower() const;
  double GensetBestEfficiency() const;

  // "" when the traction motor can follow every stage of the cycle, else which stage it
  // cannot and why (a cycle the bus cannot drive makes every DP input infeasible there).
  std::string TractionDiagnosis(const models::Cycle& cycle) const;

  SeriesHevParams& params() { return params_; }
  const SeriesHevParams& params() const { return params_; }

 private:
  SeriesHevParams params_;
};

}  // namespace dpem::problems
