// Scenario tests of the pneumatic hybrid engine (book 5.6, case study 8.8): the same car in
// conventional mode (by the problem's option and by models::ConventionalFuelConsumption), a
// pump-and-launch heuristic through the same simulator, stages checked by hand from the tank's
// ideal-gas law and the engine's equations, and the driveline's energy balance.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>

#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/models/conventional.hpp"
#include "dpem/models/shift_schedule.hpp"
#include "dpem/problems/pneumatic_hybrid.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/summary.hpp"

namespace dp = dpem::dp;
namespace models = dpem::models;
namespace pr = dpem::problems;
namespace sig = dpem::problems::signals;

namespace {

struct Solved {
  pr::PneumaticHybridProblem problem;
  models::Cycle cycle;
  dp::Problem dp_problem;
  dp::Solution solution;
  pr::Summary summary;
};

std::unique_ptr<Solved> Solve(const models::Cycle& cycle, const pr::PneumaticHybridParams& params,
                              pr::GridSettings grids = {}) {
  auto s = std::make_unique<Solved>();
  s->problem = pr::PneumaticHybridProblem(params);
  s->cycle = cycle;
  s->dp_problem = s->problem.Build(s->cycle, grids);
  dp::Options o = s->problem.DefaultOptions();
  o.num_threads = 1;
  s->solution = dp::Solve(s->dp_problem, o);
  s->summary = pr::SummarizeSolution(s->problem, s->cycle, s->dp_problem, s->solution, grids);
  return s;
}

pr::PneumaticHybridParams Modes(const std::string& modes) {
  pr::PneumaticHybridParams p;
  p.modes = modes;
  return p;
}

// The default solves (181 pressures, 4 modes x 11 settings), once per cycle and mode set.
const Solved& Reference(const std::string& cycle, const std::string& modes = "all") {
  static std::map<std::string, std::unique_ptr<Solved>> cache;
  auto& entry = cache[cycle + "/" + modes];
  if (!entry) entry = Solve(models::BuiltinCycle(cycle), Modes(modes));
  return *entry;
}

double At(const dp::Trajectory& t, int k, const std::string& name) {
  return t.signals(k, t.SignalIndex(name));
}

models::ConventionalResult ConventionalCar(const pr::PneumaticHybridParams& p,
                                           const models::Cycle& cycle) {
  const models::Vehicle vehicle(p.vehicle.params);
  const models::Gearbox gearbox(p.gearbox.params);
  const models::WillansEngine engine(pr::PneumaticConventionalEngine(p));
  const auto schedule = models::ShiftSchedule::FromEngineSpeedBand(
      gearbox, p.vehicle.params.wheel_radius, p.gearbox.shift_low_speed,
      p.gearbox.shift_high_speed);
  models::ConventionalOptions options;
  options.start_stop = p.stop_at_standstill;
  return models::ConventionalFuelConsumption(cycle, vehicle, gearbox, schedule, engine, options);
}

// Pump (as much of the braking as the pump takes) whenever the car brakes; drive on air alone
// while launching below `launch_speed` and the tank holds more than `min_pressure`; otherwise
// conventional, supercharged where the conventional mode cannot deliver.
class PumpAndLaunch final : public dp::Controller {
 public:
  PumpAndLaunch(double launch_speed, double min_pressure)
      : launch_speed_(launch_speed), min_pressure_(min_pressure) {}
  std::string name() const override { return "pump and launch"; }
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override {
    const double speed = stage.w[0], wheel_torque = stage.w[3];
    std::vector<std::pair<double, double>> candidates;
    if (wheel_torque < 0.0) {
      for (double s = 1.0; s > 0.05; s -= 0.1) candidates.emplace_back(3.0, s);
    }
    if (wheel_torque > 0.0 && speed < launch_speed_ && x[0] > min_pressure_) {
      candidates.emplace_back(2.0, 1.0);
    }
    candidates.emplace_back(0.0, 0.0);
    candidates.emplace_back(1.0, 0.0);
    for (const auto& [mode, setting] : candidates) {
      const double input[2] = {mode, setting};
      if (evaluator.EvaluateOne(stage.k, x, input).feasible[0]) {
        u[0] = mode;
        u[1] = setting;
        return true;
      }
    }
    return false;
  }

