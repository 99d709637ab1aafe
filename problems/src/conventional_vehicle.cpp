#include "dpem/problems/conventional_vehicle.hpp"

#include "detail/conventional_model.hpp"
#include "detail/cycle_stages.hpp"
#include "dpem/models/engine_map.hpp"

namespace dpem::problems {

ConventionalParams SmallCarWithGeoEngine() {
  ConventionalParams p;
  p.vehicle.params.mass = 1200.0;
  p.engine.model = "map";
  p.engine.fuel_map = "data:components/engine_geo_1L_41kW_fuel_map.csv";
  p.engine.max_torque_curve = "data:components/engine_geo_1L_41kW_max_torque.csv";
  const models::EngineProperties geo = models::Geo1LEngineProperties();
  static_cast<models::EngineProperties&>(p.engine.willans) = geo;
  return p;
}

base::ParameterSet ConventionalProblem::Parameters() {
  ConventionalParams& p = params_;
  base::ParameterSet s;
  p.vehicle.Declare(s, "vehicle");
  p.gearbox.Declare(s, "gearbox");
  p.engine.Declare(s, "engine");
  s.Section("control", "The DP: the gear is the input, the previous gear the state.");
  s.Flag("control.start_stop", &p.start_stop,
         "Engine off at standstill (no fuel) instead of idling");
  s.Number("control.shift_penalty", &p.shift_penalty, 0.0, 1.0, "kg",
           "Fuel equivalent charged per shift between two driving gears (0: pure fuel optimum)");
  s.Number("control.step", &p.step, 0.01, 100.0, "s", "Time step; the cycle is resampled to it");
  return s;
}

dp::Problem ConventionalProblem::Build(
    const models::Cycle& input_cycle, const GridSettings& /*grids: the gear grid is fixed*/) const {
  const ConventionalParams& p = params_;
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  const models::Vehicle vehicle(p.vehicle.params);
  const models::Gearbox gearbox(p.gearbox.params);
  const models::WheelDemand demand = vehicle.Demand(cycle);
  const models::GearArray allowed =
      detail::StageGears(p.gearbox, gearbox, p.vehicle.params.wheel_radius, cycle);

  auto model = std::make_shared<detail::ConventionalModel>(
      p, detail::MakeConventionalTables(p, cycle, allowed));

  detail::StageDemand stages = detail::DemandStages(demand);
  stages.gear = allowed;

  std::vector<double> gears;
  for (int g = 0; g <= gearbox.num_gears(); ++g) gears.push_back(g);
  dp::Problem problem;
  problem.model = model;
  problem.grid = dp::StateGrid({dp::Axis::Points(gears)}, {"previous_gear"});
  problem.inputs = dp::InputGrid({dp::Input::Discrete("gear", gears)});
  problem.num_stages = cycle.num_stages();
  problem.h = p.step;
  problem.exogenous = detail::ExogenousColumns(stages);
  problem.exogenous_names = detail::ExogenousNames();
  problem.initial_state = Eigen::VectorXd::Zero(1);  // standing, in neutral
  return problem;
}

EnergyAccounting ConventionalProblem::Accounting() const {
  EnergyAccounting a;
  a.fuel_lower_heating_value = params_.engine.willans.lower_heating_value;
  a.fuel_density = params_.engine.willans.fuel_density / 1000.0;
  a.soc_state = -1;
  return a;
}

EngineEfficiencyMap ConventionalProblem::EngineMap() const {
  return TabulateEngine(*params_.engine.Make());
}

}  // namespace dpem::problems
