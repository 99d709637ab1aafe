// The power-split hybrid electric vehicle of the Toyota Hybrid System (Guzzella & Sciarretta
// 4.8; the 1998 Japanese Prius): a planetary gear set whose carrier the engine drives, whose sun
// the generator MG1 drives, and whose ring the motor MG2 and the final drive share.
//
// State: SOC (and, as an option, whether the engine turned in the previous stage, for start
// costs). Inputs: the engine speed w_e and the engine torque T_e, both continuous on grids that
// hold the explicit "engine off" value 0:
//   w_e = 0, T_e = 0        engine stopped (w_e = 0 with T_e != 0 is infeasible);
//   w_e > 0, T_e = 0        engine turning with fuel cut off: MG1 spins it against its drag
//                           torque T_drag(w_e) < 0 (above about 58 km/h MG1's speed limit does
//                           not let the engine stop);
//   w_e > 0, T_e > 0        engine firing at (w_e, T_e).
// MG1 and MG2 follow from the gear (Willis: w_s z_s + w_r z_r = w_c (z_s + z_r); massless gear:
// T_mg1 = -T_e z_s / (z_s + z_r), ring share T_e z_r / (z_s + z_r)); MG2 supplies the rest of
// the ring torque the final drive and the ring inertia ask for. When braking, MG2 recovers as
// much as its torque and power limits allow and the friction brakes take the rest. Every speed,
// torque and power limit of engine, MG1 and MG2 and the battery's current limits make a
// combination infeasible. At standstill the brakes hold the ring, so MG2 is idle and the engine
// may only charge the battery through MG1.
#pragma once

#include <memory>
#include <string>

#include "dpem/models/parameter_table.hpp"
#include "dpem/problems/component_config.hpp"
#include "dpem/problems/curve_engine_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

// The planetary gear and the final drive.
struct PowerSplitTransmission {
  double sun_teeth = 30.0;              // z_s
  double ring_teeth = 78.0;             // z_r
  double final_drive = 3.93;            // ring speed / wheel speed
  double final_drive_efficiency = 1.0;  // ADVISOR's Prius final drive has no loss
  double ring_inertia = 0.0226;         // kg m^2: MG2's rotor on the ring shaft
};

// Defaults: the Toyota Prius (JPN 1998) of ../shared/data/components/prius_jpn_1998_params.csv
// (ADVISOR), with Willans and loss-polynomial fits of its maps (see problems/README.md and
// power_split.cpp for the sources and the fits).
struct PowerSplitParams {
  PowerSplitParams();

  VehicleConfig vehicle;
  PowerSplitTransmission transmission;
  CurveEngineConfig engine;  // Willans: e constant, p_me0 quadratic, the map's full-load curve
  MachineConfig generator;   // MG1, on the sun
  MachineConfig motor;       // MG2, on the ring
  BatteryConfig battery;
  SocConfig soc;
  int speed_points = 21;           // engine speed grid: 0 and speed_points - 1 speeds idle..max
  int torque_points = 21;          // engine torque grid: torque_points torques 0..torque_max
  double torque_max = 0.0;         // N m, top of the torque grid; 0: the engine's full-load maximum
  int state_points = 201;          // default SOC grid points
  bool engine_state = false;       // add the engine-turning state (start costs; a 2-state problem)
  double start_fuel = 0.3e-3;      // kg per start when engine_state is on
  double auxiliary_power = 700.0;  // W, electric accessories on the battery
  double soc_correction_efficiency = 0.3;
  double step = 1.0;  // s
};

// The reference set with every value the Prius parameter file gives taken from `table` (read
// with models::ParameterTable): gear teeth, final drive, wheel radius, road load, test mass,
// accessory load, engine speed range and inertia, MG inertias, battery capacity, coulombic
// efficiency and SOC window. The fits of the maps stay the built-in ones. Throws
// models::DataError naming the file and parameter that is missing or not a number.
PowerSplitParams PriusJpn1998Params(const models::ParameterTable& table);

class PowerSplitProblem final : public PowertrainProblem {
 public:
  PowerSplitProblem() = default;
  explicit PowerSplitProblem(PowerSplitParams params) : params_(std::move(params)) {}

  std::string name() const override { return "power-split"; }
  std::string description() const override {
    return "power-split HEV (Toyota THS, Prius 1998): SOC state, engine speed and torque inputs";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  EnergyAccounting Accounting() const override;
  dp::Options DefaultOptions() const override;

  PowerSplitParams& params() { return params_; }
  const PowerSplitParams& params() const { return params_; }

 private:
  PowerSplitParams params_;
};

}  // namespace dpem::problems
