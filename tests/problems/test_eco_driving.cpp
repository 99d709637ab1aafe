// Scenario tests of the eco-driving problem, a DP over distance (case studies 5 and 6). References:
// a stage by hand (the kinetic-energy step, the motor and the battery), an exhaustive search over
// every force sequence of a short route, constant-speed cruising through the same forward
// simulation, and the energy balance of the signals.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/problems/eco_driving.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/summary.hpp"
#include "problems/scenario_support.hpp"

namespace dp = dpem::dp;
namespace models = dpem::models;
namespace pr = dpem::problems;

namespace {

struct Solved {
  pr::EcoDrivingProblem problem;
  models::Cycle cycle;
  dp::Problem dp_problem;
  dp::Solution solution;
};

Solved SolveEco(const models::Cycle& cycle, const pr::EcoDrivingParams& params,
                pr::GridSettings grids = {}, int threads = 1) {
  Solved s{pr::EcoDrivingProblem(params), cycle, {}, {}};
  s.dp_problem = s.problem.Build(s.cycle, grids);
  dp::Options o = s.problem.DefaultOptions();
  o.num_threads = threads;
  o.min_pairs_per_thread = 0;  // two threads share even a small stage
  s.solution = dp::Solve(s.dp_problem, o);
  return s;
}

// A cycle of `distance` m in `duration` s (a trapezoid; only its distance and duration matter).
models::Cycle Trip(double distance, double duration) {
  const double v = distance / (duration - 10.0);
  models::Array t(4), speed(4);
  t << 0.0, 10.0, duration - 10.0, duration;
  speed << 0.0, v, v, 0.0;
  return models::Cycle("trip", t, speed);
}

double Energy(const dp::Trajectory& t) {
  return t.Column(pr::signals::kBatteryChemicalPower).dot(t.Column("stage_time"));
}

}  // namespace

TEST(EcoDriving, TheStageIsADistanceStep) {
  const pr::EcoDrivingProblem problem;
  const models::Cycle nedc = models::NedcCycle();
  const dp::Problem q = problem.Build(nedc, {});
  EXPECT_NEAR(q.h * q.num_stages, nedc.Distance(), 1e-9);
  EXPECT_NEAR(q.h, 50.0, 0.5);
  EXPECT_EQ(q.grid.names()[0], "speed");
  EXPECT_EQ(q.grid.names()[1], "time");
  EXPECT_DOUBLE_EQ(q.FinalUpper(1), nedc.Duration());
  EXPECT_DOUBLE_EQ(q.FinalLower(1), nedc.Duration() - 30.0);
  EXPECT_NEAR(q.grid.axis(0)[q.grid.axis(0).size() - 1], 120.0 / 3.6, 0.1);  // NEDC's top speed
}

TEST(EcoDriving, HandCheckedStage) {
  const pr::EcoDrivingProblem problem;
  const dp::Problem q = problem.Build(models::NedcCycle(), {});
  dp::StageEvaluator evaluator(q);
  const double m = 1620.0, theta_w = 0.6, r = 0.316, cd_a = 0.29 * 2.29, cr = 0.009, rho = 1.18;
  const double gamma = 7.94, eta = 0.97, theta_m = 0.04, eta_m = 0.9, aux = 300.0;
  const double u_oc = 360.0, r_b = 0.12, ds = q.h;
  const double m_eff = m + theta_w / (r * r) + theta_m * gamma * gamma / (r * r);
  for (double v0 : {0.0, 8.0, 20.0}) {
    for (double force : {1500.0, 300.0, -800.0}) {
      const double resistance = 0.5 * rho * cd_a * v0 * v0 + cr * m * 9.81;
      const double e = v0 * v0 + 2.0 * ds * (force - resistance) / m_eff;
      const std::vector<double> x = {v0, 100.0}, u = {force};
      const dp::StageEvaluation& ev = evaluator.EvaluateOne(3, x, u);
      if (e < 0.0 || (v0 == 0.0 && e <= 0.0)) {
        EXPECT_FALSE(ev.feasible[0]) << v0 << " " << force;
        continue;
      }
      const double v1 = std::sqrt(e), dt = 2.0 * ds / (v0 + v1);
      const double w_m = gamma * 0.5 * (v0 + v1) / r;
      const double t_m = force > 0.0 ? force * r / (gamma * eta) : force * r * eta / gamma;
      const double p_m = force > 0.0 ? t_m * w_m / eta_m : t_m * w_m * eta_m;
      const double p_b = p_m + aux;
      const double i = (u_oc - std::sqrt(u_oc * u_oc - 4.0 * r_b * p_b)) / (2.0 * r_b);
      ASSERT_TRUE(ev.feasible[0]) << v0 << " " << force;
      EXPECT_NEAR(ev.x_next[0][0], v1, 1e-12);
      EXPECT_NEAR(ev.x_next[1][0], 100.0 + dt, 1e-9);
      EXPECT_NEAR(ev.cost[0], u_oc * i * dt, 1e-9 * std::abs(u_oc * i * dt));
    }
  }
}

