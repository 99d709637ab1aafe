// The fuel-cell hybrid electric vehicle (Guzzella & Sciarretta ch. 6; its energy management,
// ch. 7): a PEM fuel-cell system feeds the DC bus through a unidirectional DC/DC converter; a
// battery on the same bus buffers the traction motor's transients and takes the recovered braking
// energy; the motor drives the wheels through a fixed reduction.
//
//   traction   wheels, reduction, motor and friction brakes per stage
//   (detail/electric_traction.hpp,
//              the same as the series HEV's)
//   fuel cell  input P_fc, the system's net power (stack minus compressor and auxiliaries,
//              models::FuelCellSystem): 0 is off; on, min_power <= P_fc <= P_fc,max; hydrogen
//              m_H2 = N i M_H2 / (2 F) at the stack current i of that net power
//   DC/DC      P_dc = eta_dc P_fc onto the bus (boost converter; the fuel cell cannot absorb power)
//   bus        P_b = P_m + P_aux - P_dc at the battery terminals (internal-resistance battery)
//
// State: SOC. Cost: the hydrogen mass (kg).
#pragma once

#include <string>

#include "dpem/models/cycle.hpp"
#include "dpem/problems/component_config.hpp"
#include "dpem/problems/fuel_cell_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

// The reference vehicle, a first-generation Toyota Mirai, component by component (sources in
// fuel_cell_hev.cpp and problems/README.md).
VehicleConfig MiraiVehicle();
MachineConfig MiraiMotor();
FuelCellConfig MiraiFuelCell();
BatteryConfig MiraiBattery();
SocConfig MiraiSoc();

struct FuelCellHevParams {
  VehicleConfig vehicle = MiraiVehicle();
  double reduction_ratio = 9.0;        // motor speed / wheel speed
  double reduction_efficiency = 0.97;  // both directions
  MachineConfig motor = MiraiMotor();
  FuelCellConfig fuel_cell = MiraiFuelCell();
  double dcdc_efficiency = 0.97;  // fuel cell -> bus
  BatteryConfig battery = MiraiBattery();
  SocConfig soc = MiraiSoc();
  bool regenerative_braking = true;  // false: the friction brakes take all braking
  int state_points = 401;            // default SOC grid points
  int input_points = 61;             // default fuel-cell power points: 0 and min .. max power
  double auxiliary_power = 300.0;    // W from the bus (lights, controls; no air conditioning)
  // Hydrogen: 119.96 MJ/kg; the density at 700 bar and 15 C (kg/m^3), so that the summary's
  // litres are tank volume.
  double hydrogen_density = 40.2;
  double soc_correction_efficiency = 0.5;
  double step = 1.0;  // s, the cycle is resampled to it when it differs
};

// The car with the fuel cell alone (no battery): the fuel cell delivers the bus demand at every
// stage (its minimum power does not apply; braking energy goes to the friction brakes).
struct FuelCellOnlyResult {
  double hydrogen_kg = 0.0;
  double distance_km = 0.0;
  // Stages the fuel cell cannot supply (demand above its maximum net power); their hydrogen is
  // that of the maximum.
  int infeasible_stages = 0;
  double KgPer100Km() const { return hydrogen_kg / distance_km * 100.0; }
};

class FuelCellHevProblem final : public PowertrainProblem {
 public:
  FuelCellHevProblem() = default;
  explicit FuelCellHevProblem(FuelCellHevParams params) : params_(std::move(params)) {}

  std::string name() const override { return "fuel-cell"; }
  std::string description() const override {
    return "fuel-cell HEV (Toyota Mirai 2015): SOC state, fuel-cell net power input, hydrogen "
           "cost";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  EnergyAccounting Accounting() const override;
  dp::Options DefaultOptions() const override;
  // hydrogen_kg_per_100km, fuel_cell_alone_kg_per_100km and saving_vs_fuel_cell_alone_pct (of
  // the SOC-corrected hydrogen).
  std::vector<Figure> Figures(const models::Cycle& cycle, const dp::Problem& dp_problem,
                              const dp::Trajectory& trajectory) const override;

  // The fuel-cell system's highest net power (W).
  double FuelCellMaxPower() const;
  FuelCellOnlyResult FuelCellOnly(const models::Cycle& cycle) const;

  FuelCellHevParams& params() { return params_; }
  const FuelCellHevParams& params() const { return params_; }

 private:
  FuelCellHevParams params_;
};

}  // namespace dpem::problems
