// The table look-ups against hand-computed values: inside, on a node, at the ends, outside under
// each rule, a one-point axis and NaN; and the O(1) cell search of an evenly spaced axis against
// the textbook binary search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "dpem/models/lookup.hpp"

namespace m = dpem::models;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using m::Outside;

}  // namespace

TEST(Lookup1D, InsideOnNodesAndAtTheEnds) {
  const m::LookupAxis axis({0.0, 1.0, 3.0});
  const std::vector<double> y = {10.0, 20.0, 0.0};
  EXPECT_FALSE(axis.is_uniform());
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 0.5), 15.0);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 2.0), 10.0);  // t = 1/2 in [1, 3]
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 2.5), 5.0);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 1.0), 20.0);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 0.0), 10.0);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 3.0), 0.0);
  for (Outside o : {Outside::kClamp, Outside::kExtrapolate, Outside::kInfeasible}) {
    EXPECT_EQ(m::Lookup1D(axis, y.data(), 3.0, o), 0.0);
    EXPECT_EQ(m::Lookup1D(axis, y.data(), 0.0, o), 10.0);
  }
}

TEST(Lookup1D, OutsideUnderEachRule) {
  const m::LookupAxis axis({0.0, 1.0, 3.0});
  const std::vector<double> y = {10.0, 20.0, 0.0};
  EXPECT_EQ(m::Lookup1D(axis, y.data(), -1.0, Outside::kClamp), 10.0);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 4.0, Outside::kClamp), 0.0);
  // The end cells continued: 10 + 10 x below, 20 - 10 (x - 1) above.
  EXPECT_EQ(m::Lookup1D(axis, y.data(), -1.0, Outside::kExtrapolate), 0.0);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 4.0, Outside::kExtrapolate), -10.0);
  EXPECT_TRUE(std::isnan(m::Lookup1D(axis, y.data(), -1e-12, Outside::kInfeasible)));
  EXPECT_TRUE(std::isnan(m::Lookup1D(axis, y.data(), 3.0 + 1e-12, Outside::kInfeasible)));
}

TEST(Lookup1D, OnePointAxisAndNaN) {
  const m::LookupAxis one({2.0});
  const double seven = 7.0;
  EXPECT_EQ(m::Lookup1D(one, &seven, -5.0, Outside::kClamp), 7.0);
  EXPECT_EQ(m::Lookup1D(one, &seven, 9.0, Outside::kExtrapolate), 7.0);
  EXPECT_EQ(m::Lookup1D(one, &seven, 2.0, Outside::kInfeasible), 7.0);
  EXPECT_TRUE(std::isnan(m::Lookup1D(one, &seven, 2.5, Outside::kInfeasible)));
  const m::LookupAxis axis({0.0, 1.0});
  const std::vector<double> y = {1.0, 3.0};
  for (Outside o : {Outside::kClamp, Outside::kExtrapolate, Outside::kInfeasible}) {
    EXPECT_TRUE(std::isnan(m::Lookup1D(axis, y.data(), kNaN, o)));
    EXPECT_TRUE(std::isnan(m::Lookup1D(one, &seven, kNaN, o)));
  }
}

TEST(Lookup1D, UniformAxis) {
  const m::LookupAxis axis = m::LookupAxis::Uniform(0.0, 1.0, 5);  // 0, 0.25, ..., 1
  ASSERT_TRUE(axis.is_uniform());
  EXPECT_EQ(axis.points()[2], 0.5);
  EXPECT_EQ(axis.points()[4], 1.0);
  const std::vector<double> y = {0.0, 0.0625, 0.25, 0.5625, 1.0};  // x^2 at the nodes
  EXPECT_DOUBLE_EQ(m::Lookup1D(axis, y.data(), 0.6), 0.25 + 0.4 * 0.3125);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 0.75), 0.5625);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 1.0), 1.0);
  EXPECT_EQ(m::Lookup1D(axis, y.data(), 1.5, Outside::kExtrapolate), 1.0 + 2.0 * 0.4375);
}

