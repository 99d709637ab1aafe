#include "dpem/problems/fuel_cell_hev.hpp"

#include <algorithm>
#include <cmath>

#include "detail/cycle_stages.hpp"
#include "detail/fuel_cell_hev_model.hpp"
#include "detail/soc_pairs.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems {

namespace {

constexpr double kRpm = 3.14159265358979323846 / 30.0;

}  // namespace

// The first-generation Toyota Mirai (2015): 1850 kg curb mass (Toyota, as reported by Drive,
// 19 November 2014) plus 100 kg driver and load; c_d 0.29 (Toyota's figure for the Mirai);
// frontal area 2.3 m^2 from its 1.815 m width and 1.535 m height (about 0.83 of their product,
// an estimate); 215/55 R17 tyres, r_w 0.334 m; c_r 0.009 (low-rolling-resistance tyres, an
// assumption); the wheels of the mid-size reference car.
VehicleConfig MiraiVehicle() {
  VehicleConfig v;
  v.params.mass = 1950.0;
  v.params.wheel_inertia = 0.6;
  v.params.rotating_mass = 0.0;
  v.params.drag_coefficient = 0.29;
  v.params.frontal_area = 2.3;
  v.params.rolling_resistance = 0.009;
  v.params.air_density = 1.18;
  v.params.wheel_radius = 0.334;
  return v;
}

// The Mirai's permanent-magnet synchronous motor: 113 kW, 335 N m (Toyota, Drive 2014), driving
// the front wheels through a single-speed reduction (Autocar). Inverter and motor at a constant
// 0.92, 13 500 rpm and the reduction's 9.0 (0.97) are assumptions: 9.0 gives the car's 178 km/h
// at 12 700 rpm and 3000 N m at the wheels. Rotor inertia 0.05 kg m^2 (an estimate).
MachineConfig MiraiMotor() {
  MachineConfig m;
  m.model = "constant";
  m.efficiency = 0.92;
  m.max_torque = 335.0;
  m.max_power = 113e3;
  m.max_speed = 13500.0 * kRpm;
  m.inertia = 0.05;
  return m;
}

// The Mirai's fuel-cell system: 370 cells, 114 kW (Toyota, as reported by SlashGear and Drive,
// November 2014: "the fuel-cell system itself produces 114 kW"). Toyota publishes no polarization
// curve; the cell is the Larminie-Dicks test vector of the models' defaults (E_0 1.178 V, A 0.0587
// V, B 0.0517 V; OPEM's documentation) with its area, and so its currents, scaled by 11 (i_0
// 0.0719 A, i_n 2.53 A, i_L 1100 A, R_m 0.0018 / 11 ohm) so that the system's maximum net power,
// after the compressor (lambda_O2 2, pressure ratio 1.5, 0.6) and 1 kW of pumps and fans (both
// assumptions), is 115 kW. Its system efficiency (net power per hydrogen power, LHV) then peaks at
// 0.54 near 12 kW and falls to 0.28 at full power. min_power 5 kW (an assumption) keeps the cells
// below about 0.83 V, the open-circuit band where they age fastest.
FuelCellConfig MiraiFuelCell() {
  FuelCellConfig f;
  models::FuelCellParameters& p = f.params;
  constexpr double kAreaScale = 11.0;
  p.reversible_voltage = 1.178;
  p.tafel_slope = 0.0587;
  p.exchange_current = 0.00654 * kAreaScale;
  p.internal_current = 0.23 * kAreaScale;
  p.ohmic_resistance = 0.0018 / kAreaScale;
  p.concentration_coefficient = 0.0517;
  p.limiting_current = 100.0 * kAreaScale;
  p.cells = 370;
  p.oxygen_excess_ratio = 2.0;
  p.compressor_pressure_ratio = 1.5;
  p.compressor_efficiency = 0.6;
  p.ambient_temperature = 298.15;
  p.constant_auxiliary_power = 1000.0;
  f.min_power = 5e3;
  return f;
}

