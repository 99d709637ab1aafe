#include "dpem/problems/eco_driving.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "detail/eco_driving_model.hpp"
#include "detail/electric_traction.hpp"
#include "dpem/dp/simulate.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/supercap_ev.hpp"

namespace dpem::problems {

namespace {

// The route of a cycle: its distance cut into equal steps, the grade at each step's middle
// (interpolated over the cycle's own distance), and its duration.
struct Route {
  int stages = 0;
  double step = 0.0;      // m
  double duration = 0.0;  // s
  std::vector<double> grade;
};

Route MakeRoute(const models::Cycle& cycle, double distance_step) {
  Route r;
  const double distance = cycle.Distance();
  r.stages = std::max(1, static_cast<int>(std::lround(distance / distance_step)));
  r.step = distance / r.stages;
  r.duration = cycle.Duration();
  const models::Array& t = cycle.time();
  const models::Array& v = cycle.speed();
  const models::Array alpha = cycle.grade();
  std::vector<double> s(static_cast<std::size_t>(t.size()), 0.0);
  for (Eigen::Index i = 1; i < t.size(); ++i) {
    s[static_cast<std::size_t>(i)] =
        s[static_cast<std::size_t>(i - 1)] + 0.5 * (v(i - 1) + v(i)) * (t(i) - t(i - 1));
  }
  std::size_t j = 0;
  for (int k = 0; k < r.stages; ++k) {
    const double at = (k + 0.5) * r.step;
    while (j + 2 < s.size() && s[j + 1] <= at) ++j;
    const double span = s[j + 1] - s[j];
    const double w = span > 0.0 ? std::clamp((at - s[j]) / span, 0.0, 1.0) : 0.0;
    r.grade.push_back((1.0 - w) * alpha(static_cast<Eigen::Index>(j)) +
                      w * alpha(static_cast<Eigen::Index>(j + 1)));
  }
  return r;
}

double SpeedLimit(const EcoDrivingParams& p, const models::Cycle& cycle) {
  return p.speed_limit > 0.0 ? p.speed_limit : cycle.MaxSpeed();
}

// Cruising at `speed` between a launch and a stop at `acceleration`, below the route's limits:
// at each step the force that reaches the profile's speed at the step's end (the step's equation
// solved for F).
class ConstantSpeed final : public dp::Controller {
 public:
  ConstantSpeed(const detail::EcoDrivingModel& model, double speed, double acceleration,
                double distance, const Eigen::MatrixXd& upper)
      : model_(model),
        speed_(speed),
        acceleration_(acceleration),
        distance_(distance),
        upper_(upper) {}
  std::string name() const override { return "constant speed"; }
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator&,
              std::span<double> u) override {
    const double s = (stage.k + 1) * stage.h;
    const double ramp = std::sqrt(2.0 * acceleration_ * std::max(0.0, std::min(s, distance_ - s)));
    double target = stage.k + 1 == static_cast<int>(std::lround(distance_ / stage.h))
                        ? 0.0
                        : std::min(speed_, ramp);
    if (upper_.rows() > stage.k + 1) target = std::min(target, upper_(stage.k + 1, 0));
    const double v = x[0];
    u[0] = model_.Resistance(v, stage.w[0]) +
           model_.effective_mass() * (target * target - v * v) / (2.0 * stage.h);
    return true;
  }

 private:
  const detail::EcoDrivingModel& model_;
  double speed_, acceleration_, distance_;
  const Eigen::MatrixXd& upper_;  // the per-stage state bounds (empty: none)
};

double Energy(const dp::Trajectory& t) {
  const int power = t.SignalIndex(signals::kBatteryChemicalPower);
  const int dt = t.SignalIndex("stage_time");
  if (power < 0 || dt < 0) return std::nan("");
  return t.signals.col(power).dot(t.signals.col(dt));
}

}  // namespace

EcoDrivingParams LeafEcoDriving() {
  EcoDrivingParams p;
  p.vehicle = LeafVehicle();
  p.motor = LeafMotor();
  p.battery = LeafBattery();
  const SupercapEvParams leaf;
  p.reduction_ratio = leaf.reduction_ratio;
  p.reduction_efficiency = leaf.reduction_efficiency;
  p.auxiliary_power = leaf.auxiliary_power;
  return p;
}

