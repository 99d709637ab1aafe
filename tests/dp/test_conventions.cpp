// The conventions of other DP tools, as options, against hand-computed and enumerated optima:
// maximize, per-stage input bounds, the final box checked on the grid nodes (DPM's way) for the
// cost-to-go and the level set; and the status of a run that ends outside the final box.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dp/constant_input.hpp"
#include "dpem/dp.hpp"

namespace dp = dpem::dp;
using dp::testing::ConstantInput;

namespace {

// A harvest: stock x, x_k+1 = x_k - u_k, reward p_k sqrt(u_k), x_0 = 1, x_N in [0, 0.2], with
// the stock and the harvest on the same 0.1 steps so that every path runs on grid nodes.
constexpr int kHarvestStages = 4;
double Price(int k) { return 1.0 + 0.25 * k; }

dp::Problem Harvest(bool reward_as_negative_cost) {
  dp::Problem p;
  const double sign = reward_as_negative_cost ? -1.0 : 1.0;
  p.model = dp::MakeModel(1, 1, [sign](const dp::Stage& s, dp::SetView& v) {
    v.x_next(0) = v.x(0) - v.u(0);
    v.cost() = sign * Price(s.k) * v.u(0).sqrt();
  });
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 11)}, {"stock"});
  p.inputs = dp::InputGrid({dp::Input::Continuous("harvest", dp::Axis::Uniform(0.0, 0.5, 6))});
  p.num_stages = kHarvestStages;
  p.final_lower = Eigen::VectorXd::Constant(1, 0.0);
  p.final_upper = Eigen::VectorXd::Constant(1, 0.2);
  p.initial_state = Eigen::VectorXd::Constant(1, 1.0);
  return p;
}

// The best total reward over all 6^4 harvest sequences that keep the stock in [0, 1] and end in
// the box.
double EnumeratedHarvest() {
  double best = -INFINITY;
  for (int code = 0; code < 6 * 6 * 6 * 6; ++code) {
    double x = 1.0, reward = 0.0;
    int c = code;
    for (int k = 0; k < kHarvestStages; ++k, c /= 6) {
      const double u = 0.1 * (c % 6);
      x -= u;
      reward += Price(k) * std::sqrt(u);
    }
    if (x >= -1e-9 && x <= 0.2 + 1e-9) best = std::max(best, reward);
  }
  return best;
}

// x_k+1 = x_k + u_k, g = u_k^2, x_0 = 0, x_N = 1, on steps of 1/6.
dp::Problem Transfer() {
  dp::Problem p;
  p.model = dp::MakeModel(1, 1, [](const dp::Stage&, dp::SetView& v) {
    v.x_next(0) = v.x(0) + v.u(0);
    v.cost() = v.u(0).square();
  });
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 7)}, {"x"});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(0.0, 1.0, 7))});
  p.num_stages = 4;
  p.final_lower = Eigen::VectorXd::Constant(1, 1.0);
  p.final_upper = Eigen::VectorXd::Constant(1, 1.0);
  p.initial_state = Eigen::VectorXd::Constant(1, 0.0);
  return p;
}

// One stage from the node x_0 = 0.5 of the grid {0, 0.5, 1}, u in {-0.1, 0, 0.1}, g = (u - 0.1)^2,
// x_N in [0.4, upper]: the free optimum u = 0.1 ends at 0.6, between the inside node 0.5 and the
// outside node 1.
dp::Problem Step(double upper) {
  dp::Problem p;
  p.model = dp::MakeModel(1, 1, [](const dp::Stage&, dp::SetView& v) {
    v.x_next(0) = v.x(0) + v.u(0);
    v.cost() = (v.u(0) - 0.1).square();
  });
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 3)}, {"x"});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(-0.1, 0.1, 3))});
  p.num_stages = 1;
  p.final_lower = Eigen::VectorXd::Constant(1, 0.4);
  p.final_upper = Eigen::VectorXd::Constant(1, upper);
  p.initial_state = Eigen::VectorXd::Constant(1, 0.5);
  return p;
}

}  // namespace