// The Mirai's nickel-metal-hydride battery, 1.6 kWh (Toyota; autofile.ca 2016): 34 Prius-type
// modules of 7.2 V (245 V) and 6.5 Ah (an assumption from the 1.6 kWh). The open-circuit voltage
// and resistances are those of the ADVISOR NiMH module (../shared/data/components/
// battery_nimh6_module_ocv_r.csv) at SOC 0.6 times 34: 262.8 V, 0.915 ohm discharging, 0.673 ohm
// charging; coulombic efficiency 0.905 (the same data). The 100 A limit (some 25 kW) is an
// estimate, as for the Prius pack of the power-split problem.
BatteryConfig MiraiBattery() {
  BatteryConfig b;
  b.model = "constant";
  b.open_circuit_voltage = 7.7294 * 34;
  b.discharge_resistance = 0.0269 * 34;
  b.charge_resistance = 0.0198 * 34;
  b.capacity_ah = 6.5;
  b.max_discharge_current = 100.0;
  b.max_charge_current = 100.0;
  b.coulombic_efficiency = 0.905;
  return b;
}

// A window of 40 % (0.66 kWh) around 0.6, and a charge-sustaining final box of 5 % (85 Wh).
SocConfig MiraiSoc() {
  SocConfig s;
  s.initial = 0.6;
  s.min = 0.4;
  s.max = 0.8;
  s.final_min = 0.6;
  s.final_max = 0.65;
  return s;
}

base::ParameterSet FuelCellHevProblem::Parameters() {
  FuelCellHevParams& p = params_;
  base::ParameterSet s;
  detail::DeclareElectricDrive(s, p.vehicle, &p.reduction_ratio, &p.reduction_efficiency, p.motor);
  p.fuel_cell.Declare(s, "fuel_cell");
  s.Section("dcdc", "The fuel cell's DC/DC (boost) converter onto the bus.");
  s.Number("dcdc.efficiency", &p.dcdc_efficiency, 0.01, 1.0, "-",
           "Bus power / fuel-cell net power");
  p.battery.Declare(s, "battery");
  p.soc.Declare(s, "soc");
  s.Section("hydrogen", "The fuel (lower heating value 119.96 MJ/kg).");
  s.Number("hydrogen.density", &p.hydrogen_density, 0.01, 100.0, "kg/m^3",
           "Stored density, for the summary's litres (40.2: 700 bar, 15 C)");
  s.Section("control", "The DP's inputs, states and grids.");
  s.Flag("control.regenerative_braking", &p.regenerative_braking,
         "Brake with the traction motor within its limits (else the friction brakes take all)");
  s.Integer("control.state_points", &p.state_points, 2, 100000000, "Default SOC grid points");
  s.Integer("control.input_points", &p.input_points, 3, 100000000,
            "Default fuel-cell power points: 0 (off) and from min_power to the maximum");
  s.Number("control.auxiliary_power", &p.auxiliary_power, 0.0, 1e6, "W",
           "Electric auxiliary load on the bus (lights, controls)");
  s.Number("control.step", &p.step, 0.01, 100.0, "s", "Time step; the cycle is resampled to it");
  s.Section("accounting", "How the summary converts a SOC difference into hydrogen.");
  s.Number("accounting.soc_correction_efficiency", &p.soc_correction_efficiency, 0.01, 1.0, "-",
           "Efficiency from hydrogen to stored electric energy");
  return s;
}

double FuelCellHevProblem::FuelCellMaxPower() const {
  return params_.fuel_cell.Make().max_net_power();
}

FuelCellOnlyResult FuelCellHevProblem::FuelCellOnly(const models::Cycle& input_cycle) const {
  const FuelCellHevParams& p = params_;
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  const models::ElectricMachine motor = p.motor.Make();
  const detail::ElectricTraction t =
      detail::MakeElectricTraction(detail::FuelCellHevDrive(p), cycle, motor);
  const models::FuelCellSystem system = p.fuel_cell.Make();
  const Eigen::Index n = t.motor_electric_power.size();
  // Without a battery nothing takes braking energy: the bus demand is never negative.
  models::Array demand = (t.motor_electric_power + p.auxiliary_power).max(0.0) / p.dcdc_efficiency;
  models::Array current(n), hydrogen(n);
  models::Mask feasible(n);
  system.ForNetPower(demand, current, hydrogen, feasible);
  FuelCellOnlyResult r;
  r.hydrogen_kg = hydrogen.sum() * p.step;
  r.distance_km = cycle.Distance() / 1000.0;
  r.infeasible_stages = static_cast<int>(n - (feasible && t.motor_feasible).count());
  return r;
}

