// The level set converges: on a two-state problem whose optimum follows from convexity, the cost
// error of the default solve falls monotonically as the grids are refined from 21^2 to 201^2
// nodes, and the forward run meets the final box on every grid.
//
// Why the grids of states and inputs are refined together: with a fixed input grid and an active
// final box, which sums of grid inputs land in the box jumps with the state, so the DP's value
// function is discontinuous and refining the states alone converges to the fixed-input problem,
// not to the continuous optimum. Its error then moves in quanta of one "input swap" (0.6 -> 0.72
// at one stage, 0.6 -> 0.48 at another) depending on where the path crosses those jumps: on this
// problem with 11 x 11 fixed inputs it was 0, 1.6e-3, 0, 0, 1.6e-3, 0, 2.4e-3 from 21^2 to 201^2,
// the plain method and the level set alike. Refining both (one input step moving a state by about
// a cell, as the book's grid selection asks) makes both errors fall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dpem/dp.hpp"

namespace dp = dpem::dp;

namespace {

// Two separable storages with time-varying demands:
//   x_i,k+1 = x_i,k + h (u_i,k - d_i,k) / Q_i,  g = u_1^2 + u_2^2,  x_N in [lo, lo + w]^2.
// Each state's final value fixes the sum of its inputs, and u^2 is convex and the same at every
// stage, so (Jensen) the optimum holds each input constant: u_i = (sum_k d_i,k + Q_i (x_i,N -
// x_i,0) / h) / N. The cost N (u_1^2 + u_2^2) grows with both final states, so the box's lower
// corner is optimal. The box is chosen so that the constant inputs are 0.87 and 0.725, that is
// a = 29/40 of each input's range. On the grid of m inputs (steps range / (m - 1), m - 1 = 2, 4,
// 8, 12, 20) the optimum then lies a fraction frac(a (m - 1)) = 0.45, 0.9, 0.8, 0.7, 0.5 into a
// cell, never on a node, while N a (m - 1) is an integer: the grid inputs can sum to the optimal
// total exactly, by mixing the two inputs around u_i. That mixing costs the least any grid
// sequence can, N lambda (1 - lambda) du^2 per input (lambda that fraction): the optimum of the
// grid-input problem, a floor that falls with every level (relative 1.18e-1, 1.07e-2, 4.8e-3,
// 2.8e-3, 1.2e-3). The demands curve the path so that it does not run along grid nodes.
struct SeparableStorages {
  static constexpr int kStages = 20;
  static constexpr double kQ1 = 10.0, kQ2 = 8.0;
  static constexpr double kU1 = 0.87, kU2 = 0.725;  // the optimal inputs
  static constexpr double kWidth = 0.05;
  const Eigen::Vector2d x0{0.1, 0.1};

  static double Demand1(int k) { return 0.5 + 0.3 * std::sin(2.0 * M_PI * (k + 0.5) / kStages); }
  static double Demand2(int k) { return 0.4 + 0.3 * std::cos(2.0 * M_PI * (k + 0.5) / kStages); }

  Eigen::Vector2d Lower() const {
    double d1 = 0.0, d2 = 0.0;
    for (int k = 0; k < kStages; ++k) {
      d1 += Demand1(k);
      d2 += Demand2(k);
    }
    return {x0(0) + (kStages * kU1 - d1) / kQ1, x0(1) + (kStages * kU2 - d2) / kQ2};
  }
  static double OptimalCost() { return kStages * (kU1 * kU1 + kU2 * kU2); }
  // The least cost of any sequence of grid inputs (see above), for m inputs per state.
  static double GridOptimalCost(int m) {
    double cost = 0.0;
    for (auto [u, range] : {std::pair{kU1, 1.2}, std::pair{kU2, 1.0}}) {
      const double du = range / (m - 1);
      const double lambda = u / du - std::floor(u / du);
      cost += kStages * (u * u + lambda * (1.0 - lambda) * du * du);
    }
    return cost;
  }