 private:
  double launch_speed_, min_pressure_;
};

// The first stage of kind `want` (> 0: traction, < 0: braking) with the clutch engaged above the
// idle speed in a gear, found from the cycle's own numbers.
struct HandStage {
  int k = -1;
  double wheel_speed, wheel_torque, accel, gamma;
};

HandStage FindStage(const models::Cycle& cycle, const pr::PneumaticHybridParams& p, int want,
                    double min_speed) {
  const models::VehicleParams& v = p.vehicle.params;
  const models::Gearbox gearbox(p.gearbox.params);
  const auto schedule = models::ShiftSchedule::FromEngineSpeedBand(
      gearbox, v.wheel_radius, p.gearbox.shift_low_speed, p.gearbox.shift_high_speed);
  const models::GearArray gears = schedule.Gears(cycle);
  for (int k = 0; k < cycle.num_stages(); ++k) {
    const double v0 = cycle.speed()(k), v1 = cycle.speed()(k + 1);
    const double speed = 0.5 * (v0 + v1), a = v1 - v0;  // h = 1 s
    if (gears(k) == 0 || speed < min_speed) continue;
    // Road load by hand (book ch. 2): aero + rolling + (m + Theta_w / r_w^2) a.
    const double force = 0.5 * v.air_density * v.frontal_area * v.drag_coefficient * speed * speed +
                         v.rolling_resistance * v.mass * v.gravity +
                         (v.mass + v.wheel_inertia / (v.wheel_radius * v.wheel_radius)) * a;
    if (force * want <= 0.0 || std::abs(a) < 0.3) continue;
    HandStage h;
    h.k = k;
    h.wheel_speed = speed / v.wheel_radius;
    h.wheel_torque = force * v.wheel_radius;
    h.accel = a;
    h.gamma = gearbox.OverallRatio(gears(k));
    if (h.gamma * h.wheel_speed < p.engine.params.idle_speed * 1.05) continue;
    return h;
  }
  return {};
}

}  // namespace

TEST(PneumaticHybrid, ConventionalModeOnlyIsTheConventionalCarOfTheBook) {
  // With the pneumatic modes disabled the DP has one input per stage: the problem must then be
  // exactly models::ConventionalFuelConsumption with the same engine as a Willans engine.
  for (bool stop : {true, false}) {
    pr::PneumaticHybridParams p = Modes("conventional");
    p.stop_at_standstill = stop;
    const auto s = Solve(models::BuiltinCycle("nedc"), p);
    ASSERT_TRUE(s->solution.ok()) << s->solution.message;
    const models::ConventionalResult car = ConventionalCar(p, s->cycle);
    ASSERT_EQ(car.num_infeasible, 0);
    EXPECT_NEAR(s->summary.fuel_kg, car.fuel_mass, 1e-9 * car.fuel_mass) << "stop " << stop;
    EXPECT_EQ(s->summary.final_state[0].second, p.tank.initial_pressure);  // the tank is unused
  }
}

