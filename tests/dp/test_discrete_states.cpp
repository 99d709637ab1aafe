// Discrete state axes (Axis::Discrete): the solver indexes the cost-to-go along them. The optimum
// of a problem with a mode state is checked against brute-force enumeration of all input
// sequences, and a model that sends the mode off its labels loses exactly those pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "dpem/dp.hpp"

namespace dp = dpem::dp;

namespace {

constexpr int kStages = 6;
constexpr double kSwitch = 0.7;  // the cost of a mode change

// x0 in {0, .., 6} moves by u0 in {-1, 0, 1} (lands on nodes exactly); the mode x1 in {0, 1, 2}
// becomes u1. The stage cost depends on the stage, the position, the mode and the move; a mode
// change costs kSwitch. Mode 2 cannot move down. With `stray`, mode 0 chosen at x0 = 1 sends the
// mode to 0.5, off its labels.
double StageCost(int k, double x0, double mode, double u0, double u1) {
  const double target = 1.0 + (k % 3);
  return (x0 - target) * (x0 - target) * (0.5 + 0.25 * u1) + std::abs(u0) * (1.0 + 0.5 * mode) +
         (u1 != mode ? kSwitch : 0.0);
}

dp::Problem ModeProblem(bool stray, bool uniform_position) {
  dp::Problem p;
  p.model = dp::MakeModel(2, 2, [stray](const dp::Stage& s, dp::SetView& v) {
    for (int64_t i = 0; i < v.size(); ++i) {
      const double x0 = v.x(0)(i), mode = v.x(1)(i), u0 = v.u(0)(i), u1 = v.u(1)(i);
      v.x_next(0)(i) = x0 + u0;
      v.x_next(1)(i) = stray && u1 == 0.0 && x0 == 1.0 ? 0.5 : u1;
      v.cost()(i) = StageCost(s.k, x0, mode, u0, u1);
      if (u1 == 2.0 && u0 < 0.0) v.feasible()(i) = 0;
    }
  });
  p.grid = dp::StateGrid(
      {uniform_position ? dp::Axis::Uniform(0.0, 6.0, 7) : dp::Axis::Points({0, 1, 2, 3, 4, 5, 6}),
       dp::Axis::Discrete({0.0, 1.0, 2.0})},
      {"position", "mode"});
  p.inputs = dp::InputGrid({dp::Input::Discrete("move", {-1.0, 0.0, 1.0}),
                            dp::Input::Discrete("next_mode", {0.0, 1.0, 2.0})});
  p.num_stages = kStages;
  p.final_lower = Eigen::Vector2d(3.0, -INFINITY);
  p.final_upper = Eigen::Vector2d(3.0, INFINITY);
  p.initial_state = Eigen::Vector2d(0.0, 1.0);
  return p;
}

// The least cost over all 9^6 input sequences from (0, mode 1) that end at position 3.
double BruteForce(bool stray) {
  double best = std::numeric_limits<double>::infinity();
  std::function<void(int, double, double, double)> visit = [&](int k, double x0, double mode,
                                                               double cost) {
    if (k == kStages) {
      if (x0 == 3.0) best = std::min(best, cost);
      return;
    }
    for (double u0 : {-1.0, 0.0, 1.0}) {
      for (double u1 : {0.0, 1.0, 2.0}) {
        if (u1 == 2.0 && u0 < 0.0) continue;
        if (stray && u1 == 0.0 && x0 == 1.0) continue;  // off the labels: infeasible
        const double next = x0 + u0;
        if (next < 0.0 || next > 6.0) continue;
        visit(k + 1, next, u1, cost + StageCost(k, x0, mode, u0, u1));
      }
    }
  };
  visit(0, 0.0, 1.0, 0.0);
  return best;
}

}  // namespace

TEST(DiscreteStates, TheOptimumMatchesBruteForce) {
  // The stray pairs are part of the free optimum, so losing them shows.
  EXPECT_GT(BruteForce(true), BruteForce(false) + 1e-3);
  for (bool stray : {false, true}) {
    const double reference = BruteForce(stray);
    ASSERT_TRUE(std::isfinite(reference));
    for (bool uniform : {true, false}) {
      for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
        for (bool fast : {true, false}) {
          dp::Options o;
          o.boundary = boundary;
          o.fast_paths = fast;
          const dp::Solution s = dp::Solve(ModeProblem(stray, uniform), o);
          SCOPED_TRACE(std::string(stray ? "stray " : "") + (uniform ? "uniform " : "") +
                       dp::ToString(boundary) + (fast ? " fast" : " general"));
          ASSERT_TRUE(s.ok()) << s.message;
          EXPECT_NEAR(s.cost, reference, 1e-12);
          EXPECT_NEAR(s.cost_to_go_initial, reference, 1e-12);
          // The mode stays on its labels all along.
          for (Eigen::Index k = 0; k < s.trajectory.states.rows(); ++k) {
            const double mode = s.trajectory.states(k, 1);
            EXPECT_TRUE(mode == 0.0 || mode == 1.0 || mode == 2.0) << "stage " << k;
          }
        }
      }
    }
  }
}

TEST(DiscreteStates, AnInitialStateOffTheLabelsIsRefused) {
  dp::Problem p = ModeProblem(false, true);
  p.initial_state(1) = 0.5;
  const std::string message = p.Validate();
  EXPECT_NE(message.find("initial_state"), std::string::npos) << message;
  EXPECT_NE(message.find("mode"), std::string::npos) << message;
}

TEST(DiscreteStates, TheAxisKeepsItsLabels) {
  const dp::Axis a = dp::Axis::Discrete({0.0, 1.0, 5.0});
  EXPECT_TRUE(a.is_discrete());
  EXPECT_FALSE(dp::Axis::Points({0.0, 1.0, 5.0}).is_discrete());
  EXPECT_EQ(a.size(), 3);
  EXPECT_THROW(dp::Axis::Discrete({1.0, 0.0}), std::invalid_argument);
}