TEST(EcoDriving, DpFindsTheOptimumOfAnExhaustiveSearchOnAShortRoute) {
  // 300 m in 40 s (20 s to 40 s), six steps of 50 m, every sequence of 11 forces (11^6 = 1.8
  // million) searched depth first through the model; DP on the same force grid can do no better.
  const models::Cycle trip = Trip(300.0, 40.0);
  pr::EcoDrivingParams p = pr::LeafEcoDriving();
  p.time_window = 20.0;
  p.final_speed = 6.0;
  p.time_points = 401;
  p.speed_limit = 20.0;
  const Solved s = SolveEco(trip, p, {201, 11});
  ASSERT_TRUE(s.solution.ok()) << s.solution.message;
  dp::StageEvaluator evaluator(s.dp_problem);
  double best = INFINITY;
  std::function<void(int, double, double, double)> search = [&](int k, double v, double t,
                                                                double cost) {
    if (k == s.dp_problem.num_stages) {
      if (v <= 6.0 + 1e-12 && t >= 20.0 - 1e-9 && t <= 40.0 + 1e-9) best = std::min(best, cost);
      return;
    }
    const std::vector<double> x = {v, t};
    const dp::StageEvaluation& e = evaluator.EvaluateGrid(k, x, false);
    std::vector<std::array<double, 3>> next;
    for (int64_t i = 0; i < e.size; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (e.feasible[ui]) next.push_back({e.x_next[0][ui], e.x_next[1][ui], e.cost[ui]});
    }
    for (const auto& [v1, t1, c] : next) search(k + 1, v1, t1, cost + c);
  };
  search(0, 0.0, 0.0, 0.0);
  ASSERT_TRUE(std::isfinite(best));
  EXPECT_GE(s.solution.cost, best - 1e-9 * std::abs(best));
  EXPECT_LE(s.solution.cost, best + 0.01 * std::abs(best))
      << "DP " << s.solution.cost << ", best " << best;
}