base::ParameterSet EcoDrivingProblem::Parameters() {
  EcoDrivingParams& p = params_;
  base::ParameterSet s;
  detail::DeclareElectricDrive(s, p.vehicle, &p.reduction_ratio, &p.reduction_efficiency, p.motor);
  p.battery.Declare(s, "battery");
  s.Section("route",
            "The route: the cycle's distance (and grade) from standstill to standstill, "
            "arriving by the cycle's duration.");
  s.Number("route.speed_limit", &p.speed_limit, 0.0, 100.0, "m/s",
           "Speed limit along the route; 0 takes the cycle's highest speed");
  s.Number("route.time_window", &p.time_window, 0.0, 1e6, "s",
           "Arrival between the cycle's duration less this and the duration");
  s.Number("route.final_speed", &p.final_speed, 0.0, 100.0, "m/s",
           "Highest speed at the end of the route");
  s.NumberList("route.limit_positions", &p.limit_positions, 0.0, 1e7, 0, 10000, "m",
               "Where lower speed limits begin along the route (increasing; empty: none)");
  s.NumberList("route.limit_speeds", &p.limit_speeds, 0.1, 100.0, 0, 10000, "m/s",
               "The speed limit from each position on, one per position");
  s.Check("route", [&p] {
    if (p.limit_positions.size() != p.limit_speeds.size()) {
      throw std::invalid_argument(
          "route.limit_speeds: one speed per position of route.limit_positions");
    }
    for (std::size_t i = 1; i < p.limit_positions.size(); ++i) {
      if (!(p.limit_positions[i] > p.limit_positions[i - 1])) {
        throw std::invalid_argument("route.limit_positions[" + std::to_string(i) +
                                    "]: the positions must increase");
      }
    }
  });
  s.Section("control", "The DP's stages, states, input and grids.");
  s.Number("control.distance_step", &p.distance_step, 0.1, 1e5, "m",
           "Stage length (the route is cut into equal steps of about this)");
  s.Integer("control.speed_points", &p.speed_points, 2, 100000, "Speed grid points");
  s.Integer("control.time_points", &p.time_points, 2, 100000, "Elapsed-time grid points");
  s.Integer("control.force_points", &p.force_points, 2, 100000,
            "Wheel force grid points, from -F_max to F_max (F_max: the motor's low-speed force), "
            "spaced quadratically (finer near zero)");
  s.Number("control.auxiliary_power", &p.auxiliary_power, 0.0, 1e6, "W",
           "Electric auxiliary load while driving");
  s.Number("control.baseline_acceleration", &p.baseline_acceleration, 0.01, 10.0, "m/s^2",
           "Launch and stop of the constant-speed baseline");
  s.Number("control.time_price", &p.time_price, 0.0, 1e7, "J/s",
           "Price on travel time added to the energy cost (0: energy alone)");
  return s;
}

dp::Problem EcoDrivingProblem::Build(const models::Cycle& cycle, const GridSettings& grids) const {
  const EcoDrivingParams& p = params_;
  const Route route = MakeRoute(cycle, p.distance_step);
  const double limit = SpeedLimit(p, cycle);
  if (!(limit > 0.0)) throw base::ConfigError("route.speed_limit: the cycle never moves");
  if (p.time_window > route.duration) {
    std::ostringstream s;
    s << "route.time_window (" << p.time_window << " s) must not exceed the cycle's duration ("
      << route.duration << " s)";
    throw base::ConfigError(s.str());
  }
  if (route.duration * limit < cycle.Distance()) {
    throw base::ConfigError(
        "route.speed_limit: the route cannot be driven in the cycle's duration "
        "below the speed limit");
  }
  auto model = std::make_shared<detail::EcoDrivingModel>(p);
  const double max_force = model->max_force();
  const int speed_points = grids.state_points > 0 ? grids.state_points : p.speed_points;
  const int force_points = grids.input_points > 0 ? grids.input_points : p.force_points;

  dp::Problem problem;
  problem.model = model;
  problem.grid = dp::StateGrid({dp::Axis::Uniform(0.0, limit, speed_points),
                                dp::Axis::Uniform(0.0, route.duration, p.time_points)},
                               {"speed", "time"});
  // Forces spaced quadratically, F_max sign(x) x^2 for x uniform in [-1, 1]: fine near zero, where
  // cruising needs a few hundred newtons, coarse near the launch's full force.
  std::vector<double> forces;
  for (int i = 0; i < force_points; ++i) {
    const double x = -1.0 + 2.0 * i / (force_points - 1.0);
    forces.push_back(max_force * (x < 0.0 ? -x * x : x * x));
  }
  problem.inputs =
      dp::InputGrid({dp::Input::Continuous("wheel_force", dp::Axis::Points(std::move(forces)))});
  problem.num_stages = route.stages;
  problem.h = route.step;  // metres: the stage is a distance step
  dp::ExogenousTable w(route.stages, 2);
  for (int k = 0; k < route.stages; ++k) {
    w(k, 0) = route.grade[static_cast<std::size_t>(k)];
    w(k, 1) = k * route.step;
  }
  problem.exogenous = std::move(w);
  problem.exogenous_names = {"grade", "distance"};
  problem.final_lower = Eigen::Vector2d(0.0, route.duration - p.time_window);
  problem.final_upper = Eigen::Vector2d(p.final_speed, route.duration);
  problem.initial_state = Eigen::Vector2d(0.0, 0.0);
  if (!p.limit_positions.empty()) {
    // The limit at each node's position: the last one that has begun there.
    problem.state_lower = Eigen::MatrixXd::Zero(route.stages + 1, 2);
    problem.state_upper.resize(route.stages + 1, 2);
    for (int k = 0; k <= route.stages; ++k) {
      const double position = k * route.step;
      double v = limit;
      for (std::size_t i = 0; i < p.limit_positions.size(); ++i) {
        if (p.limit_positions[i] <= position + 1e-9) v = std::min(limit, p.limit_speeds[i]);
      }
      problem.state_upper(k, 0) = v;
      problem.state_upper(k, 1) = route.duration;
    }
  }
  return problem;
}

