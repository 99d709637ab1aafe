// ParallelHevProblem::BuildStages: the model over given stage conditions (stochastic DP's driver
// states) is the model over a cycle, stage for stage, wherever both engage the same gear.
#include <gtest/gtest.h>

#include <cmath>

#include "dpem/base/parameter_set.hpp"
#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/problems/parallel_hev.hpp"

namespace dp = dpem::dp;
namespace models = dpem::models;
namespace pr = dpem::problems;

TEST(ParallelHevStages, MatchTheCycleStageByStageWhereTheGearAgrees) {
  const pr::ParallelHevProblem problem;
  const models::Cycle cycle = models::BuiltinCycle("nedc");
  const pr::GridSettings grids{51, 21};
  const dp::Problem on_cycle = problem.Build(cycle, grids);
  const models::Array speed = cycle.StageSpeed(), accel = cycle.StageAcceleration();
  const dp::Problem on_stages = problem.BuildStages(speed, accel, models::Array(), grids);
  ASSERT_EQ(on_stages.num_stages, on_cycle.num_stages);
  ASSERT_EQ(on_stages.Validate(), "");

  dp::StageEvaluator a(on_cycle), b(on_stages);
  int compared = 0, differing_gear = 0;
  for (int k = 0; k < on_cycle.num_stages; ++k) {
    // Exogenous columns: vehicle_speed, acceleration, wheel_speed, wheel_torque, gear.
    for (int c = 0; c < 4; ++c)
      ASSERT_DOUBLE_EQ(on_stages.exogenous(k, c), on_cycle.exogenous(k, c));
    if (on_stages.exogenous(k, 4) != on_cycle.exogenous(k, 4)) {
      ++differing_gear;
      continue;
    }
    for (double soc : {0.45, 0.55}) {
      const double x[] = {soc};
      const dp::StageEvaluation ea = a.EvaluateGrid(k, x);
      const dp::StageEvaluation& eb = b.EvaluateGrid(k, x);
      for (int64_t i = 0; i < ea.size; ++i) {
        ASSERT_EQ(ea.feasible[i], eb.feasible[i]) << "stage " << k << " input " << i;
        if (!ea.feasible[i]) continue;
        ASSERT_EQ(ea.cost[i], eb.cost[i]);
        ASSERT_EQ(ea.x_next[0][i], eb.x_next[0][i]);
      }
    }
    ++compared;
  }
  // The schedule's hysteresis keeps a cycle in a higher gear after a deceleration (and in a lower
  // one after an acceleration) than the memoryless rule engages: 160 of the NEDC's 1180 stages.
  EXPECT_GT(compared, 1000);
  EXPECT_LT(differing_gear, 200);
}

TEST(ParallelHevStages, GearsComeFromTheScheduleWithoutHysteresis) {
  const pr::ParallelHevProblem problem;
  // The same speed accelerating and decelerating: shifting up from rest reaches a gear no higher
  // than shifting down from the top.
  models::Array speed(2), accel(2);
  speed << 12.0, 12.0;
  accel << 0.5, -0.5;
  const dp::Problem p = problem.BuildStages(speed, accel, models::Array(), {11, 5});
  EXPECT_GE(p.exogenous(0, 4), 1.0);
  EXPECT_GE(p.exogenous(1, 4), p.exogenous(0, 4));
  // Standstill: neutral, no demand.
  models::Array rest = models::Array::Zero(1);
  const dp::Problem s = problem.BuildStages(rest, rest, models::Array(), {11, 5});
  EXPECT_EQ(s.exogenous(0, 4), 0.0);
  EXPECT_EQ(s.exogenous(0, 3), 0.0);
}

TEST(ParallelHevStages, BadArraysAndTheCycleGearChoiceAreConfigErrors) {
  pr::ParallelHevProblem problem;
  models::Array two = models::Array::Ones(2), three = models::Array::Ones(3);
  EXPECT_THROW(problem.BuildStages(two, three, models::Array(), {}), dpem::base::ConfigError);
  EXPECT_THROW(problem.BuildStages(-two, two, models::Array(), {}), dpem::base::ConfigError);
  problem.params().gearbox.choice = "cycle";
  EXPECT_THROW(problem.BuildStages(two, two, models::Array(), {}), dpem::base::ConfigError);
}
