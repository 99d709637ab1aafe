#include "dpem/problems/parallel_hev.hpp"

#include <cmath>

#include "detail/cycle_stages.hpp"
#include "detail/parallel_hev_model.hpp"
#include "detail/soc_box.hpp"
#include "detail/soc_pairs.hpp"
#include "dpem/models/shift_schedule.hpp"
#include "dpem/problems/traits.hpp"

namespace dpem::problems {

base::ParameterSet ParallelHevProblem::Parameters() {
  ParallelHevParams& p = params_;
  base::ParameterSet s;
  p.vehicle.Declare(s, "vehicle");
  p.gearbox.Declare(s, "gearbox");
  p.engine.Declare(s, "engine");
  p.motor.Declare(s, "motor", "Electric machine on the engine shaft, before the gearbox");
  p.battery.Declare(s, "battery");
  p.soc.Declare(s, "soc");
  s.Section("control", "The DP's inputs and grids.");
  s.Number("control.split_min", &p.split_min, -10.0, 1.0, "-",
           "Lowest torque split u = T_motor / T_shaft (u < 0 charges from the engine)");
  s.Number("control.split_max", &p.split_max, 0.0, 1.0, "-",
           "Highest torque split (1: electric only)");
  s.Integer("control.state_points", &p.state_points, 2, 100000000, "Default SOC grid points");
  s.Integer("control.input_points", &p.input_points, 2, 100000000, "Default torque-split points");
  s.Flag("control.engine_state", &p.engine_state,
         "Add the engine on/off state, so that starts cost start_fuel (a 2-state problem)");
  s.Number("control.start_fuel", &p.start_fuel, 0.0, 0.1, "kg",
           "Fuel equivalent of one engine start, with engine_state");
  s.Flag("control.gear_state", &p.gear_state,
         "Add the previous gear as a state, so that each shift costs shift_penalty (needs "
         "gearbox.gear_choice = \"dp\")");
  s.Number("control.shift_penalty", &p.shift_penalty, 0.0, 0.1, "kg",
           "Fuel equivalent of one gear change, with gear_state");
  s.Number("control.auxiliary_power", &p.auxiliary_power, 0.0, 1e5, "W",
           "Electric auxiliary load on the battery");
  s.Number("control.step", &p.step, 0.01, 100.0, "s", "Time step; the cycle is resampled to it");
  s.Section("accounting", "How the summary converts a SOC difference into fuel.");
  s.Number("accounting.soc_correction_efficiency", &p.soc_correction_efficiency, 0.01, 1.0, "-",
           "Efficiency from fuel to stored electric energy");
  return s;
}

namespace {

void CheckControl(const ParallelHevParams& p) {
  p.soc.Check();
  if (!(p.split_min < p.split_max))
    throw base::ConfigError("control.split_min must be below split_max");
  if (p.gear_state && p.gearbox.choice != "dp") {
    throw base::ConfigError(
        "control.gear_state needs gearbox.gear_choice = \"dp\" (the DP chooses the gear)");
  }
}

// The dp::Problem around the per-stage demand, shared by Build (a cycle) and BuildStages.
dp::Problem Assemble(const ParallelHevParams& p, const models::Gearbox& gearbox,
                     detail::StageDemand stages, const GridSettings& grids) {
  const int n = static_cast<int>(stages.vehicle_speed.size());
  dp::ExogenousTable exogenous = detail::ExogenousColumns(stages);
  auto model = std::make_shared<detail::ParallelHevModel>(p, std::move(stages));
  const int state_points = grids.state_points > 0 ? grids.state_points : p.state_points;
  const int input_points = grids.input_points > 0 ? grids.input_points : p.input_points;

  dp::Problem problem;
  problem.model = model;
  std::vector<dp::Axis> axes = {dp::Axis::Uniform(p.soc.min, p.soc.max, state_points)};
  std::vector<std::string> names = {"soc"};
  if (p.engine_state) {
    // Labels: the next value is always the engine flag of the input (DiscreteStates), so the
    // solver indexes the cost-to-go along it.
    axes.push_back(dp::Axis::Discrete({0.0, 1.0}));
    names.push_back("engine_was_on");
  }
  if (p.gear_state) {
    std::vector<double> gears;
    for (int g = 0; g <= gearbox.num_gears(); ++g) gears.push_back(g);  // 0: neutral, at rest
    // Labels: the gear engaged.
    axes.push_back(dp::Axis::Discrete(gears));
    names.push_back("previous_gear");
  }
  problem.grid = dp::StateGrid(axes, names);
  std::vector<dp::Input> inputs = {dp::Input::Continuous(
      "torque_split", dp::Axis::Uniform(p.split_min, p.split_max, input_points))};
  if (p.gearbox.choice == "dp") {
    std::vector<double> gears;
    for (int g = 1; g <= gearbox.num_gears(); ++g) gears.push_back(g);
    inputs.push_back(dp::Input::Discrete("gear", gears));
  }
  problem.inputs = dp::InputGrid(inputs);
  problem.num_stages = n;
  problem.h = p.step;
  problem.exogenous = std::move(exogenous);
  problem.exogenous_names = detail::ExogenousNames();
  detail::SetSocBoxAndStart(p.soc, static_cast<int>(axes.size()), &problem);
  return problem;
}

}  // namespace

dp::Problem ParallelHevProblem::Build(const models::Cycle& input_cycle,
                                      const GridSettings& grids) const {
  const ParallelHevParams& p = params_;
  CheckControl(p);
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  const models::Vehicle vehicle(p.vehicle.params);
  const models::Gearbox gearbox(p.gearbox.params);
  const models::WheelDemand demand = vehicle.Demand(cycle);

  detail::StageDemand stages = detail::DemandStages(demand);
  stages.gear = detail::StageGears(p.gearbox, gearbox, p.vehicle.params.wheel_radius, cycle);
  return Assemble(p, gearbox, std::move(stages), grids);
}

dp::Problem ParallelHevProblem::BuildStages(const models::Array& speed,
                                            const models::Array& acceleration,
                                            const models::Array& grade,
                                            const GridSettings& grids) const {
  const ParallelHevParams& p = params_;
  CheckControl(p);
  const Eigen::Index n = speed.size();
  if (n < 1 || acceleration.size() != n || (grade.size() != 0 && grade.size() != n)) {
    throw base::ConfigError(
        "BuildStages: speed, acceleration (and grade, when given) need one entry per "
        "stage and at least one stage");
  }
  if (!speed.allFinite() || (speed < 0.0).any() || !acceleration.allFinite() ||
      (grade.size() > 0 && !grade.allFinite())) {
    throw base::ConfigError(
        "BuildStages: speeds must be finite and >= 0, accelerations and grades finite");
  }
  if (p.gearbox.choice == "cycle") {
    throw base::ConfigError(
        "gearbox.gear_choice = \"cycle\" needs a cycle's gear column; stages have none");
  }
  const models::Vehicle vehicle(p.vehicle.params);
  const models::Gearbox gearbox(p.gearbox.params);
  const models::Array flat = grade.size() > 0 ? grade : models::Array(models::Array::Zero(n));

  detail::StageDemand stages;
  stages.vehicle_speed = speed;
  stages.acceleration = acceleration;
  stages.standstill = speed < models::kStandstillSpeed;
  stages.wheel_speed = vehicle.WheelSpeed(speed);
  stages.wheel_torque = vehicle.WheelTorque(vehicle.TractiveForce(speed, acceleration, flat));
  if (p.gearbox.choice != "dp") {
    models::ShiftSchedule schedule = [&] {
      try {
        return models::ShiftSchedule::FromEngineSpeedBand(gearbox, p.vehicle.params.wheel_radius,
                                                          p.gearbox.shift_low_speed,
                                                          p.gearbox.shift_high_speed);
      } catch (const std::exception& e) {
        throw base::ConfigError(std::string("gearbox.shift_low_speed / shift_high_speed: ") +
                                e.what());
      }
    }();
    // Each stage on its own: coming from rest (up-shifts) or from the top speed (down-shifts).
    stages.gear.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      models::Array sequence(2);
      sequence << (acceleration(k) >= 0.0 ? 0.0 : 1e9), speed(k);
      stages.gear(k) = schedule.Gears(sequence)(1);
    }
  }
  return Assemble(p, gearbox, std::move(stages), grids);
}

std::vector<std::string> ParallelHevProblem::Traits() const {
  return {traits::kParallelDrivetrain};
}

EnergyAccounting ParallelHevProblem::Accounting() const {
  return detail::SocAccounting(params_.engine.willans, params_.battery, params_.soc,
                               params_.soc_correction_efficiency);
}

dp::Options ParallelHevProblem::DefaultOptions() const {
  // The charge-sustaining box makes the cost-to-go jump at the edge of the reachable SOC range:
  // the boundary line (one state) or the level set (with the engine state) keep coarse grids
  // accurate, and re-optimizing the forward run lands inside the box.
  dp::Options o;
  o.forward = dp::ForwardMode::kReoptimize;
  const bool one_state = !params_.engine_state && !params_.gear_state;
  o.boundary = one_state ? dp::Boundary::kLine : dp::Boundary::kLevelSet;
  return o;
}

EngineEfficiencyMap ParallelHevProblem::EngineMap() const {
  return TabulateEngine(*params_.engine.Make());
}

}  // namespace dpem::problems
