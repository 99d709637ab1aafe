#include "dpem/problems/supercap_ev.hpp"

#include <cmath>

#include "detail/cycle_stages.hpp"
#include "detail/supercap_ev_model.hpp"
#include "dpem/dp/simulate.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems {

namespace {

constexpr double kRpm = 3.14159265358979323846 / 30.0;

// The DC/DC off at every stage.
class DcdcOff final : public dp::Controller {
 public:
  std::string name() const override { return "battery alone"; }
  bool Decide(const dp::Stage&, std::span<const double>, dp::StageEvaluator&,
              std::span<double> u) override {
    u[0] = 0.0;
    return true;
  }
};

}  // namespace

// The 2011 Nissan Leaf (ZE0): 1520 kg curb mass plus 100 kg driver and load, c_d 0.29, frontal
// area 2.29 m^2 (Nissan's figures as reported by the press at launch); 205/55 R16 tyres, r_w
// 0.316 m; c_r 0.009 (an assumption, low-rolling-resistance tyres).
VehicleConfig LeafVehicle() {
  VehicleConfig v;
  v.params.mass = 1620.0;
  v.params.wheel_inertia = 0.6;
  v.params.rotating_mass = 0.0;
  v.params.drag_coefficient = 0.29;
  v.params.frontal_area = 2.29;
  v.params.rolling_resistance = 0.009;
  v.params.air_density = 1.18;
  v.params.wheel_radius = 0.316;
  return v;
}

// The Leaf's EM61 synchronous motor: 80 kW, 280 N m, 10 390 rpm, single reduction 7.94 (Nissan's
// 2011 specification; ORNL's benchmark of the 2012 Leaf). Inverter and motor at a constant 0.9,
// rotor inertia 0.04 kg m^2 (assumptions).
MachineConfig LeafMotor() {
  MachineConfig m;
  m.model = "constant";
  m.efficiency = 0.9;
  m.max_torque = 280.0;
  m.max_power = 80e3;
  m.max_speed = 10390.0 * kRpm;
  m.inertia = 0.04;
  return m;
}

// The Leaf's 24 kWh lithium-ion pack: 192 laminated cells of 33.1 Ah, 96 in series, two in
// parallel: 360 V nominal, 66.2 Ah (Nissan, AESC). R = 0.12 ohm from about 2.5 mOhm per cell with
// its connections (an estimate), 300 A both ways (an estimate, above the motor's 80 kW).
BatteryConfig LeafBattery() {
  BatteryConfig b;
  b.model = "constant";
  b.open_circuit_voltage = 360.0;
  b.discharge_resistance = 0.12;
  b.charge_resistance = 0.12;
  b.capacity_ah = 66.2;
  b.max_discharge_current = 300.0;
  b.max_charge_current = 300.0;
  b.coulombic_efficiency = 1.0;
  return b;
}

// 48 Maxwell BCAP3000 cells in series (the models' default cell: 3000 F, 0.29 mOhm, 2.7 V,
// 1900 A; K2 datasheet 1015370.4): 62.5 F, 13.9 mOhm, 129.6 V, 525 kJ (146 Wh), 394 kJ usable
// down to half voltage - the kinetic energy of the car at 80 km/h. The 60 kW DC/DC at 0.95 both
// ways is the models' PowerLink default efficiency with a rating chosen here.
SupercapacitorConfig LeafSupercapacitor() {
  SupercapacitorConfig s;
  s.cells_in_series = 48;
  s.strings_in_parallel = 1;
  return s;
}

base::ParameterSet SupercapEvProblem::Parameters() {
  SupercapEvParams& p = params_;
  base::ParameterSet s;
  detail::DeclareElectricDrive(s, p.vehicle, &p.reduction_ratio, &p.reduction_efficiency, p.motor);
  p.battery.Declare(s, "battery");
  p.supercap.Declare(s, "supercap");
  s.Number(
      "supercap.initial_voltage", &p.initial_voltage, 0.0, 1e5, "V",
      "Voltage at the start, and the final box's lower end (the box ends at the rated voltage)");
  s.Section("dcdc", "The supercapacitor's bidirectional DC/DC converter onto the bus.");
  s.Number("dcdc.forward_efficiency", &p.dcdc.forward_efficiency, 0.01, 1.0, "-",
           "Bus power / supercapacitor power while discharging it");
  s.Number("dcdc.backward_efficiency", &p.dcdc.backward_efficiency, 0.01, 1.0, "-",
           "Supercapacitor power / bus power while charging it");
  s.Number("dcdc.max_power", &p.dcdc.max_power, 1.0, 1e7, "W", "Rated power on the bus side");
  s.Section("control", "The DP's cost, inputs, state and grids.");
  s.Choice("control.cost", &p.cost, {"battery_losses", "battery_energy"},
           "Stage cost: the battery's ohmic losses R I^2 h, or its chemical energy U_oc I h (J)");
  s.Flag("control.regenerative_braking", &p.regenerative_braking,
         "Brake with the traction motor within its limits (else the friction brakes take all)");
  s.Integer("control.state_points", &p.state_points, 2, 100000000,
            "Default supercapacitor voltage grid points");
  s.Integer("control.input_points", &p.input_points, 2, 100000000,
            "Default DC/DC power points, from -dcdc.max_power to +dcdc.max_power");
  s.Number("control.auxiliary_power", &p.auxiliary_power, 0.0, 1e6, "W",
           "Electric auxiliary load on the bus");
  s.Number("control.step", &p.step, 0.01, 100.0, "s", "Time step; the cycle is resampled to it");
  return s;
}

