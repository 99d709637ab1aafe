// Scenario tests of the series-hybrid city bus. References: the conventional bus with the same
// engine (book sec. 3.3, models::ConventionalFuelConsumption), a thermostat strategy run through
// the same forward simulation, a brute-force search for the engine's best speed, a stage by hand,
// and the energy balance of the recorded signals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/models/conventional.hpp"
#include "dpem/models/cycle_csv.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/models/shift_schedule.hpp"
#include "dpem/problems/series_hev.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/summary.hpp"

namespace dp = dpem::dp;
namespace models = dpem::models;
namespace pr = dpem::problems;

namespace {

constexpr double kRpm = std::numbers::pi / 30.0;

// A built-in cycle, or a measured one from the reference data (nullopt when the file is absent).
std::optional<models::Cycle> Cycle(const std::string& name) {
  if (models::IsBuiltinCycle(name)) return models::BuiltinCycle(name);
  const std::filesystem::path file = models::DataFile("cycles/" + name + ".csv");
  if (!std::filesystem::exists(file)) return std::nullopt;
  return models::LoadCycleCsv(file);
}

#define DPEM_CYCLE_OR_SKIP(var, name)                                                      \
  const std::optional<models::Cycle> var##_cycle = Cycle(name);                            \
  if (!var##_cycle)                                                                        \
    GTEST_SKIP() << "reference cycle absent: " << models::DataFile("cycles/" name ".csv"); \
  const models::Cycle& var = *var##_cycle

struct Solved {
  pr::SeriesHevProblem problem;
  models::Cycle cycle;
  dp::Problem dp_problem;
  dp::Solution solution;
  pr::Summary summary;
};

Solved SolveSeries(const models::Cycle& cycle, const pr::SeriesHevParams& params,
                   pr::GridSettings grids = {}, const dp::Boundary* boundary = nullptr) {
  Solved s{pr::SeriesHevProblem(params), cycle, {}, {}, {}};
  s.dp_problem = s.problem.Build(s.cycle, grids);
  dp::Options o = s.problem.DefaultOptions();
  o.num_threads = 1;
  if (boundary != nullptr) o.boundary = *boundary;
  s.solution = dp::Solve(s.dp_problem, o);
  if (s.solution.ok()) {
    s.summary = pr::SummarizeSolution(s.problem, s.cycle, s.dp_problem, s.solution, grids);
  }
  return s;
}

Solved SolveSeries(const models::Cycle& cycle) {
  const pr::SeriesHevParams defaults;
  return SolveSeries(cycle, defaults);
}

// The conventional bus with the hybrid's engine: an Allison B 400 R-type six-speed automatic
// (ratios 3.49, 1.86, 1.41, 1.00, 0.75, 0.65) on a 5.74 rear axle, efficiency 0.95, shifting to
// keep the engine between 1000 and 2000 rpm; launches slip the clutch (no torque converter).
models::ConventionalResult ConventionalBus(const pr::SeriesHevParams& p, const models::Cycle& cycle,
                                           bool start_stop) {
  models::GearboxParams g;
  g.ratios = {3.49, 1.86, 1.41, 1.00, 0.75, 0.65};
  g.final_drive = 5.74;
  g.efficiency = 0.95;
  const models::Gearbox gearbox(g);
  const models::Vehicle vehicle(p.vehicle.params);
  const auto engine = p.engine.Make();
  const auto schedule = models::ShiftSchedule::FromEngineSpeedBand(
      gearbox, p.vehicle.params.wheel_radius, 1000.0 * kRpm, 2000.0 * kRpm);
  models::ConventionalOptions o;
  o.start_stop = start_stop;
  return models::ConventionalFuelConsumption(cycle, vehicle, gearbox, schedule, *engine, o);
}

// Thermostat (book ch. 7): the genset runs at its best-efficiency power from the moment the SOC
// falls below `low` until it exceeds `high`.
class Thermostat final : public dp::Controller {
 public:
  Thermostat(double power, double low, double high) : power_(power), low_(low), high_(high) {}
  std::string name() const override { return "thermostat"; }
  void Reset(const dp::Problem&) override { on_ = false; }
  bool Decide(const dp::Stage&, std::span<const double> x, dp::StageEvaluator&,
              std::span<double> u) override {
    if (x[0] < low_) on_ = true;
    if (x[0] > high_) on_ = false;
    u[0] = on_ ? power_ : 0.0;
    return true;
  }

 private:
  double power_, low_, high_;
  bool on_ = false;
};

}  // namespace

void ExpectLessFuelThanTheConventionalBus(const models::Cycle& cycle) {
  // Like with like: the sec. 3.3 conventional model carries no auxiliary load.
  pr::SeriesHevParams p;
  p.auxiliary_power = 0.0;
  const Solved s = SolveSeries(cycle, p);
  ASSERT_TRUE(s.solution.ok()) << s.solution.message;
  EXPECT_TRUE(s.summary.final_state_in_box);
  // The conventional bus cannot follow a few stages where the 194 kW engine lacks power at the
  // schedule's gear; their fuel is the Willans line's extrapolation beyond full load, which
  // flatters it (a bigger engine would burn more).
  for (bool start_stop : {false, true}) {
    const models::ConventionalResult conventional = ConventionalBus(p, cycle, start_stop);
    EXPECT_LT(conventional.num_infeasible, 0.03 * cycle.num_stages());
    EXPECT_LT(s.summary.soc_corrected_fuel_kg, 0.9 * conventional.fuel_mass)
        << cycle.name() << (start_stop ? " (start-stop)" : "") << ": hybrid "
        << s.summary.soc_corrected_fuel_kg << " kg, conventional " << conventional.fuel_mass;
  }
}

TEST(SeriesHev, TheHybridBusUsesLessFuelThanTheConventionalBus) {
  ExpectLessFuelThanTheConventionalBus(models::Jp1015Cycle());
}

TEST(SeriesHev, TheHybridBusUsesLessFuelThanTheConventionalBusOnTheManhattanCycle) {
  DPEM_CYCLE_OR_SKIP(manhattan, "manhattan");
  ExpectLessFuelThanTheConventionalBus(manhattan);
}

TEST(SeriesHev, FinalSocInItsBoxOnBusCyclesAndOnTheNedc) {
  std::vector<models::Cycle> cycles = {models::NedcCycle()};
  for (const char* name : {"manhattan", "occ"}) {
    if (auto c = Cycle(name)) cycles.push_back(*c);
  }
  for (const models::Cycle& cycle : cycles) {
    const Solved s = SolveSeries(cycle);
    ASSERT_TRUE(s.solution.ok()) << cycle.name() << ": " << s.solution.message;
    EXPECT_TRUE(s.summary.final_state_in_box) << cycle.name();
    EXPECT_GE(s.summary.final_soc, 0.6 - 1e-9) << cycle.name();
    EXPECT_LE(s.summary.final_soc, 0.7 + 1e-9) << cycle.name();
    // Charge sustaining, and a plausible consumption for a 15 t bus.
    EXPECT_GT(s.summary.fuel_l_per_100km, 15.0) << cycle.name();
    EXPECT_LT(s.summary.fuel_l_per_100km, 80.0) << cycle.name();
    EXPECT_NEAR(s.solution.cost, s.summary.fuel_kg, 1e-12);
  }
}

void ExpectNoWorseThanAThermostat(const models::Cycle& cycle) {
  const Solved s = SolveSeries(cycle);
  ASSERT_TRUE(s.solution.ok()) << s.solution.message;
  const double best = s.problem.GensetBestPower();
  int compared = 0;
  for (double low : {0.59, 0.6, 0.61, 0.62}) {
    for (double width : {0.01, 0.02, 0.04}) {
      for (double power : {best, 0.8 * best, 1.2 * best}) {
        Thermostat policy(power, low, low + width);
        const dp::SimulationResult r = dp::Simulate(s.dp_problem, policy);
        if (r.status != dp::Status::kOptimal || !r.final_state_in_box) continue;
        ++compared;
        // DP is optimal on its grids; the policy runs on the continuous state and power, so
        // allow the grids' own error (well below 0.5 % at 401 SOC and 41 power points).
        EXPECT_LE(s.solution.cost, r.cost * 1.005)
            << cycle.name() << ": low " << low << " width " << width << " power " << power;
      }
    }
  }
  EXPECT_GE(compared, 3) << cycle.name() << ": too few thermostat settings ended in the box";
}

TEST(SeriesHev, DpIsNoWorseThanAThermostatThatEndsInTheBox) {
  ExpectNoWorseThanAThermostat(models::Jp1015Cycle());
}

TEST(SeriesHev, DpIsNoWorseThanAThermostatOnTheManhattanCycle) {
  DPEM_CYCLE_OR_SKIP(manhattan, "manhattan");
  ExpectNoWorseThanAThermostat(manhattan);
}

TEST(SeriesHev, EnergyBalanceOfTheSignalsCloses) {
  // engine + battery (chemical) = wheels + auxiliaries + every loss + rotor inertia + brakes.
  for (bool engine_state : {false, true}) {
    pr::SeriesHevParams p;
    p.engine_state = engine_state;
    const Solved s = SolveSeries(models::Jp1015Cycle(), p, {201, 21});
    ASSERT_TRUE(s.solution.ok()) << s.solution.message;
    const dp::Trajectory& t = s.solution.trajectory;
    double supplied = 0.0, used = 0.0, scale = 0.0;
    for (int k = 0; k < t.num_stages(); ++k) {
      auto at = [&](const std::string& name) { return t.signals(k, t.SignalIndex(name)); };
      const double in = at(pr::signals::kEnginePower) + at(pr::signals::kBatteryChemicalPower);
      const double out = at(pr::signals::kWheelPower) + at(pr::signals::kAuxiliaryPower) +
                         at("generator_loss") + at("motor_loss") + at("reduction_loss") +
                         at("battery_loss") + at("inertia_power") + at(pr::signals::kBrakePower);
      ASSERT_NEAR(in, out, 1e-6 * (1.0 + std::abs(at(pr::signals::kWheelPower)))) << "stage " << k;
      // The bus: battery = motor + auxiliaries + generator (negative when generating).
      ASSERT_NEAR(at(pr::signals::kBatteryPower),
                  at(pr::signals::kMotorElectricPower) + at(pr::signals::kAuxiliaryPower) +
                      at(pr::signals::kGeneratorElectricPower),
                  1e-9 * (1.0 + std::abs(at(pr::signals::kBatteryPower))));
      ASSERT_GE(at(pr::signals::kBrakePower), -1e-9);
      ASSERT_GE(at("generator_loss"), -1e-9);
      supplied += in;
      used += out;
      scale += std::abs(at(pr::signals::kWheelPower));
    }
    EXPECT_NEAR(supplied, used, 1e-6 * scale);
    // Regenerative braking recovered energy: the motor generated in some stages.
    EXPECT_LT(t.Column(pr::signals::kMotorElectricPower).minCoeff(), -10e3);
  }
}

TEST(SeriesHev, StartCostsReduceTheNumberOfStarts) {
  const models::Cycle cycle = models::Jp1015Cycle();
  // The engine-state variant has two states, so both solve with the plain method (no line).
  const dp::Boundary none = dp::Boundary::kNone;
  const Solved free_starts = SolveSeries(cycle, pr::SeriesHevParams(), {201, 21}, &none);
  pr::SeriesHevParams p;
  p.engine_state = true;
  p.start_fuel = 5e-3;
  const Solved costly = SolveSeries(cycle, p, {201, 21});
  ASSERT_TRUE(free_starts.solution.ok() && costly.solution.ok()) << costly.solution.message;
  EXPECT_GT(free_starts.summary.engine_starts, 5);
  EXPECT_LT(costly.summary.engine_starts, free_starts.summary.engine_starts / 2);
  EXPECT_NEAR(costly.solution.cost, costly.summary.fuel_kg + 5e-3 * costly.summary.engine_starts,
              1e-9);
  EXPECT_TRUE(costly.summary.final_state_in_box);
  // With free starts the engine-state variant finds the 1-state optimum again.
  p.start_fuel = 0.0;
  const Solved zero = SolveSeries(cycle, p, {201, 21});
  ASSERT_TRUE(zero.solution.ok());
  EXPECT_NEAR(zero.solution.cost_to_go_initial, free_starts.solution.cost_to_go_initial,
              1e-9 * free_starts.solution.cost_to_go_initial);
}

TEST(SeriesHev, TheGensetRunsOnTheEnginesOptimalOperatingLine) {
  // At every input power the genset's fuel is no more than the engine's at any speed it can
  // run that power at (a brute-force search over 2000 speeds, independent of the line).
  const pr::SeriesHevProblem problem;
  const models::Cycle cycle = models::Jp1015Cycle();
  const dp::Problem dp_problem = problem.Build(cycle, {201, 41});
  dp::StageEvaluator evaluator(dp_problem);
  const auto engine = problem.params().engine.Make();
  const models::Array speeds = models::Array::LinSpaced(2000, 700.0 * kRpm, 2600.0 * kRpm);
  const dp::Axis& powers = dp_problem.inputs.input(0).values;
  const std::vector<double> x = {0.6};
  for (int i = 1; i < powers.size(); ++i) {
    const double power = powers[i];
    const models::EngineOperation op = engine->Evaluate(speeds, power / speeds);
    double least = INFINITY;
    for (Eigen::Index j = 0; j < speeds.size(); ++j) {
      if (op.feasible(j)) least = std::min(least, op.fuel_rate(j));
    }
    const std::vector<double> u = {power};
    const dp::StageEvaluation& e = evaluator.EvaluateOne(0, x, u);
    ASSERT_TRUE(e.feasible[0]) << power;
    EXPECT_LE(e.cost[0], least * 1.002) << "power " << power;
    EXPECT_GE(e.cost[0], least * 0.995) << "power " << power;
  }
  // The thermostat's set point is the best electric-per-fuel point of the line.
  const double best = problem.GensetBestPower();
  EXPECT_GT(best, 30e3);
  EXPECT_LT(best, problem.GensetMaxPower());
  const double efficiency = problem.GensetBestEfficiency();
  EXPECT_GT(efficiency, 0.35);
  EXPECT_LT(efficiency, 0.45);  // a diesel's ~43 % times the generator's 92 %
}

TEST(SeriesHev, HandCheckedStage) {
  // Book ch. 2 and 4 by hand for one stage of the 10-15 mode with the genset at 60 kW.
  const pr::SeriesHevProblem problem;
  const models::Cycle cycle = models::Jp1015Cycle();
  const dp::Problem dp_problem = problem.Build(cycle, {201, 41});
  dp::StageEvaluator evaluator(dp_problem);
  const double m = 15000.0, theta_w = 90.0, r = 0.48, cd_a = 0.7 * 7.0, cr = 0.008, rho = 1.18;
  const double gamma = 6.2, eta = 0.95, theta_m = 1.0, eta_m = 0.9, eta_g = 0.92, aux = 8e3;
  const double u_oc = 594.0, r_i = 0.18, q = 40.0 * 3600.0;
  int checked = 0;
  for (int k = 0; k < cycle.num_stages(); ++k) {
    const double v = cycle.StageSpeed()(k), a = cycle.StageAcceleration()(k);
    if (v < 1.0 || a <= 0.1) continue;  // accelerating stages: motoring, no brakes
    const double force = 0.5 * rho * cd_a * v * v + cr * m * 9.81 + (m + theta_w / (r * r)) * a;
    const double w_m = gamma * v / r;
    const double t_m = force * r / (gamma * eta) + theta_m * gamma * a / r;
    const double p_motor = t_m * w_m / eta_m;
    const double p_battery = p_motor + aux - eta_g * 60e3;
    const double current = (u_oc - std::sqrt(u_oc * u_oc - 4.0 * r_i * p_battery)) / (2.0 * r_i);
    // h = 1 s; the coulombic efficiency 0.99 applies to charging currents only.
    const double soc_next = 0.6 - (current < 0.0 ? 0.99 : 1.0) * current / q;
    const std::vector<double> x = {0.6}, u = {60e3};
    const dp::StageEvaluation& e = evaluator.EvaluateOne(k, x, u);
    ASSERT_TRUE(e.feasible[0]) << "stage " << k;
    EXPECT_NEAR(e.x_next[0][0], soc_next, 1e-12) << "stage " << k;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  // At standstill with the genset off nothing but the auxiliaries draws: I = f(8 kW), no fuel.
  const std::vector<double> x = {0.6}, off = {0.0};
  const dp::StageEvaluation& e = evaluator.EvaluateOne(0, x, off);
  const double current = (u_oc - std::sqrt(u_oc * u_oc - 4.0 * r_i * aux)) / (2.0 * r_i);
  EXPECT_NEAR(e.x_next[0][0], 0.6 - current / q, 1e-12);
  EXPECT_EQ(e.cost[0], 0.0);
}

TEST(SeriesHev, RunsOnTheNedcAndSaysWhyItCannotDriveTheNewYorkBusCycle) {
  const Solved nedc = SolveSeries(models::NedcCycle());
  ASSERT_TRUE(nedc.solution.ok()) << nedc.solution.message;
  EXPECT_EQ(nedc.problem.TractionDiagnosis(nedc.cycle), "");
  DPEM_CYCLE_OR_SKIP(nycbus, "nycbus");
  // Its 1 Hz trace accelerates at 1.6 m/s^2 at 42 km/h: 323 kW at the motor for a 15 t bus.
  const std::string why = nedc.problem.TractionDiagnosis(nycbus);
  EXPECT_NE(why.find("stage 77"), std::string::npos) << why;
  EXPECT_NE(why.find("motor.max_power"), std::string::npos) << why;
  const Solved s = SolveSeries(nycbus, pr::SeriesHevParams(), {101, 11});
  EXPECT_EQ(s.solution.status, dp::Status::kInfeasible);
  // A lighter bus (12 t, nearly empty) can.
  pr::SeriesHevParams light;
  light.vehicle.params.mass = 12000.0;
  EXPECT_EQ(pr::SeriesHevProblem(light).TractionDiagnosis(nycbus), "");
}

TEST(SeriesHev, RegisteredAndItsConfigReadsBack) {
  auto problem = pr::MakeProblem("series");
  EXPECT_EQ(problem->name(), "series");
  const std::string toml = problem->ConfigToml();
  auto fresh = pr::MakeProblem("series");
  EXPECT_NO_THROW(fresh->Config().LoadString(toml, "series.toml"));
  EXPECT_EQ(fresh->ConfigToml(), toml);
  // A curve of the wrong length names its key.
  auto bad = pr::MakeProblem("series");
  bad->Parameters().LoadString("[engine]\nmax_torque = [500, 600]\n", "bad.toml");
  try {
    (void)bad->Build(models::Jp1015Cycle(), {});
    ADD_FAILURE() << "no ConfigError";
  } catch (const dpem::base::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("engine.max_torque"), std::string::npos) << e.what();
  }
}