TEST(PneumaticHybrid, UsesLessFuelThanTheSameCarInConventionalModeOnly) {
  for (const std::string cycle : {"nedc", "jp1015"}) {
    const Solved& hybrid = Reference(cycle);
    const Solved& conventional = Reference(cycle, "conventional");
    ASSERT_TRUE(hybrid.solution.ok()) << hybrid.solution.message;
    ASSERT_TRUE(conventional.solution.ok()) << conventional.solution.message;
    // Braking energy stored as air and spent driving on air (the tank is small: 0.64 kg between
    // 2 and 20 bar hold some 75 kJ of motor work) saves a few per cent: 3.4 % on the NEDC.
    EXPECT_LT(hybrid.summary.fuel_kg, 0.985 * conventional.summary.fuel_kg)
        << cycle << ": hybrid " << hybrid.summary.fuel_kg << " kg, conventional "
        << conventional.summary.fuel_kg << " kg";
    const dp::Trajectory& t = hybrid.solution.trajectory;
    int pump = 0, motor = 0;
    for (int k = 0; k < t.num_stages(); ++k) {
      pump += At(t, k, sig::kMode) == 3.0 ? 1 : 0;
      motor += At(t, k, sig::kMode) == 2.0 ? 1 : 0;
    }
    EXPECT_GT(pump, 10) << cycle;
    EXPECT_GT(motor, 5) << cycle;
  }
}

TEST(PneumaticHybrid, FinalPressureLiesInItsBoxAndTheSummaryHasNoSoc) {
  const Solved& s = Reference("nedc");
  ASSERT_TRUE(s.solution.ok());
  EXPECT_TRUE(s.summary.final_state_in_box);
  ASSERT_EQ(s.summary.final_state.size(), 1u);
  EXPECT_EQ(s.summary.final_state[0].first, "tank_pressure");
  EXPECT_GE(s.summary.final_state[0].second, 10e5 - 1e-6);  // charge sustaining: p_N >= p_0
  EXPECT_LE(s.summary.final_state[0].second, 20e5 + 1e-6);
  EXPECT_TRUE(std::isnan(s.summary.final_soc));
  EXPECT_EQ(s.summary.electric_energy_kj, 0.0);
  EXPECT_EQ(s.summary.soc_corrected_fuel_kg, s.summary.fuel_kg);
  const nlohmann::json j = s.summary.ToJson();
  EXPECT_TRUE(j["final_soc"].is_null());
  EXPECT_NEAR(j["final_state"]["tank_pressure"].get<double>(), s.summary.final_state[0].second,
              1e-9);
  EXPECT_EQ(s.problem.Accounting().soc_state, -1);
  EXPECT_NEAR(s.summary.fuel_kg, s.solution.cost, 1e-12);
}

TEST(PneumaticHybrid, DpIsNoWorseThanPumpingWhenBrakingAndLaunchingOnAir) {
  const Solved& s = Reference("nedc");
  ASSERT_TRUE(s.solution.ok());
  int compared = 0;
  for (double launch_speed : {3.0, 6.0, 10.0, 14.0}) {
    PumpAndLaunch rule(launch_speed, 3e5);
    const dp::SimulationResult r = dp::Simulate(s.dp_problem, rule);
    if (r.status != dp::Status::kOptimal || !r.final_state_in_box) continue;
    ++compared;
    EXPECT_LE(s.solution.cost, r.cost * 1.002) << "launch below " << launch_speed << " m/s";
  }
  EXPECT_GE(compared, 3);
}

TEST(PneumaticHybrid, TheTankFollowsTheIdealGasLawAlongTheOptimum) {
  // m = p V / (R T): the air mass change of every stage is the recorded air flow times h.
  const Solved& s = Reference("nedc");
  ASSERT_TRUE(s.solution.ok());
  const dp::Trajectory& t = s.solution.trajectory;
  const double volume = 0.030, r = 287.0, temperature = 293.15;  // models::AirTankParams
  double largest = 0.0;
  for (int k = 0; k < t.num_stages(); ++k) {
    const double dm = (t.states(k + 1, 0) - t.states(k, 0)) * volume / (r * temperature);
    const double flow = At(t, k, "air_flow");
    ASSERT_NEAR(dm, flow * s.dp_problem.h, 1e-9 * (1e-6 + std::abs(dm))) << "stage " << k;
    largest = std::max(largest, std::abs(dm));
  }
  EXPECT_GT(largest, 1e-3);  // kg: the tank is used
}

