#include "dpem/problems/pneumatic_hybrid.hpp"

#include <cmath>

#include "detail/cycle_stages.hpp"
#include "detail/pneumatic_hybrid_model.hpp"
#include "dpem/models/constants.hpp"

namespace dpem::problems {

PneumaticHybridParams::PneumaticHybridParams() {
  // A small (B-segment) car of about 1 t with a 1.0 L engine, this project's choice: no reference
  // set of the case study is in ../shared/data. c_d A_f = 0.32 x 2.0 m^2, c_r 0.010 (a small car
  // on low-resistance tyres), 165/70 R14 tyres (r_w 0.28 m), wheels 0.5 kg m^2 together.
  models::VehicleParams& v = vehicle.params;
  v.mass = 1000.0;
  v.drag_coefficient = 0.32;
  v.frontal_area = 2.0;
  v.rolling_resistance = 0.010;
  v.air_density = 1.2;
  v.wheel_radius = 0.28;
  v.wheel_inertia = 0.5;
  v.rotating_mass = 0.0;
  // A 5-speed manual gearbox typical of such cars (this project's choice): 120 km/h in fifth is
  // about 3500 rpm. The schedule keeps the engine between 1200 and 2500 rpm where it can.
  gearbox.params.ratios = {3.45, 1.95, 1.28, 0.95, 0.76};
  gearbox.params.final_drive = 4.1;
  gearbox.params.efficiency = 0.95;
  gearbox.choice = "schedule";
  gearbox.shift_low_speed = models::Rpm(1200.0);
  gearbox.shift_high_speed = models::Rpm(2500.0);
  // engine and tank: the models' defaults (1.0 L; 30 L between 2 and 20 bar), started at 10 bar.
}

models::WillansEngineParams PneumaticConventionalEngine(const PneumaticHybridParams& params) {
  const models::PneumaticHybridEngine engine(params.engine.params, params.tank.params);
  const models::PneumaticEngineParams& e = params.engine.params;
  models::WillansEngineParams w;
  static_cast<models::EngineProperties&>(w) = e;
  w.displacement = e.displacement;
  w.efficiency = models::Curve::Constant(e.willans_efficiency);
  w.friction_pressure = models::Curve::Constant(e.friction_pressure);
  w.max_torque = models::Curve::Constant(engine.NaturallyAspiratedTorque());
  return w;  // drag torque: the Willans line at zero fuel, -p_me0 V_d / (4 pi) = -T_0
}

base::ParameterSet PneumaticHybridProblem::Parameters() {
  PneumaticHybridParams& p = params_;
  base::ParameterSet s;
  p.vehicle.Declare(s, "vehicle");
  p.gearbox.Declare(s, "gearbox");
  p.engine.Declare(s, "engine");
  p.tank.Declare(s, "tank");
  s.Section("control",
            "The DP's inputs: the mode (0 conventional, 1 supercharged, 2 pneumatic motor, 3 "
            "pneumatic pump)\nand its setting s in [0, 1] (motor: share of the cycles on air; "
            "pump: share of the braking demand).");
  s.Choice("control.modes", &p.modes, {"all", "conventional"},
           "The modes the DP may use: all four, or conventional only (the comparison car)");
  s.Flag("control.stop_at_standstill", &p.stop_at_standstill,
         "Stop the engine at rest; the pneumatic motor restarts it at the next launch");
  s.Number("control.start_work", &p.start_work, 0.0, 1e6, "J",
           "Shaft work of one pneumatic restart, drawn from the tank at the motor efficiency");
  s.Integer("control.state_points", &p.state_points, 2, 100000000, "Default pressure grid points");
  s.Integer("control.input_points", &p.input_points, 2, 100000, "Default setting grid points");
  s.Number("control.step", &p.step, 0.01, 100.0, "s", "Time step; the cycle is resampled to it");
  return s;
}

dp::Problem PneumaticHybridProblem::Build(const models::Cycle& input_cycle,
                                          const GridSettings& grids) const {
  const PneumaticHybridParams& p = params_;
  p.tank.Check();
  if (p.gearbox.choice == "dp") {
    throw base::ConfigError(
        "gearbox.gear_choice = \"dp\" is not available for the pneumatic hybrid; "
        "use \"schedule\" or \"cycle\"");
  }
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  const models::Vehicle vehicle(p.vehicle.params);
  const models::Gearbox gearbox(p.gearbox.params);
  const models::WheelDemand demand = vehicle.Demand(cycle);
  detail::StageDemand stages = detail::DemandStages(demand);
  stages.gear = detail::StageGears(p.gearbox, gearbox, p.vehicle.params.wheel_radius, cycle);

  auto model = std::make_shared<detail::PneumaticHybridModel>(p, stages);
  const int state_points = grids.state_points > 0 ? grids.state_points : p.state_points;
  const int input_points = grids.input_points > 0 ? grids.input_points : p.input_points;
  const bool all = p.modes == "all";
  const models::AirTankParams& tank = p.tank.params;

  dp::Problem problem;
  problem.model = model;
  problem.grid = dp::StateGrid(
      {dp::Axis::Uniform(tank.min_pressure, tank.max_pressure, state_points)}, {"tank_pressure"});
  problem.inputs = dp::InputGrid(
      {all ? dp::Input::Discrete("mode", {0.0, 1.0, 2.0, 3.0}) : dp::Input::Discrete("mode", {0.0}),
       dp::Input::Continuous("mode_setting", all ? dp::Axis::Uniform(0.0, 1.0, input_points)
                                                 : dp::Axis::Constant(0.0))});
  problem.num_stages = cycle.num_stages();
  problem.h = p.step;
  problem.exogenous = detail::ExogenousColumns(stages);
  problem.exogenous_names = detail::ExogenousNames();
  problem.final_lower = Eigen::VectorXd::Constant(1, p.tank.final_min_pressure);
  problem.final_upper = Eigen::VectorXd::Constant(1, p.tank.final_max_pressure);
  problem.initial_state = Eigen::VectorXd::Constant(1, p.tank.initial_pressure);
  // Pressures are some 1e6 Pa: the default absolute tolerance of 1e-9 is a relative 1e-15.
  problem.bound_tolerance = 1e-6;
  return problem;
}

EnergyAccounting PneumaticHybridProblem::Accounting() const {
  EnergyAccounting a;
  a.fuel_lower_heating_value = params_.engine.params.lower_heating_value;
  a.fuel_density = params_.engine.params.fuel_density / 1000.0;
  a.soc_state = -1;  // no battery: the final state is the tank pressure
  a.battery_energy_per_soc = 0.0;
  return a;
}

dp::Options PneumaticHybridProblem::DefaultOptions() const {
  dp::Options o;
  o.forward = dp::ForwardMode::kReoptimize;
  return o;
}

}  // namespace dpem::problems
