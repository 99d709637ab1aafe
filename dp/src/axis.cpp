#include "dpem/dp/axis.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dpem::dp {

Axis Axis::Uniform(double lo, double hi, int n) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument("Axis::Uniform: lo and hi must be finite");
  }
  if (n < 1) {
    std::ostringstream s;
    s << "Axis::Uniform: n must be at least 1, got " << n;
    throw std::invalid_argument(s.str());
  }
  if (n == 1 ? hi != lo : !(hi > lo)) {
    std::ostringstream s;
    s << "Axis::Uniform: need hi > lo (or hi == lo with n == 1), got lo = " << lo
      << ", hi = " << hi << ", n = " << n;
    throw std::invalid_argument(s.str());
  }
  Axis axis;
  axis.points_.resize(static_cast<std::size_t>(n));
  const double step = n > 1 ? (hi - lo) / (n - 1) : 0.0;
  for (int i = 0; i < n; ++i) axis.points_[static_cast<std::size_t>(i)] = lo + i * step;
  axis.points_.back() = hi;
  axis.Finish();
  axis.uniform_ = true;
  axis.step_ = step;
  axis.inverse_step_ = n > 1 ? 1.0 / step : 0.0;
  return axis;
}

Axis Axis::Points(std::vector<double> points) {
  if (points.empty()) throw std::invalid_argument("Axis::Points: at least one point is needed");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i])) {
      std::ostringstream s;
      s << "Axis::Points: point " << i << " is not finite";
      throw std::invalid_argument(s.str());
    }
    if (i > 0 && !(points[i] > points[i - 1])) {
      std::ostringstream s;
      s << "Axis::Points: points must be strictly increasing, but point " << i << " ("
        << points[i] << ") follows " << points[i - 1];
      throw std::invalid_argument(s.str());
    }
  }
  Axis axis;
  axis.points_ = std::move(points);
  axis.Finish();
  axis.uniform_ = axis.points_.size() == 1;
  return axis;
}

Axis Axis::Discrete(std::vector<double> labels) {
  Axis axis = Points(std::move(labels));
  axis.discrete_ = true;
  return axis;
}

void Axis::Finish() { last_ = static_cast<int>(points_.size()) - 1; }

bool Axis::LocateSorted(double x, int* cell, double* t) const {
  const double lo = points_.front();
  const double hi = points_.back();
  if (!(x >= lo - kEdgeTolerance * (points_[1] - lo) &&
        x <= hi + kEdgeTolerance * (hi - points_[points_.size() - 2]))) {
    return false;
  }
  // First point strictly greater than x, then step back into the cell [i, i+1].
  auto it = std::upper_bound(points_.begin(), points_.end(), x);
  int i = static_cast<int>(it - points_.begin()) - 1;
  i = std::clamp(i, 0, last_ - 1);
  const double a = points_[static_cast<std::size_t>(i)];
  const double b = points_[static_cast<std::size_t>(i) + 1];
  const double frac = (x - a) / (b - a);
  *cell = i;
  *t = SnapFraction(frac);
  return true;
}

}  // namespace dpem::dp
