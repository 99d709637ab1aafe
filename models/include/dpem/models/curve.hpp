// A piecewise-linear curve y(x) through strictly increasing breakpoints (a full-load torque curve,
// an OCV(SOC) table): the 1-D look-up of lookup.hpp. Outside the breakpoints the end values are
// held: callers check limits such as the speed range themselves, with lo() and hi().
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dpem/models/lookup.hpp"

namespace dpem::models {

class Curve {
 public:
  Curve() = default;
  // Throws DataError (naming `what`) when sizes differ, fewer than one point is given, or x is
  // not strictly increasing.
  Curve(std::vector<double> x, std::vector<double> y, const std::string& what = "curve");
  // A constant.
  static Curve Constant(double y) { return Curve({0.0}, {y}); }

  double operator()(double x) const;
  Eigen::ArrayXd operator()(const Eigen::ArrayXd& x) const;

  double lo() const { return x_.front(); }
  double hi() const { return x_.back(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  double max_value() const;
  double min_value() const;
  bool empty() const { return x_.empty(); }
  // The breakpoints as a look-up axis (Lookup1D(axis(), y().data(), ...) is this curve).
  const LookupAxis& axis() const { return axis_; }

 private:
  std::vector<double> x_, y_;
  LookupAxis axis_;
};

}  // namespace dpem::models