TEST(Lookup1D, TheEvenCellSearchFindsTheCellsOfBinarySearch) {
  // Decimal steps are not exactly even in binary: the guess must be corrected.
  std::vector<double> p;
  for (int i = 0; i <= 10; ++i) p.push_back(i / 10.0);
  const m::LookupAxis axis(p);
  ASSERT_TRUE(axis.is_uniform());
  std::vector<double> y;
  for (int i = 0; i <= 10; ++i) y.push_back(std::sin(3.0 * i));
  for (int k = 0; k <= 10000; ++k) {
    const double x = k / 10000.0;
    // The textbook look-up: the first breakpoint above x, linear in the cell below it.
    const auto it = std::upper_bound(p.begin(), p.end() - 1, x);
    const std::size_t i = static_cast<std::size_t>(it - p.begin()) - 1;
    const double t = (x - p[i]) / (p[i + 1] - p[i]);
    const double expected = x == 1.0 ? y.back() : y[i] + t * (y[i + 1] - y[i]);
    ASSERT_EQ(m::Lookup1D(axis, y.data(), x), expected) << "x = " << x;
  }
  for (int i = 0; i <= 10; ++i) EXPECT_EQ(m::Lookup1D(axis, y.data(), p[i]), y[i]);
}

TEST(Lookup1D, ArraysGiveTheScalarValues) {
  const m::LookupAxis axis({0.0, 1.0, 3.0});
  const std::vector<double> y = {10.0, 20.0, 0.0};
  m::Array x(6), out(6);
  x << -1.0, 0.0, 0.5, 2.0, 3.0, 4.0;
  m::Lookup1D(axis, y.data(), x, out, Outside::kExtrapolate);
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    EXPECT_EQ(out(k), m::Lookup1D(axis, y.data(), x(k), Outside::kExtrapolate));
  }
  EXPECT_EQ(out(0), 0.0);
  EXPECT_EQ(out(5), -10.0);
}

TEST(Lookup2D, BilinearInsideOutsideAndDegenerate) {
  // z = x + 10 y at the nodes: bilinear interpolation (and extrapolation) reproduces it.
  const m::LookupAxis xa({0.0, 2.0}), ya({0.0, 1.0, 3.0});
  std::vector<double> z;
  for (double x : xa.points())
    for (double y : ya.points()) z.push_back(x + 10.0 * y);
  EXPECT_EQ(m::Lookup2D(xa, ya, z.data(), 1.0, 2.0), 21.0);
  EXPECT_EQ(m::Lookup2D(xa, ya, z.data(), 2.0, 1.0), 12.0);  // a node
  EXPECT_EQ(m::Lookup2D(xa, ya, z.data(), 2.0, 3.0), 32.0);  // the far corner
  EXPECT_EQ(m::Lookup2D(xa, ya, z.data(), 3.0, 4.0, Outside::kClamp), 32.0);
  EXPECT_EQ(m::Lookup2D(xa, ya, z.data(), -1.0, 0.5, Outside::kClamp), 5.0);
  EXPECT_EQ(m::Lookup2D(xa, ya, z.data(), 3.0, 4.0, Outside::kExtrapolate), 43.0);
  EXPECT_TRUE(std::isnan(m::Lookup2D(xa, ya, z.data(), 3.0, 2.0, Outside::kInfeasible)));
  EXPECT_TRUE(std::isnan(m::Lookup2D(xa, ya, z.data(), 1.0, -0.1, Outside::kInfeasible)));
  EXPECT_EQ(m::Lookup2D(xa, ya, z.data(), 1.0, 2.0, Outside::kInfeasible), 21.0);
  EXPECT_TRUE(std::isnan(m::Lookup2D(xa, ya, z.data(), kNaN, 2.0)));
  EXPECT_TRUE(std::isnan(m::Lookup2D(xa, ya, z.data(), 1.0, kNaN)));
  // A one-point axis: constant along it.
  const m::LookupAxis one({5.0});
  const std::vector<double> z1 = {1.0, 3.0};  // z(0, 5), z(2, 5)
  EXPECT_EQ(m::Lookup2D(xa, one, z1.data(), 1.0, -7.0), 2.0);
  EXPECT_TRUE(std::isnan(m::Lookup2D(xa, one, z1.data(), 1.0, -7.0, Outside::kInfeasible)));
  m::Array x(3), y(3), out(3);
  x << 1.0, 3.0, -1.0;
  y << 2.0, 4.0, 0.5;
  m::Lookup2D(xa, ya, z.data(), x, y, out, Outside::kExtrapolate);
  EXPECT_EQ(out(0), 21.0);
  EXPECT_EQ(out(1), 43.0);
  EXPECT_EQ(out(2), 4.0);
}

TEST(LookupAxis, RejectsBadAxes) {
  EXPECT_ANY_THROW(m::LookupAxis(std::vector<double>{}));
  EXPECT_ANY_THROW(m::LookupAxis({0.0, 0.0}));
  EXPECT_ANY_THROW(m::LookupAxis({0.0, kNaN}));
}