dp::Problem FuelCellHevProblem::Build(const models::Cycle& input_cycle,
                                      const GridSettings& grids) const {
  const FuelCellHevParams& p = params_;
  p.soc.Check();
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  const double max_power = FuelCellMaxPower();
  const models::ElectricMachine motor = p.motor.Make();
  detail::ElectricTraction traction =
      detail::MakeElectricTraction(detail::FuelCellHevDrive(p), cycle, motor);

  dp::ExogenousTable w = detail::TractionExogenous(traction, p.auxiliary_power);
  auto model = std::make_shared<detail::FuelCellHevModel>(p, std::move(traction));

  const int state_points = grids.state_points > 0 ? grids.state_points : p.state_points;
  const int input_points = grids.input_points > 0 ? grids.input_points : p.input_points;
  if (input_points < 3) {
    throw base::ConfigError(
        "the fuel-cell problem needs at least 3 input points (off, min_power, "
        "maximum); got " +
        std::to_string(input_points));
  }
  // Off, then uniformly from the minimum power (or one step above 0) to the maximum.
  std::vector<double> powers = {0.0};
  const double lo =
      p.fuel_cell.min_power > 0.0 ? p.fuel_cell.min_power : max_power / (input_points - 1);
  for (int i = 0; i < input_points - 1; ++i) {
    powers.push_back(lo + (max_power - lo) * i / (input_points - 2.0));
  }
  dp::Problem problem;
  problem.model = model;
  problem.grid = dp::StateGrid({dp::Axis::Uniform(p.soc.min, p.soc.max, state_points)}, {"soc"});
  problem.inputs =
      dp::InputGrid({dp::Input::Continuous("fuel_cell_power", dp::Axis::Points(powers))});
  problem.num_stages = cycle.num_stages();
  problem.h = p.step;
  problem.exogenous = std::move(w);
  // The electric power the traction and the auxiliaries draw from the bus (W).
  problem.exogenous_names = detail::TractionExogenousNames();
  problem.final_lower = Eigen::VectorXd::Constant(1, p.soc.final_min);
  problem.final_upper = Eigen::VectorXd::Constant(1, p.soc.final_max);
  problem.initial_state = Eigen::VectorXd::Constant(1, p.soc.initial);
  return problem;
}

EnergyAccounting FuelCellHevProblem::Accounting() const {
  EnergyAccounting a =
      detail::SocAccounting(models::kHydrogenLowerHeatingValue, params_.hydrogen_density,
                            params_.battery, params_.soc, params_.soc_correction_efficiency);
  a.liquid_fuel = false;  // hydrogen is reported in kg/100 km
  return a;
}

dp::Options FuelCellHevProblem::DefaultOptions() const {
  dp::Options o;
  // The charge-sustaining SOC box on one state: the boundary line, as for the series HEV.
  o.boundary = dp::Boundary::kLine;
  o.forward = dp::ForwardMode::kReoptimize;
  return o;
}

std::vector<Figure> FuelCellHevProblem::Figures(const models::Cycle& cycle,
                                                const dp::Problem& dp_problem,
                                                const dp::Trajectory& trajectory) const {
  const int n = trajectory.num_stages();
  const int rate = trajectory.SignalIndex(signals::kFuelRate);
  if (rate < 0 || n == 0) return {};
  const double hydrogen = trajectory.signals.col(rate).sum() * dp_problem.h;
  const EnergyAccounting a = Accounting();
  const double deficit = (trajectory.states(0, 0) - trajectory.states(n, 0)) *
                         a.battery_energy_per_soc /
                         (a.soc_correction_efficiency * a.fuel_lower_heating_value);
  const FuelCellOnlyResult alone = FuelCellOnly(cycle);
  const double km = cycle.Distance() / 1000.0;
  return {
      {"hydrogen_kg_per_100km", hydrogen / km * 100.0},
      {"fuel_cell_alone_kg_per_100km", alone.KgPer100Km()},
      {"saving_vs_fuel_cell_alone_pct", 100.0 * (1.0 - (hydrogen + deficit) / alone.hydrogen_kg)}};
}

}  // namespace dpem::problems