TEST(EcoDriving, EnergyBalanceClosesLimitsHoldAndItBeatsConstantSpeedCruising) {
  // The ECE-15 (1 km in 195 s, 21 stages of 50 m): the NEDC's 220 stages take 16 s, which CI's
  // sanitizer build would multiply; dpem solve eco-driving --cycle nedc gives the README figure.
  const models::Cycle cycle = models::Ece15Cycle();
  const double arrival = cycle.Duration();
  const Solved s = SolveEco(cycle, pr::LeafEcoDriving());
  ASSERT_TRUE(s.solution.ok()) << s.solution.message;
  const dp::Trajectory& t = s.solution.trajectory;
  double time = 0.0, supplied = 0.0, used = 0.0, demand = 0.0;
  for (int k = 0; k < t.num_stages(); ++k) {
    auto at = [&](const std::string& name) { return t.signals(k, t.SignalIndex(name)); };
    const double in = at(pr::signals::kBatteryChemicalPower);
    const double out = at("kinetic_power") + at("road_load_power") +
                       at(pr::signals::kAuxiliaryPower) + at("motor_loss") + at("reduction_loss") +
                       at("battery_loss") + at(pr::signals::kBrakePower);
    const double scale = std::abs(at(pr::signals::kWheelPower)) + at(pr::signals::kAuxiliaryPower);
    ASSERT_NEAR(in, out, 1e-6 * scale) << "stage " << k;
    ASSERT_NEAR(at(pr::signals::kWheelPower), at("kinetic_power") + at("road_load_power"),
                1e-6 * scale);
    ASSERT_GE(at(pr::signals::kBrakePower), -1e-9);
    EXPECT_LE(t.states(k + 1, 0), 120.0 / 3.6 + 1e-9);  // the speed limit
    time += at("stage_time");
    supplied += in * at("stage_time");
    used += out * at("stage_time");
    demand += scale * at("stage_time");
  }
  EXPECT_NEAR(supplied, used, 1e-6 * demand);
  EXPECT_NEAR(time, t.states(t.num_stages(), 1), 1e-6);
  EXPECT_NEAR(s.solution.cost, Energy(t), 1e-9 * s.solution.cost);
  // Arrival in the window, at (nearly) standstill.
  EXPECT_GE(t.states(t.num_stages(), 1), arrival - pr::LeafEcoDriving().time_window - 1e-6);
  EXPECT_LE(t.states(t.num_stages(), 1), arrival + 1e-6);
  EXPECT_LE(t.states(t.num_stages(), 0), 5.0 + 1e-9);
  // Constant-speed cruising arriving at the same time, launched and stopped at 0.5 to 2 m/s^2,
  // through the same model and simulation: DP is optimal on its grids, allow their error.
  for (double a : {0.5, 1.0, 2.0}) {
    pr::EcoDrivingParams p = pr::LeafEcoDriving();
    p.baseline_acceleration = a;
    const pr::EcoDrivingResult base =
        pr::EcoDrivingProblem(p).ConstantSpeedBaseline(cycle, t.states(t.num_stages(), 1));
    ASSERT_TRUE(base.completed) << base.message;
    EXPECT_NEAR(base.arrival_time_s, t.states(t.num_stages(), 1), 0.5);
    EXPECT_LE(s.solution.cost / 1e3, base.energy_kj * 1.01) << "a = " << a;
    std::printf("[ figures ] a = %.1f: constant %.2f km/h, %.0f kJ; DP %.0f kJ (%.1f %% less)\n", a,
                base.cruise_speed * 3.6, base.energy_kj, s.solution.cost / 1e3,
                100.0 * (1.0 - s.solution.cost / 1e3 / base.energy_kj));
  }
}

TEST(EcoDriving, ResultsDoNotDependOnTheNumberOfThreads) {
  const models::Cycle trip = Trip(1000.0, 100.0);
  pr::EcoDrivingParams p = pr::LeafEcoDriving();
  p.speed_limit = 20.0;
  const Solved one = SolveEco(trip, p, {}, 1);
  const Solved two = SolveEco(trip, p, {}, 2);
  ASSERT_TRUE(one.solution.ok() && two.solution.ok()) << one.solution.message;
  EXPECT_EQ(one.solution.cost, two.solution.cost);
  EXPECT_TRUE(one.solution.trajectory.states == two.solution.trajectory.states);
}

