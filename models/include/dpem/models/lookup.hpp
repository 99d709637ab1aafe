// Table look-up for model writers: piecewise-linear interpolation of a 1-D table y(x) and bilinear
// interpolation of a 2-D table z(x, y) over strictly increasing breakpoints, one value or an Eigen
// array at a time, with the rule outside the table chosen by the caller. The built-in models'
// curves and maps (Curve, Map2D: full-load torques, OCV(SOC), fuel and efficiency maps) are these
// look-ups.
//
// The cell of x is the one with points[i] <= x < points[i + 1] (the last cell at the last point);
// on an axis whose breakpoints are evenly spaced (within a quarter step, detected when the axis is
// built) it is found from (x - lo) / step and corrected by comparisons, elsewhere by binary search:
// the same cell either way, so the results do not depend on the search, only its cost does. Within
// the cell, with t = (x - x_i) / (x_i+1 - x_i):
//   1-D: y_i + t (y_i+1 - y_i), and exactly y_i on a node and y_n-1 at the last point;
//   2-D: (1 - t) ((1 - u) z_i,j + u z_i,j+1) + t ((1 - u) z_i+1,j + u z_i+1,j+1).
// A one-point axis is a constant along it. A NaN coordinate gives NaN.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dpem/models/array_ref.hpp"

namespace dpem::models {

// What a look-up returns for a coordinate outside the breakpoints [x_0, x_n-1].
enum class Outside {
  kClamp,        // the value at the nearest end (the coordinate is clamped onto the axis)
  kExtrapolate,  // the end cell's line continued (a one-point axis stays constant)
  kInfeasible,   // NaN, which the DP takes for an infeasible pair
};

class LookupAxis {
 public:
  LookupAxis() = default;
  // Throws DataError (naming `what`) unless there is at least one point and the points are
  // finite and strictly increasing.
  explicit LookupAxis(std::vector<double> points, const std::string& what = "axis");
  // n points lo, lo + (hi - lo) / (n - 1), ..., hi (n >= 2, lo < hi; n == 1 gives {lo}).
  static LookupAxis Uniform(double lo, double hi, int n);

  int64_t size() const { return static_cast<int64_t>(points_.size()); }
  const std::vector<double>& points() const { return points_; }
  double lo() const { return points_.front(); }
  double hi() const { return points_.back(); }
  // Whether the cell is found in constant time (evenly spaced breakpoints).
  bool is_uniform() const { return uniform_; }

  // The cell i in [0, size - 2] with points[i] <= x < points[i + 1], or size - 2 at the last
  // point. Needs size() >= 2 and lo() <= x <= hi().
  int64_t Cell(double x) const {
    const double* p = points_.data();
    const int64_t last_cell = size() - 2;
    if (uniform_) {
      int64_t i = static_cast<int64_t>((x - p[0]) * inverse_step_);
      i = i < 0 ? 0 : (i > last_cell ? last_cell : i);
      while (i > 0 && x < p[i]) --i;
      while (i < last_cell && x >= p[i + 1]) ++i;
      return i;
    }
    // Binary search without branches (conditional moves): the last point <= x among
    // points[0 .. size - 2].
    const double* base = p;
    int64_t length = last_cell + 1;
    while (length > 1) {
      const int64_t half = length / 2;
      base = base[half] <= x ? base + half : base;
      length -= half;
    }
    return base - p;
  }

 private:
  std::vector<double> points_;
  bool uniform_ = false;
  double inverse_step_ = 0.0;
};

// y(x) from the table values[i] = y(points[i]) (axis.size() values).
double Lookup1D(const LookupAxis& axis, const double* values, double x,
                Outside outside = Outside::kClamp);
// The same for every entry of x into y (same size; y may not alias x).
void Lookup1D(const LookupAxis& axis, const double* values, const ConstArrayRef& x, ArrayRef y,
              Outside outside = Outside::kClamp);

// z(x, y) from the table values[i * y_axis.size() + j] = z(x_i, y_j); outside either axis the rule
// applies to that coordinate (kInfeasible: NaN if either is outside).
double Lookup2D(const LookupAxis& x_axis, const LookupAxis& y_axis, const double* values, double x,
                double y, Outside outside = Outside::kClamp);
// The same for every entry of (x, y) into z (same sizes).
void Lookup2D(const LookupAxis& x_axis, const LookupAxis& y_axis, const double* values,
              const ConstArrayRef& x, const ConstArrayRef& y, ArrayRef z,
              Outside outside = Outside::kClamp);

}  // namespace dpem::models