TEST(Maximize, FindsTheEnumeratedBestHarvest) {
  const double best = EnumeratedHarvest();
  for (dp::Implementation impl : {dp::Implementation::kSet, dp::Implementation::kScalar}) {
    dp::Options o;
    o.maximize = true;
    o.implementation = impl;
    const dp::Solution s = dp::Solve(Harvest(false), o);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_NEAR(s.cost, best, 1e-12);
    EXPECT_NEAR(s.cost_to_go_initial, best, 1e-12);
    EXPECT_GT(s.cost, 0.0);  // a reward, reported as one
  }
}

TEST(Maximize, IsMinimizingTheNegatedRewardBitForBit) {
  for (dp::ForwardMode forward :
       {dp::ForwardMode::kReoptimize, dp::ForwardMode::kInterpolatePolicy}) {
    dp::Options max;
    max.maximize = true;
    max.forward = forward;
    dp::Options min;
    min.forward = forward;
    const dp::Solution a = dp::Solve(Harvest(false), max);
    const dp::Solution b = dp::Solve(Harvest(true), min);
    ASSERT_TRUE(a.ok() && b.ok()) << a.message << " / " << b.message;
    EXPECT_EQ(a.cost, -b.cost);
    EXPECT_EQ(a.trajectory.inputs, b.trajectory.inputs);
    EXPECT_EQ(a.trajectory.stage_cost, -b.trajectory.stage_cost);
  }
}

TEST(InputBounds, ShiftTheTransferToTheOtherStages) {
  // Unbounded, the transfer spreads evenly (cost 4 (1/4)^2 would need steps of 1/4; on steps of
  // 1/6 the best is 1/6, 1/6, 1/3, 1/3 in some order: 2/36 + 8/36 = 10/36). With u_1 = 0 forced,
  // three stages carry 1 in steps of 1/6: 1/3 each, cost 3/9.
  dp::Problem p = Transfer();
  EXPECT_NEAR(dp::Solve(p).cost, 10.0 / 36.0, 1e-12);
  p.input_lower = Eigen::MatrixXd::Constant(4, 1, -INFINITY);
  p.input_upper = Eigen::MatrixXd::Constant(4, 1, INFINITY);
  p.input_upper(1, 0) = 0.0;
  for (dp::Implementation impl : {dp::Implementation::kSet, dp::Implementation::kScalar}) {
    dp::Options o;
    o.implementation = impl;
    const dp::Solution s = dp::Solve(p, o);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_NEAR(s.cost, 3.0 / 9.0, 1e-12);
    EXPECT_EQ(s.trajectory.inputs(1, 0), 0.0);
  }
  // Every controller is held to them: a constant 1/4 breaks the bound at stage 1.
  ConstantInput quarter(0.25);
  const dp::SimulationResult r = dp::Simulate(p, quarter);
  EXPECT_EQ(r.status, dp::Status::kInfeasible);
  EXPECT_EQ(r.failed_stage, 1);
}

TEST(InputBounds, AreValidatedByName) {
  dp::Problem p = Transfer();
  p.input_upper = Eigen::MatrixXd::Constant(3, 1, 1.0);
  EXPECT_NE(dp::Solve(p).message.find("Problem.input_upper"), std::string::npos);
  p.input_upper = Eigen::MatrixXd::Constant(4, 1, 0.0);
  p.input_lower = Eigen::MatrixXd::Constant(4, 1, 0.5);
  EXPECT_NE(dp::Solve(p).message.find("Problem.input_lower"), std::string::npos);
}

TEST(FinalConstraintOnNodes, TheContinuousBoxTakesTheFreeOptimum) {
  const dp::Solution s = dp::Solve(Step(0.6));
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_NEAR(s.final_state(0), 0.6, 1e-12);
  EXPECT_NEAR(s.cost, 0.0, 1e-15);
}

TEST(FinalConstraintOnNodes, InfiniteNodesOutsideTheBoxMakeTheCellBetweenThemInfeasible) {
  // J_N on the nodes is (inf, 0, inf): 0.6 interpolates to inf, so u = 0 (cost 0.01) wins.
  dp::Options o;
  o.final_constraint = dp::FinalConstraint::kNodes;
  o.exact_final_stages = 0;
  const dp::Solution s = dp::Solve(Step(0.6), o);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_NEAR(s.final_state(0), 0.5, 1e-12);
  EXPECT_NEAR(s.cost, 0.01, 1e-15);
  EXPECT_NEAR(s.cost_to_go_initial, 0.01, 1e-15);
}