  // points^2 nodes and m^2 inputs, m - 1 = (points - 1) / 10: one input step moves x1 by 1.2
  // cells and x2 by 1.25.
  dp::Problem Make(int points) const {
    const int m = (points - 1) / 10 + 1;
    dp::Problem p;
    p.model = dp::MakeModel(2, 2, [](const dp::Stage& s, dp::SetView& v) {
      v.x_next(0) = v.x(0) + s.h * (v.u(0) - s.w[0]) / kQ1;
      v.x_next(1) = v.x(1) + s.h * (v.u(1) - s.w[1]) / kQ2;
      v.cost() = v.u(0).square() + v.u(1).square();
    });
    p.grid = dp::StateGrid(
        {dp::Axis::Uniform(0.0, 1.0, points), dp::Axis::Uniform(0.0, 1.0, points)}, {"x1", "x2"});
    p.inputs = dp::InputGrid({dp::Input::Continuous("u1", dp::Axis::Uniform(0.0, 1.2, m)),
                              dp::Input::Continuous("u2", dp::Axis::Uniform(0.0, 1.0, m))});
    p.num_stages = kStages;
    p.exogenous = dp::ExogenousTable(kStages, 2);
    for (int k = 0; k < kStages; ++k) {
      p.exogenous(k, 0) = Demand1(k);
      p.exogenous(k, 1) = Demand2(k);
    }
    p.final_lower = Lower();
    p.final_upper = Lower() + Eigen::Vector2d(kWidth, kWidth);
    p.initial_state = x0;
    return p;
  }
};

}  // namespace

TEST(LevelSetConvergence, TheHandDerivedOptimumIsConsistent) {
  const SeparableStorages t;
  // The optimal inputs lie off every grid's nodes, and N of them sum to a whole number of steps.
  for (int points : {21, 41, 81, 121, 201}) {
    const int cells = (points - 1) / 10;
    for (double steps :
         {SeparableStorages::kU1 / (1.2 / cells), SeparableStorages::kU2 / (1.0 / cells)}) {
      EXPECT_GT(std::abs(steps - std::round(steps)), 0.05) << points;
      const double total = SeparableStorages::kStages * steps;
      EXPECT_NEAR(total, std::round(total), 1e-9) << points;
    }
  }
  Eigen::Vector2d x = t.x0;
  for (int k = 0; k < SeparableStorages::kStages; ++k) {
    x(0) += (SeparableStorages::kU1 - SeparableStorages::Demand1(k)) / SeparableStorages::kQ1;
    x(1) += (SeparableStorages::kU2 - SeparableStorages::Demand2(k)) / SeparableStorages::kQ2;
    EXPECT_GT(x.minCoeff(), 0.0);
    EXPECT_LT(x.maxCoeff(), 1.0);
  }
  EXPECT_NEAR(x(0), t.Lower()(0), 1e-12);
  EXPECT_NEAR(x(1), t.Lower()(1), 1e-12);
}

TEST(LevelSetConvergence, TheErrorFallsWithTheGridAndTheBoxIsMet) {
  const SeparableStorages t;
  const double exact = SeparableStorages::OptimalCost();
  dp::Options o;  // the defaults, but for the boundary method
  o.boundary = dp::Boundary::kLevelSet;
  double previous = INFINITY;
  for (int points : {21, 41, 81, 121, 201}) {
#if defined(__SANITIZE_ADDRESS__)
    if (points > 121) {
      std::printf("level set, %d^2 nodes: skipped under the sanitizers (minutes there)\n", points);
      continue;
    }
#endif
    SCOPED_TRACE(points);
    const dp::Problem p = t.Make(points);
    const dp::Solution s = dp::Solve(p, o);
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_TRUE(s.final_state_in_box) << s.final_state.transpose();
    const double error = (s.cost - exact) / exact;
    const int m = p.inputs.input(0).values.size();
    const double floor = (SeparableStorages::GridOptimalCost(m) - exact) / exact;
    std::printf(
        "level set, %3d^2 nodes x %2d^2 inputs: cost %.8f, relative error %.3e (the grid "
        "inputs' optimum: %.3e)\n",
        points, m, s.cost, error, floor);
    // No sequence of grid inputs beats the grid-input optimum.
    EXPECT_GE(error, floor - 1e-12);
    EXPECT_LT(error, previous);
    previous = error;
  }
}