dp::Problem SupercapEvProblem::Build(const models::Cycle& input_cycle,
                                     const GridSettings& grids) const {
  const SupercapEvParams& p = params_;
  const models::Supercapacitor supercap = p.supercap.Make();
  const double u_min = supercap.parameters().min_voltage, u_max = supercap.parameters().max_voltage;
  if (!(p.initial_voltage >= u_min && p.initial_voltage <= u_max)) {
    throw base::ConfigError("supercap.initial_voltage (" + std::to_string(p.initial_voltage) +
                            " V) must lie between the module's lowest and rated voltages, [" +
                            std::to_string(u_min) + ", " + std::to_string(u_max) + "] V");
  }
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  const models::ElectricMachine motor = p.motor.Make();
  detail::ElectricTraction traction =
      detail::MakeElectricTraction(detail::SupercapEvDrive(p), cycle, motor);

  dp::ExogenousTable w = detail::TractionExogenous(traction, p.auxiliary_power);
  auto model = std::make_shared<detail::SupercapEvModel>(p, std::move(traction));

  const int state_points = grids.state_points > 0 ? grids.state_points : p.state_points;
  const int input_points = grids.input_points > 0 ? grids.input_points : p.input_points;
  dp::Problem problem;
  problem.model = model;
  problem.grid =
      dp::StateGrid({dp::Axis::Uniform(u_min, u_max, state_points)}, {"supercap_voltage"});
  problem.inputs = dp::InputGrid({dp::Input::Continuous(
      "dcdc_power", dp::Axis::Uniform(-p.dcdc.max_power, p.dcdc.max_power, input_points))});
  problem.num_stages = cycle.num_stages();
  problem.h = p.step;
  problem.exogenous = std::move(w);
  problem.exogenous_names = detail::TractionExogenousNames();
  problem.final_lower = Eigen::VectorXd::Constant(1, p.initial_voltage);
  problem.final_upper = Eigen::VectorXd::Constant(1, u_max);
  problem.initial_state = Eigen::VectorXd::Constant(1, p.initial_voltage);
  return problem;
}

EnergyAccounting SupercapEvProblem::Accounting() const {
  EnergyAccounting a;
  a.soc_state = -1;     // no fuel and no battery SOC state: the figures carry the results
  a.storage_state = 0;  // the supercapacitor's voltage
  a.cost_name = params_.cost == "battery_energy" ? "battery energy" : "battery losses";
  a.cost_unit = "kJ";
  a.cost_unit_size = 1e3;
  return a;
}

dp::Options SupercapEvProblem::DefaultOptions() const {
  dp::Options o;
  o.boundary = dp::Boundary::kNone;
  o.forward = dp::ForwardMode::kReoptimize;
  return o;
}

BatteryStress SupercapEvProblem::Stress(const dp::Trajectory& t, double h) {
  BatteryStress s;
  const int current = t.SignalIndex(signals::kBatteryCurrent);
  const int loss = t.SignalIndex("battery_loss");
  const int chemical = t.SignalIndex(signals::kBatteryChemicalPower);
  const int n = t.num_stages();
  if (current < 0 || loss < 0 || chemical < 0 || n == 0) return s;
  s.rms_current = std::sqrt(t.signals.col(current).array().square().mean());
  s.peak_current = t.signals.col(current).array().abs().maxCoeff();
  s.losses_kj = t.signals.col(loss).sum() * h / 1e3;
  s.energy_kj = t.signals.col(chemical).sum() * h / 1e3;
  return s;
}

BatteryStress SupercapEvProblem::BatteryAlone(const models::Cycle& cycle) const {
  const dp::Problem problem = Build(cycle, {});
  DcdcOff off;
  const dp::SimulationResult r = dp::Simulate(problem, off);
  if (r.status != dp::Status::kOptimal) {
    const double nan = std::nan("");
    return {nan, nan, nan, nan, false, "the battery alone cannot drive this cycle: " + r.message};
  }
  return Stress(r.trajectory, problem.h);
}

std::vector<Figure> SupercapEvProblem::Figures(const models::Cycle& cycle,
                                               const dp::Problem& dp_problem,
                                               const dp::Trajectory& trajectory) const {
  if (trajectory.num_stages() == 0) return {};
  const BatteryStress with = Stress(trajectory, dp_problem.h);
  const BatteryStress alone = BatteryAlone(cycle);
  // What the run leaves in the capacitor beyond its start (the final box allows up to U_max).
  const double c = params_.supercap.Make().parameters().capacitance;
  const double u0 = trajectory.states(0, 0), un = trajectory.states(trajectory.num_stages(), 0);
  return {{"supercap_stored_gain_kj", 0.5 * c * (un * un - u0 * u0) / 1e3},
          {"battery_rms_current_a", with.rms_current},
          {"battery_peak_current_a", with.peak_current},
          {"battery_losses_kj", with.losses_kj},
          {"battery_energy_kj", with.energy_kj},
          {"alone_rms_current_a", alone.rms_current},
          {"alone_peak_current_a", alone.peak_current},
          {"alone_losses_kj", alone.losses_kj},
          {"alone_energy_kj", alone.energy_kj},
          {"losses_saved_pct", 100.0 * (1.0 - with.losses_kj / alone.losses_kj)}};
}

}  // namespace dpem::problems