TEST(FinalConstraintOnNodes, APenaltyMixesIntoTheCellAsInDpm) {
  // With MyInf = 0.01 the node 1 carries 0.01, and 0.6 interpolates to 0.2 * 0.01 = 0.002 < 0.01.
  dp::Options o;
  o.final_constraint = dp::FinalConstraint::kNodes;
  o.infeasible_cost = 0.01;
  o.exact_final_stages = 0;
  const dp::Solution s = dp::Solve(Step(0.6), o);
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_NEAR(s.final_state(0), 0.6, 1e-12);
  EXPECT_NEAR(s.cost_to_go_initial, 0.002, 1e-15);
}

TEST(FinalConstraintOnNodes, TheLevelSetOnNodesInterpolatesTheDistance) {
  // Box [0.45, 0.6]: V_N on the nodes is (0.45, -0.05, 0.4) (span 1), so V(0.6) = 0.8 (-0.05) +
  // 0.2 (0.4) = 0.04 > 0: the node level set takes u = 0, the exact one u = 0.1.
  dp::Problem p = Step(0.6);
  p.final_lower(0) = 0.45;
  dp::Options exact;
  exact.boundary = dp::Boundary::kLevelSet;
  dp::Options nodes = exact;
  nodes.final_constraint = dp::FinalConstraint::kNodes;
  nodes.exact_final_stages = 0;
  const dp::Solution a = dp::Solve(p, exact);
  const dp::Solution b = dp::Solve(p, nodes);
  ASSERT_TRUE(a.ok() && b.ok()) << a.message << " / " << b.message;
  EXPECT_NEAR(a.final_state(0), 0.6, 1e-12);
  EXPECT_NEAR(b.final_state(0), 0.5, 1e-12);
  EXPECT_NEAR(b.cost, 0.01, 1e-15);
}

TEST(FinalConstraintOnNodes, TheBoundaryLineRefusesIt) {
  dp::Options o;
  o.final_constraint = dp::FinalConstraint::kNodes;
  o.boundary = dp::Boundary::kLine;
  const dp::Solution s = dp::Solve(Step(0.6), o);
  EXPECT_EQ(s.status, dp::Status::kInvalidInput);
  EXPECT_NE(s.message.find("Options.final_constraint"), std::string::npos) << s.message;
}

TEST(FinalConstraintViolated, IsAStatusOfItsOwnAndNeverOptimal) {
  // Box [0.4, 0.55] and the penalty 0.01 on the outside node: the node convention prefers u = 0.1
  // (0.002 against 0.01), which ends at 0.6, 0.05 above the box.
  dp::Options o;
  o.final_constraint = dp::FinalConstraint::kNodes;
  o.infeasible_cost = 0.01;
  o.exact_final_stages = 0;
  const dp::Solution s = dp::Solve(Step(0.55), o);
  EXPECT_EQ(s.status, dp::Status::kFinalConstraintViolated);
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(s.final_state_in_box);
  EXPECT_TRUE(dp::HasTrajectory(s.status));
  EXPECT_NEAR(s.final_state(0), 0.6, 1e-12);
  EXPECT_NE(s.message.find("0.05"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("above [0.4, 0.55]"), std::string::npos) << s.message;
  EXPECT_STREQ(dp::ToString(s.status), "final_constraint_violated");
  // The exact last stage (the default) lands in the box instead.
  o.exact_final_stages = 2;
  const dp::Solution exact = dp::Solve(Step(0.55), o);
  ASSERT_TRUE(exact.ok()) << exact.message;
  EXPECT_NEAR(exact.final_state(0), 0.5, 1e-12);
}

TEST(Defaults, ReoptimizeAndTheExactLastStages) {
  const dp::Options o;
  EXPECT_EQ(o.forward, dp::ForwardMode::kReoptimize);
  EXPECT_EQ(o.exact_final_stages, 2);
  EXPECT_EQ(o.final_constraint, dp::FinalConstraint::kContinuous);
  EXPECT_FALSE(o.maximize);
}