TEST(EcoDriving, RegisteredAndItsConfigReadsBackAndBadValuesNameTheirKey) {
  auto problem = pr::MakeProblem("eco-driving");
  const std::string toml = problem->ConfigToml();
  EXPECT_NE(toml.find("[route]"), std::string::npos);
  auto fresh = pr::MakeProblem("eco-driving");
  EXPECT_NO_THROW(fresh->Config().LoadString(toml, "eco.toml"));
  EXPECT_EQ(fresh->ConfigToml(), toml);
  dpem::test::ExpectConfigError("eco-driving", "[route]\ntime_window = 5000.0\n",
                                "route.time_window");
  dpem::test::ExpectConfigError("eco-driving", "[route]\nspeed_limit = 5.0\n", "route.speed_limit");
  dpem::test::ExpectConfigError("eco-driving", "[control]\ndistance_step = -1.0\n",
                                "control.distance_step");
  dpem::test::ExpectConfigError("eco-driving", "[route]\nlimit_positions = [500.0]\n",
                                "route.limit_speeds");
  dpem::test::ExpectConfigError(
      "eco-driving", "[route]\nlimit_positions = [500.0, 100.0]\nlimit_speeds = [5.0, 6.0]\n",
      "key 'route.limit_positions', element 2");
}

TEST(EcoDriving, LowerLimitsAlongTheRouteHoldAtEveryNodeAndCostEnergy) {
  // The ECE-15's 1 km in 195 s with 15 km/h from 500 m on: the first half must be driven faster.
  const models::Cycle cycle = models::Ece15Cycle();
  pr::EcoDrivingParams limited = pr::LeafEcoDriving();
  limited.limit_positions = {500.0};
  limited.limit_speeds = {15.0 / 3.6};
  const Solved free = SolveEco(cycle, pr::LeafEcoDriving());
  const Solved s = SolveEco(cycle, limited);
  ASSERT_TRUE(free.solution.ok()) << free.solution.message;
  ASSERT_TRUE(s.solution.ok()) << s.solution.message;
  const dp::Trajectory& t = s.solution.trajectory;
  const double step = s.dp_problem.h;
  bool slowed = false;
  for (int k = 0; k <= t.num_stages(); ++k) {
    if (k * step >= 500.0 - 1e-9) {
      EXPECT_LE(t.states(k, 0), 15.0 / 3.6 + 1e-9) << "node " << k;
    }
    slowed = slowed || (k * step < 500.0 && t.states(k, 0) > 15.0 / 3.6 + 0.5);
  }
  EXPECT_TRUE(slowed) << "the first half is driven faster than the limit of the second";
  EXPECT_GT(s.solution.cost, free.solution.cost);
  // Cruising below the same limits, through the same simulation.
  const pr::EcoDrivingResult base =
      s.problem.ConstantSpeedBaseline(cycle, t.states(t.num_stages(), 1));
  ASSERT_TRUE(base.completed) << base.message;
  EXPECT_LE(s.solution.cost / 1e3, base.energy_kj * 1.01);
}

TEST(EcoDriving, APriceOnTimeIsPaidPerSecondAndArrivesEarlier) {
  // A wide window (95 to 195 s): without a price the DP takes its time; with 3 kW per second of
  // travel it arrives earlier, and its cost is the energy plus the price times the travel time.
  const models::Cycle cycle = models::Ece15Cycle();
  pr::EcoDrivingParams p = pr::LeafEcoDriving();
  p.time_window = 100.0;
  const Solved slow = SolveEco(cycle, p);
  p.time_price = 3000.0;
  const Solved fast = SolveEco(cycle, p);
  ASSERT_TRUE(slow.solution.ok()) << slow.solution.message;
  ASSERT_TRUE(fast.solution.ok()) << fast.solution.message;
  const dp::Trajectory& t = fast.solution.trajectory;
  const double arrival = t.states(t.num_stages(), 1);
  EXPECT_LT(arrival, slow.solution.trajectory.states(t.num_stages(), 1) - 5.0);
  EXPECT_NEAR(fast.solution.cost, Energy(t) + 3000.0 * arrival, 1e-9 * fast.solution.cost);
  EXPECT_NEAR(slow.solution.cost, Energy(slow.solution.trajectory), 1e-9 * slow.solution.cost);
}
