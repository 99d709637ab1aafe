// Scenario tests of the parallel HEV: references from the conventional vehicle (book 3.3),
// heuristic policies run through the same simulator, and the energy balance of the signals.
#include <gtest/gtest.h>

#include <cmath>

#include "dp/bitwise.hpp"
#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/models/conventional.hpp"
#include "dpem/models/shift_schedule.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/summary.hpp"

namespace dp = dpem::dp;
namespace models = dpem::models;
namespace pr = dpem::problems;

namespace {

struct Solved {
  pr::ParallelHevProblem problem;
  models::Cycle cycle;
  dp::Problem dp_problem;
  dp::Solution solution;
  pr::Summary summary;
};

Solved SolveParallel(const std::string& cycle_name, const pr::ParallelHevParams& params,
                     pr::GridSettings grids = {201, 41}, const dp::Boundary* boundary = nullptr) {
  Solved s{pr::ParallelHevProblem(params), models::BuiltinCycle(cycle_name), {}, {}, {}};
  s.dp_problem = s.problem.Build(s.cycle, grids);
  dp::Options o = s.problem.DefaultOptions();
  o.num_threads = 1;
  if (boundary != nullptr) o.boundary = *boundary;
  s.solution = dp::Solve(s.dp_problem, o);
  s.summary = pr::SummarizeSolution(s.problem, s.cycle, s.dp_problem, s.solution, grids);
  return s;
}

Solved SolveParallel(const std::string& cycle_name) {
  const pr::ParallelHevParams defaults;
  return SolveParallel(cycle_name, defaults);
}

// Torque split c in traction, full recovery when braking.
class ConstantSplit final : public dp::Controller {
 public:
  explicit ConstantSplit(double split) : split_(split) {}
  std::string name() const override { return "constant split"; }
  bool Decide(const dp::Stage& stage, std::span<const double>, dp::StageEvaluator&,
              std::span<double> u) override {
    const double wheel_torque = stage.w[3];
    u[0] = wheel_torque > 0.0 ? split_ : 1.0;
    return true;
  }

 private:
  double split_;
};

}  // namespace

TEST(ParallelHev, UsesLessFuelThanTheConventionalCarWithTheSameEngine) {
  for (const std::string cycle : {"nedc", "jp1015"}) {
    const Solved s = SolveParallel(cycle);
    ASSERT_TRUE(s.solution.ok()) << s.solution.message;
    // The same car without the electric path (book 3.3), same engine, gearbox and schedule.
    const pr::ParallelHevParams& p = s.problem.params();
    const models::Vehicle vehicle(p.vehicle.params);
    const models::Gearbox gearbox(p.gearbox.params);
    const auto engine = p.engine.Make();
    const auto schedule = models::ShiftSchedule::FromEngineSpeedBand(
        gearbox, p.vehicle.params.wheel_radius, p.gearbox.shift_low_speed,
        p.gearbox.shift_high_speed);
    models::ConventionalOptions start_stop;
    start_stop.start_stop = true;  // the hybrid stops its engine at rest: compare like with like
    const models::ConventionalResult conventional = models::ConventionalFuelConsumption(
        s.cycle, vehicle, gearbox, schedule, *engine, start_stop);
    ASSERT_EQ(conventional.num_infeasible, 0);
    EXPECT_LT(s.summary.fuel_kg, 0.9 * conventional.fuel_mass)
        << cycle << ": hybrid " << s.summary.fuel_kg << " kg, conventional "
        << conventional.fuel_mass;
    EXPECT_TRUE(s.summary.final_state_in_box) << cycle;
    EXPECT_GE(s.summary.final_soc, 0.5 - 1e-9);
    EXPECT_LE(s.summary.final_soc, 0.6 + 1e-9);
  }
}

TEST(ParallelHev, DpIsNoWorseThanAnyConstantSplitThatEndsInTheBox) {
  const Solved s = SolveParallel("nedc");
  ASSERT_TRUE(s.solution.ok()) << s.solution.message;
  int compared = 0;
  for (double c = -0.5; c <= 1.0001; c += 0.025) {
    ConstantSplit policy(c);
    const dp::SimulationResult r = dp::Simulate(s.dp_problem, policy);
    if (r.status != dp::Status::kOptimal || !r.final_state_in_box) continue;
    ++compared;
    // DP is optimal on the grid; the policy runs on the continuous state, so allow the grid's own
    // error (a fraction of a percent at 201 SOC points).
    EXPECT_LE(s.solution.cost, r.cost * 1.002) << "split " << c;
  }
  EXPECT_GE(compared, 1) << "no constant split ended inside the final box";
}

TEST(ParallelHev, EnergyBalanceOfTheSignalsCloses) {
  // wheel = engine + battery (chemical) - auxiliaries - every loss - inertia, stage by stage.
  const Solved s = SolveParallel("nedc");
  ASSERT_TRUE(s.solution.ok());
  const dp::Trajectory& t = s.solution.trajectory;
  auto sum = [&](const std::string& name) { return t.Column(name).sum(); };
  const double wheel = sum(pr::signals::kWheelPower);
  const double supplied = sum(pr::signals::kEnginePower) + sum(pr::signals::kBatteryChemicalPower) -
                          sum(pr::signals::kAuxiliaryPower);
  const double lost = sum("gearbox_loss") + sum("clutch_loss") + sum("motor_loss") +
                      sum("battery_loss") + sum("inertia_power") + sum(pr::signals::kBrakePower);
  const double scale = t.Column(pr::signals::kWheelPower).cwiseAbs().sum();
  EXPECT_NEAR(wheel, supplied - lost, 1e-6 * scale);
  // And stage by stage.
  for (int k = 0; k < t.num_stages(); ++k) {
    auto at = [&](const std::string& name) { return t.signals(k, t.SignalIndex(name)); };
    const double balance = at(pr::signals::kEnginePower) + at(pr::signals::kBatteryChemicalPower) -
                           at(pr::signals::kAuxiliaryPower) - at("gearbox_loss") -
                           at("clutch_loss") - at("motor_loss") - at("battery_loss") -
                           at("inertia_power") - at(pr::signals::kBrakePower) -
                           at(pr::signals::kWheelPower);
    ASSERT_NEAR(balance, 0.0, 1e-6 * (1.0 + std::abs(at(pr::signals::kWheelPower))))
        << "stage " << k;
  }
  // The fuel is the integral of the fuel rate, and the DP cost is that fuel.
  EXPECT_NEAR(s.summary.fuel_kg, s.solution.cost, 1e-12);
}

