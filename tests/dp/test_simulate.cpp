// The forward simulator: any controller, the same feasibility rules, and the DP policy.
#include <gtest/gtest.h>

#include <cmath>

#include "dp/constant_input.hpp"
#include "dpem/dp.hpp"

namespace dp = dpem::dp;
using dp::testing::ConstantInput;

namespace {

// x_k+1 = x + h u (a tank level), cost u^2 + w_k x; signals: the flow h u.
dp::Problem Tank(double x0 = 0.5) {
  dp::Problem p;
  p.model = dp::MakeModel(1, 1,
                          [](const dp::Stage& s, dp::SetView& v) {
                            v.x_next(0) = v.x(0) + s.h * v.u(0);
                            v.cost() = v.u(0).square() + s.w[0] * v.x(0);
                            if (v.wants_signals()) v.signal(0) = s.h * v.u(0);
                          },
                          {"flow"});
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 101)}, {"level"});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(-0.2, 0.2, 41))});
  p.num_stages = 10;
  p.h = 1.0;
  p.exogenous = dp::ExogenousTable::Constant(10, 1, 0.1);
  p.initial_state = Eigen::VectorXd::Constant(1, x0);
  return p;
}

}  // namespace

TEST(Simulate, ConstantInputByHand) {
  dp::Problem p = Tank(0.5);
  ConstantInput c(-0.02);
  const dp::SimulationResult r = dp::Simulate(p, c);
  ASSERT_EQ(r.status, dp::Status::kOptimal) << r.message;
  // x_k = 0.5 - 0.02 k; cost = sum_k (0.0004 + 0.1 x_k) = 10 * 0.0004 + 0.1 * (5 - 0.02 * 45).
  EXPECT_NEAR(r.cost, 0.004 + 0.1 * (5.0 - 0.9), 1e-12);
  EXPECT_NEAR(r.trajectory.states(10, 0), 0.3, 1e-12);
  EXPECT_NEAR(r.trajectory.Column("flow").sum(), -0.2, 1e-12);
  EXPECT_TRUE(r.final_state_in_box);
}

TEST(Simulate, LeavingTheGridIsInfeasibleAtThatStage) {
  dp::Problem p = Tank(0.05);
  ConstantInput c(-0.02);  // 0.05, 0.03, 0.01, then -0.01 at stage 3
  const dp::SimulationResult r = dp::Simulate(p, c);
  EXPECT_EQ(r.status, dp::Status::kInfeasible);
  EXPECT_EQ(r.failed_stage, 2);
  EXPECT_NE(r.message.find("constant"), std::string::npos) << r.message;
}

TEST(Simulate, FinalBoxIsReportedNotEnforced) {
  dp::Problem p = Tank(0.5);
  p.final_lower = Eigen::VectorXd::Constant(1, 0.45);
  ConstantInput c(-0.02);
  const dp::SimulationResult r = dp::Simulate(p, c);
  EXPECT_EQ(r.status, dp::Status::kOptimal);
  EXPECT_FALSE(r.final_state_in_box);
}

TEST(Simulate, OptimalControllerFromAnotherStartIsNoWorseThanConstantInputs) {
  dp::Problem p = Tank(0.5);
  const dp::Solution s = dp::Solve(p);
  ASSERT_TRUE(s.ok()) << s.message;
  p.initial_state(0) = 0.731;  // off the grid
  auto optimal = dp::MakeOptimalController(p, s);
  const dp::SimulationResult best = dp::Simulate(p, *optimal);
  ASSERT_EQ(best.status, dp::Status::kOptimal) << best.message;
  for (double u = -0.2; u <= 0.2001; u += 0.01) {
    ConstantInput c(u);
    const dp::SimulationResult r = dp::Simulate(p, c);
    if (r.status == dp::Status::kOptimal) {
      EXPECT_LE(best.cost, r.cost + 1e-9) << u;
    }
  }
}

TEST(Simulate, InterpolatedPolicyMixesTheInputsOfNeighbouringNodes) {
  // One stage, cost (u - x)^2 / 2 with u on a fine grid: at the nodes the optimal input is the
  // node value, so between nodes the interpolated input is the state itself.
  dp::Problem p;
  p.model = dp::MakeModel(1, 1, [](const dp::Stage&, dp::SetView& v) {
    v.x_next(0) = v.x(0);
    v.cost() = 0.5 * (v.u(0) - v.x(0)).square();
  });
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 11)});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(0.0, 1.0, 101))});
  p.num_stages = 1;
  p.initial_state = Eigen::VectorXd::Constant(1, 0.234);
  dp::Options policy;
  policy.forward = dp::ForwardMode::kInterpolatePolicy;
  const dp::Solution s = dp::Solve(p, policy);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.trajectory.inputs(0, 0), 0.234, 1e-12);  // 0.66 * 0.2 + 0.34 * 0.3

  dp::Options nearest = policy;
  nearest.interpolation = dp::Interpolation::kNearest;
  const dp::Solution n = dp::Solve(p, nearest);
  EXPECT_NEAR(n.trajectory.inputs(0, 0), 0.2, 1e-12);
}

TEST(Simulate, TerminalCostTableIsInterpolated) {
  // No stage cost, G(x) = table; one stage of x + u from 0.25: the best is the table's minimum.
  dp::Problem p;
  p.model = dp::MakeModel(1, 1, [](const dp::Stage&, dp::SetView& v) {
    v.x_next(0) = v.x(0) + v.u(0);
    v.cost().setZero();
  });
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 5)});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(-0.25, 0.25, 3))});
  p.num_stages = 1;
  p.terminal_cost_table = Eigen::VectorXd(5);
  p.terminal_cost_table << 4.0, 3.0, 1.0, 2.0, 5.0;
  p.initial_state = Eigen::VectorXd::Constant(1, 0.375);  // between nodes 0.25 and 0.5
  dp::Options policy;
  policy.forward = dp::ForwardMode::kInterpolatePolicy;
  const dp::Solution s = dp::Solve(p, policy);
  ASSERT_TRUE(s.ok()) << s.message;
  // The nodes 0.25 and 0.5 both reach the table's minimum at 0.5 (u = +0.25 and u = 0), so
  // J_0(0.375) = 1. The forward run interpolates their inputs to u = 0.125 and lands on 0.5 too,
  // while re-optimizing over the input grid from 0.375 can only reach 0.125, 0.375 or 0.625:
  // G = 3.5, 2.0 (0.375 is halfway between 3 and 1) or 1.5 (halfway between 1 and 2).
  EXPECT_DOUBLE_EQ(s.cost_to_go_initial, 1.0);
  EXPECT_DOUBLE_EQ(s.cost, 1.0);
  dp::Options reoptimize;
  reoptimize.forward = dp::ForwardMode::kReoptimize;
  const dp::Solution r = dp::Solve(p, reoptimize);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_DOUBLE_EQ(r.cost, 1.5);
}
