#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dpem/dp/axis.hpp"
#include "dpem/dp/input_grid.hpp"
#include "dpem/dp/state_grid.hpp"

namespace dp = dpem::dp;

TEST(Axis, UniformPointsAndStep) {
  const dp::Axis a = dp::Axis::Uniform(0.4, 0.6, 5);
  ASSERT_EQ(a.size(), 5);
  EXPECT_TRUE(a.is_uniform());
  EXPECT_DOUBLE_EQ(a.step(), 0.05);
  EXPECT_DOUBLE_EQ(a[2], 0.5);
  EXPECT_EQ(a.hi(), 0.6);  // the end point is exact, not lo + 4 * step
}

TEST(Axis, RejectsBadDefinitions) {
  EXPECT_THROW(dp::Axis::Uniform(0.0, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(dp::Axis::Uniform(1.0, 0.0, 3), std::invalid_argument);
  EXPECT_THROW(dp::Axis::Uniform(0.0, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(dp::Axis::Uniform(0.0, NAN, 3), std::invalid_argument);
  EXPECT_THROW(dp::Axis::Points({}), std::invalid_argument);
  EXPECT_THROW(dp::Axis::Points({0.0, 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(dp::Axis::Points({0.0, INFINITY}), std::invalid_argument);
  try {
    dp::Axis::Points({0.0, 2.0, 1.0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos);
  }
}

TEST(Axis, LocateUniformAndArbitraryAgree) {
  const dp::Axis u = dp::Axis::Uniform(0.0, 4.0, 5);
  const dp::Axis p = dp::Axis::Points({0.0, 1.0, 2.0, 3.0, 4.0});
  for (double x : {0.0, 0.25, 1.0, 2.5, 3.75, 4.0}) {
    int cu, cp;
    double tu, tp;
    ASSERT_TRUE(u.Locate(x, &cu, &tu));
    ASSERT_TRUE(p.Locate(x, &cp, &tp));
    EXPECT_EQ(cu, cp) << x;
    EXPECT_DOUBLE_EQ(tu, tp) << x;
    EXPECT_DOUBLE_EQ(cu + tu, x);  // unit spacing: cell + fraction is the coordinate
  }
}

TEST(Axis, LocateNonUniform) {
  const dp::Axis a = dp::Axis::Points({0.0, 1.0, 3.0, 7.0});
  int cell;
  double t;
  ASSERT_TRUE(a.Locate(5.0, &cell, &t));
  EXPECT_EQ(cell, 2);
  EXPECT_DOUBLE_EQ(t, 0.5);  // (5 - 3) / (7 - 3)
  EXPECT_FALSE(a.Locate(7.5, &cell, &t));
  EXPECT_FALSE(a.Locate(-0.1, &cell, &t));
  EXPECT_FALSE(a.Locate(NAN, &cell, &t));
}

TEST(Axis, EdgeToleranceSnapsRoundingOntoNodes) {
  const dp::Axis a = dp::Axis::Uniform(0.0, 1.0, 11);
  int cell;
  double t;
  ASSERT_TRUE(a.Locate(1.0 + 1e-12, &cell, &t));  // rounding just above the end
  EXPECT_EQ(cell, 9);
  EXPECT_EQ(t, 1.0);
  ASSERT_TRUE(a.Locate(0.3 + 1e-14, &cell, &t));
  EXPECT_EQ(t, 0.0);  // on node 3, not a hair above it
  EXPECT_EQ(cell, 3);
  EXPECT_FALSE(a.Locate(1.0 + 1e-6, &cell, &t));
}

TEST(Axis, NearestAndSinglePoint) {
  const dp::Axis a = dp::Axis::Uniform(0.0, 1.0, 3);
  EXPECT_EQ(a.Nearest(0.2), 0);
  EXPECT_EQ(a.Nearest(0.25), 0);  // a tie goes to the lower node
  EXPECT_EQ(a.Nearest(0.26), 1);
  EXPECT_EQ(a.Nearest(1.0), 2);
  EXPECT_EQ(a.Nearest(1.1), -1);
  const dp::Axis c = dp::Axis::Constant(3.0);
  EXPECT_EQ(c.Nearest(3.0), 0);
  EXPECT_EQ(c.Nearest(3.1), -1);
}

TEST(StateGrid, NodeNumberingFirstStateFastest) {
  const dp::StateGrid g({dp::Axis::Uniform(0, 1, 2), dp::Axis::Uniform(10, 12, 3)}, {"a", "b"});
  EXPECT_EQ(g.num_nodes(), 6);
  EXPECT_EQ(g.stride(0), 1);
  EXPECT_EQ(g.stride(1), 2);
  double x[2];
  g.NodeValues(5, x);  // index (1, 2)
  EXPECT_EQ(x[0], 1.0);
  EXPECT_EQ(x[1], 12.0);
  EXPECT_THROW(dp::StateGrid({dp::Axis::Uniform(0, 1, 2)}, {"a", "b"}), std::invalid_argument);
}

TEST(InputGrid, CombinationsAndNearest) {
  const dp::InputGrid g({dp::Input::Continuous("torque", dp::Axis::Uniform(-1, 1, 3)),
                         dp::Input::Discrete("gear", {1, 2, 3, 4})});
  EXPECT_EQ(g.num_combinations(), 12);
  double u[2];
  g.CombinationValues(7, u);  // torque index 1, gear index 2
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(u[1], 3.0);
  const double query[2] = {0.9, 2.2};
  EXPECT_EQ(g.NearestCombination(query), 2 + 1 * 3);
  EXPECT_TRUE(g.input(1).discrete);
}

TEST(Axis, EachLabelOfADiscreteAxisLocatesOnItsOwnNode) {
  // The discrete-shift path takes a next label equal to label n as node n without locating it;
  // Locate must agree: cell n with t = 0, or cell n - 1 with t = 1, whatever the rounding of
  // (x - lo) / step.
  std::vector<std::vector<double>> label_sets = {{0.0, 1.0}, {1, 2, 3, 4, 5, 6}, {-0.3, 0.0, 0.7}};
  std::vector<double> tenths;
  for (int n = 0; n <= 10; ++n) tenths.push_back(0.1 * n);  // evenly spaced, inexact steps
  label_sets.push_back(tenths);
  std::vector<double> thirds;
  for (int n = 0; n < 7; ++n) thirds.push_back(1.0 / 3.0 * n - 1.0);
  label_sets.push_back(thirds);
  for (const auto& labels : label_sets) {
    const dp::Axis axis = dp::Axis::Discrete(labels);
    for (int n = 0; n < axis.size(); ++n) {
      int cell = -1;
      double t = -1.0;
      ASSERT_TRUE(axis.Locate(axis[n], &cell, &t)) << n;
      EXPECT_TRUE((cell == n && t == 0.0) || (cell == n - 1 && t == 1.0))
          << "label " << n << " of " << labels.size() << ": cell " << cell << " t " << t;
    }
  }
}