EnergyAccounting EcoDrivingProblem::Accounting() const {
  EnergyAccounting a;
  a.soc_state = -1;  // no fuel and no SOC state: the figures carry the energy
  a.cost_name = "battery energy";
  a.cost_unit = "kJ";
  a.cost_unit_size = 1e3;
  return a;
}

dp::Options EcoDrivingProblem::DefaultOptions() const {
  dp::Options o;
  // Two continuous states and a final box on both: the level set.
  o.boundary = dp::Boundary::kLevelSet;
  o.forward = dp::ForwardMode::kReoptimize;
  return o;
}

EcoDrivingResult EcoDrivingProblem::ConstantSpeedBaseline(const models::Cycle& cycle,
                                                          double arrival_time) const {
  const EcoDrivingParams& p = params_;
  const dp::Problem problem = Build(cycle, {});
  const auto& model = static_cast<const detail::EcoDrivingModel&>(*problem.model);
  const double distance = problem.h * problem.num_stages;
  auto run = [&](double speed) {
    ConstantSpeed policy(model, speed, p.baseline_acceleration, distance, problem.state_upper);
    return dp::Simulate(problem, policy);
  };
  // The arrival time falls as the cruising speed rises: bisection between a crawl and the limit.
  double lo = 0.1, hi = SpeedLimit(p, cycle);
  EcoDrivingResult r;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    const dp::SimulationResult sim = run(mid);
    const bool late = sim.status != dp::Status::kOptimal ||
                      sim.trajectory.states(problem.num_stages, 1) > arrival_time;
    (late ? lo : hi) = mid;
  }
  const dp::SimulationResult sim = run(hi);
  r.cruise_speed = hi;
  if (sim.status != dp::Status::kOptimal) {
    r.message = "the constant-speed baseline cannot arrive by " + std::to_string(arrival_time) +
                " s: " + sim.message;
    return r;
  }
  r.completed = true;
  r.energy_kj = Energy(sim.trajectory) / 1e3;
  r.arrival_time_s = sim.trajectory.states(problem.num_stages, 1);
  return r;
}

std::vector<Figure> EcoDrivingProblem::Figures(const models::Cycle& cycle,
                                               const dp::Problem& dp_problem,
                                               const dp::Trajectory& trajectory) const {
  const int n = trajectory.num_stages();
  if (n == 0) return {};
  const double energy = Energy(trajectory) / 1e3;
  const double arrival = trajectory.states(n, 1);
  const EcoDrivingResult base = ConstantSpeedBaseline(cycle, arrival);
  const double km = dp_problem.h * dp_problem.num_stages / 1e3;
  return {{"energy_kj", energy},
          {"energy_kwh_per_100km", energy / 3600.0 / km * 100.0},
          {"arrival_time_s", arrival},
          {"constant_speed_kmh", base.completed ? base.cruise_speed * 3.6 : std::nan("")},
          {"constant_speed_energy_kj", base.completed ? base.energy_kj : std::nan("")},
          {"saving_vs_constant_speed_pct",
           base.completed ? 100.0 * (1.0 - energy / base.energy_kj) : std::nan("")}};
}

}  // namespace dpem::problems