TEST(PneumaticHybrid, AStageCheckedByHand) {
  const pr::PneumaticHybridParams p;
  const models::Cycle nedc = models::BuiltinCycle("nedc");
  pr::PneumaticHybridProblem problem(p);
  const dp::Problem dp_problem = problem.Build(nedc, {});
  dp::StageEvaluator evaluator(dp_problem);
  const double pa = 1e5, rt = 287.0 * 293.15, volume = 0.030, pressure = 10e5;
  const double wa = rt * std::log(pressure / pa);  // exergy per kg of tank air
  const double k_vd = 1.0e-3 / (4.0 * std::numbers::pi);
  const double t0 = 1e5 * k_vd;  // friction torque p_me0 V_d / (4 pi)
  const double eta = 0.95, inertia = 0.1;
  const double x[1] = {pressure};

  // Braking in gear, all of it into the pump: m_dot = e_pp (B - T_0) w / w_a.
  const HandStage brake = FindStage(nedc, p, -1, 3.0);
  ASSERT_GE(brake.k, 0);
  {
    const double w = brake.gamma * brake.wheel_speed;
    const double demand =
        brake.wheel_torque * eta / brake.gamma + inertia * brake.gamma * brake.accel / 0.28;
    const double flow = 0.6 * (-demand - t0) * w / wa;
    const double u[2] = {3.0, 1.0};
    const dp::StageEvaluation& e = evaluator.EvaluateOne(brake.k, x, u);
    ASSERT_TRUE(e.feasible[0]) << "stage " << brake.k;
    EXPECT_NEAR(e.x_next[0][0] - pressure, flow * rt / volume, 1e-9 * flow * rt / volume);
    EXPECT_EQ(e.cost[0], 0.0);
    EXPECT_GT(flow, 0.0);
  }
  // Driving in gear with half the cycles on air: fuel and air each for half the work
  // (T + T_0) w, at e H_l and e_pm w_a.
  const HandStage drive = FindStage(nedc, p, +1, 3.0);
  ASSERT_GE(drive.k, 0);
  {
    const double w = drive.gamma * drive.wheel_speed;
    const double demand =
        drive.wheel_torque / (drive.gamma * eta) + inertia * drive.gamma * drive.accel / 0.28;
    const double work = (demand + t0) * w;
    const double fuel = 0.5 * work / (0.4 * 42.6e6);
    const double flow = -0.5 * work / (0.6 * wa);
    const double u[2] = {2.0, 0.5};
    const dp::StageEvaluation& e = evaluator.EvaluateOne(drive.k, x, u);
    ASSERT_TRUE(e.feasible[0]) << "stage " << drive.k;
    EXPECT_NEAR(e.cost[0], fuel, 1e-9 * fuel);
    EXPECT_NEAR(e.x_next[0][0] - pressure, flow * rt / volume, 1e-9 * std::abs(flow) * rt / volume);
  }
  // A launch after standstill: the pneumatic restart takes start_work / (e_pm w_a) of air.
  int launch = -1;
  for (int k = 1; k < nedc.num_stages() && launch < 0; ++k) {
    if (nedc.speed()(k) == 0.0 && nedc.speed()(k - 1) == 0.0 && nedc.speed()(k + 1) > 0.0) {
      launch = k;
    }
  }
  ASSERT_GT(launch, 0);
  {
    const double u[2] = {0.0, 0.0};
    const dp::StageEvaluation& e = evaluator.EvaluateOne(launch, x, u);
    ASSERT_TRUE(e.feasible[0]);
    const double flow = -500.0 / (0.6 * wa);
    EXPECT_NEAR(e.x_next[0][0] - pressure, flow * rt / volume, 1e-9 * std::abs(flow) * rt / volume);
  }
}

