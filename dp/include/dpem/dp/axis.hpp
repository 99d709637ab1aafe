// One grid axis: the points at which a state or an input is discretized.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace dpem::dp {

// A strictly increasing, finite set of points. Uniform axes are located by index arithmetic,
// arbitrary ones by binary search.
class Axis {
 public:
  // Relative tolerance (of the cell width) within which a point is taken as lying on a node: a point
  // just outside the axis lies on its end node, and a fraction within it of 0 or 1 becomes 0 or 1.
  // It absorbs rounding in dynamics that land on nodes, so that such a point never mixes in the
  // cost-to-go of a neighbouring (perhaps infeasible) node.
  static constexpr double kEdgeTolerance = 1e-9;

  static double SnapFraction(double t) {
    const double low = t < kEdgeTolerance ? 0.0 : t;
    return t > 1.0 - kEdgeTolerance ? 1.0 : low;
  }

  Axis() = default;

  // n points from lo to hi (n >= 1; n == 1 needs lo == hi). Throws std::invalid_argument.
  static Axis Uniform(double lo, double hi, int n);
  // Arbitrary points, strictly increasing and finite. Throws std::invalid_argument.
  static Axis Points(std::vector<double> points);
  // The single point value (a fixed state or input).
  static Axis Constant(double value) { return Uniform(value, value, 1); }
  // The labels of a discrete state (engine on/off, previous gear, a mode): strictly increasing
  // and finite, as Points. A discrete state's next value must always be one of its labels (within
  // kEdgeTolerance); the solver then indexes the cost-to-go along it instead of interpolating,
  // and a pair that sends it off its labels is infeasible. Only meaningful in a StateGrid.
  // Throws std::invalid_argument.
  static Axis Discrete(std::vector<double> labels);

  int size() const { return static_cast<int>(points_.size()); }
  double operator[](int i) const { return points_[static_cast<std::size_t>(i)]; }
  double lo() const { return points_.front(); }
  double hi() const { return points_.back(); }
  bool is_uniform() const { return uniform_; }
  // Whether the axis holds the labels of a discrete state (Discrete).
  bool is_discrete() const { return discrete_; }
  // Spacing of a uniform axis (0 for a single point).
  double step() const { return step_; }
  // 1 / step() of a uniform axis with two or more points (0 otherwise), as Locate uses it.
  double inverse_step() const { return inverse_step_; }
  std::span<const double> points() const { return points_; }

  // Finds the cell [p_i, p_i+1] holding x and the fraction t in [0, 1] with
  // x = p_i + t (p_i+1 - p_i). Returns false when x lies outside the axis (beyond the edge
  // tolerance) or is not finite. On a one-point axis, cell = 0 and t = 0 when x equals the point.
  bool Locate(double x, int* cell, double* t) const {
    if (points_.size() == 1) {
      *cell = 0;
      *t = 0.0;
      return x == points_[0];
    }
    if (uniform_) return LocateUniform(x, points_[0], inverse_step_, last_, cell, t);
    return LocateSorted(x, cell, t);
  }

  // Locate on a uniform axis of last + 1 >= 2 points from lo, 1 / step = inverse_step: the one
  // definition of the arithmetic, which the solver's kernels call with the axis' values hoisted.
  // Written without branches so that loops over many points vectorize; outside the axis it
  // returns false with cell 0.
  static bool LocateUniform(double x, double lo, double inverse_step, int last, int* cell,
                            double* t) {
    const double s = (x - lo) * inverse_step;
    const bool inside = s >= -kEdgeTolerance && s <= last + kEdgeTolerance;
    const double s_inside = inside ? s : 0.0;  // NaN and far points convert safely
    int i = static_cast<int>(s_inside);
    i = s_inside < 0.0 ? 0 : i;
    i = i > last - 1 ? last - 1 : i;
    *cell = i;
    *t = SnapFraction(s_inside - i);
    return inside;
  }

  // Index of the nearest point, or -1 when x lies outside the axis. Ties go to the lower point.
  int Nearest(double x) const {
    int cell;
    double t;
    if (!Locate(x, &cell, &t)) return -1;
    return t > 0.5 ? cell + 1 : cell;
  }

 private:
  bool LocateSorted(double x, int* cell, double* t) const;
  void Finish();

  std::vector<double> points_{0.0};
  bool uniform_ = true;
  bool discrete_ = false;
  double step_ = 0.0;
  double inverse_step_ = 0.0;
  int last_ = 0;  // size() - 1
};

}  // namespace dpem::dp
