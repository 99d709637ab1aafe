#include "dpem/problems/flywheel_hybrid.hpp"

#include <cmath>
#include <sstream>

#include "detail/cycle_stages.hpp"
#include "detail/flywheel_hybrid_model.hpp"
#include "dpem/models/data_error.hpp"
#include "dpem/problems/engine_efficiency_map.hpp"

namespace dpem::problems {

namespace {

constexpr double kRpm = 3.14159265358979323846 / 30.0;

}  // namespace

// A high-speed composite flywheel of the kind of the Flybrid KERS and Volvo's 2013 flywheel
// trials (about 6 kg, 60 000 rpm, 60 kW, in a vacuum): here J = 0.135 kg m^2 between 15 000 and
// 30 000 rpm, so that 500 kJ are usable (the car's kinetic energy at 93 km/h), 60 kW; loss torque
// 2e-5 N m s/rad x w (about 200 W at top speed, the order of a vacuum flywheel's spin-down
// losses). All values are this project's assumptions, not a product's data.
models::FlywheelParameters CarFlywheel() {
  models::FlywheelParameters f;
  f.inertia = 0.135;
  f.min_speed = 15000.0 * kRpm;
  f.max_speed = 30000.0 * kRpm;
  f.max_power = 60e3;
  f.loss_torque = 0.0;
  f.loss_torque_per_speed = 2e-5;
  f.loss_torque_per_speed_squared = 0.0;
  return f;
}

base::ParameterSet FlywheelHybridProblem::Parameters() {
  FlywheelHybridParams& p = params_;
  base::ParameterSet s;
  p.vehicle.Declare(s, "vehicle");
  p.engine.Declare(s, "engine");
  s.Number("engine.on_speed", &p.on_speed, 1.0, 2000.0, "rad/s",
           "Speed of the on-off engine's operating point (at its full-load torque)");
  s.Number("engine.link_efficiency", &p.engine_link_efficiency, 0.01, 1.0, "-",
           "Engine to flywheel shaft (fixed reduction)");
  s.Section("flywheel", "Flywheel (book ch. 4): E = J w^2 / 2, loss torque c_0 + c_1 w + c_2 w^2.");
  s.Number("flywheel.inertia", &p.flywheel.inertia, 1e-4, 1e4, "kg m^2", "Moment of inertia J");
  s.Number("flywheel.min_speed", &p.flywheel.min_speed, 0.0, 1e5, "rad/s", "Lowest speed");
  s.Number("flywheel.max_speed", &p.flywheel.max_speed, 1.0, 1e5, "rad/s", "Top speed");
  s.Number("flywheel.max_power", &p.flywheel.max_power, 1.0, 1e7, "W", "Shaft power limit");
  s.Number("flywheel.loss_torque", &p.flywheel.loss_torque, 0.0, 100.0, "N m", "c_0");
  s.Number("flywheel.loss_torque_per_speed", &p.flywheel.loss_torque_per_speed, 0.0, 1.0,
           "N m s/rad", "c_1");
  s.Number("flywheel.loss_torque_per_speed_squared", &p.flywheel.loss_torque_per_speed_squared, 0.0,
           1.0, "N m s^2/rad^2", "c_2");
  s.Number("flywheel.initial_speed_share", &p.initial_speed_share, 0.0, 1.0, "-",
           "Speed at the start over the top speed; also the final box's lower end");
  s.Section("cvt", "The flywheel's infinitely variable transmission to the wheels.");
  s.Number("cvt.efficiency", &p.cvt_efficiency, 0.01, 1.0, "-", "Efficiency, both directions");
  s.Number("cvt.max_speed_ratio", &p.max_speed_ratio, 1e-4, 10.0, "-",
           "Wheel speed / flywheel speed at the top ratio");
  s.Section("control", "The DP's state grid and step.");
  s.Integer("control.state_points", &p.state_points, 2, 100000000, "Flywheel speed grid points");
  s.Number("control.step", &p.step, 0.01, 100.0, "s", "Time step; the cycle is resampled to it");
  return s;
}

FlywheelHybridProblem::OnPoint FlywheelHybridProblem::EngineOnPoint() const {
  const auto engine = params_.engine.Make();
  const models::EngineProperties& e = engine->properties();
  if (!(params_.on_speed >= e.idle_speed && params_.on_speed <= e.max_speed)) {
    std::ostringstream s;
    s << "engine.on_speed (" << params_.on_speed << " rad/s) must lie between the engine's idle "
      << "and maximum speeds, [" << e.idle_speed << ", " << e.max_speed << "] rad/s";
    throw base::ConfigError(s.str());
  }
  models::Array w(1);
  w(0) = params_.on_speed;
  OnPoint on;
  on.speed = params_.on_speed;
  on.torque = engine->MaxTorque(w)(0);
  on.power = on.speed * on.torque;
  models::Array t(1);
  t(0) = on.torque;
  on.fuel_rate = engine->Evaluate(w, t).fuel_rate(0);
  return on;
}

dp::Problem FlywheelHybridProblem::Build(const models::Cycle& input_cycle,
                                         const GridSettings& grids) const {
  const FlywheelHybridParams& p = params_;
  try {
    p.flywheel.Validate();
  } catch (const models::DataError& e) {
    throw base::ConfigError(std::string("[flywheel]: ") + e.what());
  }
  const double w_max = p.flywheel.max_speed, w0 = p.initial_speed_share * w_max;
  if (!(w0 >= p.flywheel.min_speed)) {
    throw base::ConfigError(
        "flywheel.initial_speed_share x flywheel.max_speed must not lie below "
        "flywheel.min_speed");
  }
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  auto model = std::make_shared<detail::FlywheelHybridModel>(p, cycle, EngineOnPoint());
  const int state_points = grids.state_points > 0 ? grids.state_points : p.state_points;
  dp::Problem problem;
  problem.model = model;
  problem.grid = dp::StateGrid({dp::Axis::Uniform(p.flywheel.min_speed, w_max, state_points)},
                               {"flywheel_speed"});
  problem.inputs = dp::InputGrid({dp::Input::Discrete("engine_on", {0.0, 1.0})});
  problem.num_stages = cycle.num_stages();
  problem.h = p.step;
  problem.final_lower = Eigen::VectorXd::Constant(1, w0);
  problem.final_upper = Eigen::VectorXd::Constant(1, w_max);
  problem.initial_state = Eigen::VectorXd::Constant(1, w0);
  return problem;
}

EnergyAccounting FlywheelHybridProblem::Accounting() const {
  EnergyAccounting a;
  a.fuel_lower_heating_value = params_.engine.willans.lower_heating_value;
  a.fuel_density = params_.engine.willans.fuel_density / 1000.0;
  a.soc_state = -1;  // the stored energy is the flywheel's; its final box keeps the trip's own
  a.storage_state = 0;
  return a;
}

dp::Options FlywheelHybridProblem::DefaultOptions() const {
  dp::Options o;
  o.boundary = dp::Boundary::kLine;
  o.forward = dp::ForwardMode::kReoptimize;
  return o;
}

EngineEfficiencyMap FlywheelHybridProblem::EngineMap() const {
  return TabulateEngine(*params_.engine.Make());
}

}  // namespace dpem::problems