TEST(PneumaticHybrid, EnergyBalanceOfTheDrivelineCloses) {
  // wheel = engine - gearbox - clutch - engine inertia - friction brakes, stage by stage.
  for (const std::string cycle : {"nedc", "jp1015"}) {
    const Solved& s = Reference(cycle);
    ASSERT_TRUE(s.solution.ok());
    const dp::Trajectory& t = s.solution.trajectory;
    for (int k = 0; k < t.num_stages(); ++k) {
      const double wheel = At(t, k, sig::kWheelPower);
      const double balance = At(t, k, sig::kEnginePower) - At(t, k, "gearbox_loss") -
                             At(t, k, "clutch_loss") - At(t, k, "inertia_power") -
                             At(t, k, sig::kBrakePower) - wheel;
      ASSERT_NEAR(balance, 0.0, 1e-6 * (1.0 + std::abs(wheel))) << cycle << " stage " << k;
      ASSERT_GE(At(t, k, sig::kBrakePower), -1e-9) << cycle << " stage " << k;
    }
  }
}

TEST(PneumaticHybrid, SuperchargingDrivesWhereTheNaturallyAspiratedEngineCannot) {
  // 0 to 58 km/h at 2 m/s^2 asks more than the 1.0 L engine's 91 N m in third and fourth gear
  // (the downsizing the concept is built for): the conventional car fails, the hybrid boosts.
  std::vector<double> time, speed;
  for (int k = 0; k <= 20; ++k) {
    time.push_back(k);
    speed.push_back(std::min(16.0, 2.0 * k));
  }
  const models::Cycle sprint("sprint", Eigen::Map<models::Array>(time.data(), 21),
                             Eigen::Map<models::Array>(speed.data(), 21));
  pr::PneumaticHybridParams p;
  p.tank.final_min_pressure = p.tank.params.min_pressure;  // spend the air
  const auto hybrid = Solve(sprint, p);
  ASSERT_TRUE(hybrid->solution.ok()) << hybrid->solution.message;
  int boosted = 0;
  const dp::Trajectory& t = hybrid->solution.trajectory;
  const double t_na =
      models::PneumaticHybridEngine(p.engine.params, p.tank.params).NaturallyAspiratedTorque();
  for (int k = 0; k < t.num_stages(); ++k) {
    if (At(t, k, sig::kEngineTorque) > t_na) {
      EXPECT_EQ(At(t, k, sig::kMode), 1.0) << "stage " << k;
      EXPECT_LT(At(t, k, "air_flow"), 0.0) << "stage " << k;
      ++boosted;
    }
  }
  EXPECT_GT(boosted, 0);
  pr::PneumaticHybridParams conventional = p;
  conventional.modes = "conventional";
  const auto car = Solve(sprint, conventional);
  EXPECT_EQ(car->solution.status, dp::Status::kInfeasible);
}

TEST(PneumaticHybrid, ConfigRoundTripsAndBadValuesAreNamed) {
  pr::PneumaticHybridProblem problem;
  const std::string toml = problem.ConfigToml();
  pr::PneumaticHybridProblem again;
  again.Config().LoadString(toml, "info.toml");
  EXPECT_EQ(again.ConfigToml(), toml);
  EXPECT_NE(toml.find("[tank]"), std::string::npos);
  EXPECT_NE(toml.find("pump_efficiency"), std::string::npos);

  pr::PneumaticHybridParams p;
  p.tank.initial_pressure = 1.5e5;
  try {
    pr::PneumaticHybridProblem(p).Build(models::BuiltinCycle("ece15"), {});
    FAIL() << "no error";
  } catch (const dpem::base::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tank.initial_pressure"), std::string::npos) << e.what();
  }
  pr::PneumaticHybridParams by_dp;
  by_dp.gearbox.choice = "dp";
  EXPECT_THROW(pr::PneumaticHybridProblem(by_dp).Build(models::BuiltinCycle("ece15"), {}),
               dpem::base::ConfigError);
  try {
    again.Parameters().LoadString("[control]\nmodes = \"air\"\n", "bad.toml");
    FAIL() << "no error";
  } catch (const dpem::base::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("control.modes"), std::string::npos) << e.what();
  }
  EXPECT_EQ(pr::MakeProblem("pneumatic")->name(), "pneumatic");
}