TEST(ParallelHev, TheGearByDpAndTheEngineStateVariantsSolve) {
  const Solved base = SolveParallel("jp1015");
  ASSERT_TRUE(base.solution.ok());

  pr::ParallelHevParams gear_dp;
  gear_dp.gearbox.choice = "dp";
  const Solved gears = SolveParallel("jp1015", gear_dp, {101, 21});
  ASSERT_TRUE(gears.solution.ok()) << gears.solution.message;
  const Solved schedule_coarse =
      SolveParallel("jp1015", pr::ParallelHevParams(), pr::GridSettings{101, 21});
  // Choosing the gear can only help (the schedule's gears are among the choices).
  EXPECT_LE(gears.solution.cost_to_go_initial, schedule_coarse.solution.cost_to_go_initial + 1e-12);

  pr::ParallelHevParams with_starts;
  with_starts.engine_state = true;
  with_starts.start_fuel = 1e-3;
  const Solved starts = SolveParallel("jp1015", with_starts, {101, 21});
  ASSERT_TRUE(starts.solution.ok()) << starts.solution.message;
  // Start costs make the optimum start less often than the free-start optimum.
  EXPECT_LT(starts.summary.engine_starts, schedule_coarse.summary.engine_starts);
  // The cost is the fuel plus start_fuel per start.
  EXPECT_NEAR(starts.solution.cost, starts.summary.fuel_kg + 1e-3 * starts.summary.engine_starts,
              1e-9);
}

TEST(ParallelHev, ThePreviousGearStateChargesEachShift) {
  pr::ParallelHevParams free_shifts;
  free_shifts.gearbox.choice = "dp";
  const dp::Boundary level_set = dp::Boundary::kLevelSet;  // the same method with and without
  const Solved without_state =
      SolveParallel("ece15", free_shifts, pr::GridSettings{51, 11}, &level_set);
  ASSERT_TRUE(without_state.solution.ok()) << without_state.solution.message;

  pr::ParallelHevParams stateful = free_shifts;
  stateful.gear_state = true;
  stateful.shift_penalty = 0.0;
  const Solved zero_penalty =
      SolveParallel("ece15", stateful, pr::GridSettings{51, 11}, &level_set);
  ASSERT_TRUE(zero_penalty.solution.ok()) << zero_penalty.solution.message;
  // With no penalty the previous gear changes nothing: the same optimum.
  EXPECT_NEAR(zero_penalty.solution.cost_to_go_initial, without_state.solution.cost_to_go_initial,
              1e-12);

  stateful.shift_penalty = 2e-3;
  const Solved penalized = SolveParallel("ece15", stateful, pr::GridSettings{51, 11});
  ASSERT_TRUE(penalized.solution.ok()) << penalized.solution.message;
  const auto shifts = [](const Solved& s) {
    return s.solution.trajectory.Column("gear_shift").sum();
  };
  EXPECT_LT(shifts(penalized), shifts(zero_penalty));
  // The cost is the fuel plus the penalty per shift.
  EXPECT_NEAR(penalized.solution.cost, penalized.summary.fuel_kg + 2e-3 * shifts(penalized), 1e-9);

  pr::ParallelHevParams wrong;
  wrong.gear_state = true;  // without the DP choosing the gear
  EXPECT_THROW(pr::ParallelHevProblem(wrong).Build(models::BuiltinCycle("ece15"), {}),
               dpem::base::ConfigError);
}

TEST(ParallelHev, DiscreteEngineAndGearStatesGiveTheResultsOfInterpolatedOnes) {
  // The engine flag and the previous gear are declared discrete: the solver indexes them instead
  // of interpolating. Their next values are labels, so the results are bitwise those of the same
  // grid with ordinary (interpolated) axes.
  pr::ParallelHevParams params;
  params.engine_state = true;
  params.gear_state = true;
  params.gearbox.choice = "dp";
  params.start_fuel = 1e-3;
  const dp::Problem discrete =
      pr::ParallelHevProblem(params).Build(models::BuiltinCycle("ece15"), {31, 7});
  ASSERT_TRUE(discrete.grid.axis(1).is_discrete());
  ASSERT_TRUE(discrete.grid.axis(2).is_discrete());
  dp::Problem interpolated = discrete;
  std::vector<dp::Axis> axes;
  for (int i = 0; i < discrete.grid.dims(); ++i) {
    const dp::Axis& a = discrete.grid.axis(i);
    axes.push_back(a.is_discrete() ? dp::Axis::Points({a.points().begin(), a.points().end()}) : a);
  }
  interpolated.grid = dp::StateGrid(axes, discrete.grid.names());
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
    dp::Options o;
    o.boundary = boundary;
    o.store_cost_to_go = true;
    const dp::Solution a = dp::Solve(discrete, o);
    const dp::Solution b = dp::Solve(interpolated, o);
    ASSERT_TRUE(a.ok()) << a.message;
    dp::testing::ExpectBitwise(a, b);
  }
}
