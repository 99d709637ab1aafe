#include "dpem/models/lookup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "detail/array_eval.hpp"
#include "dpem/models/data_error.hpp"

namespace dpem::models {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Evenly spaced within a quarter step: the guess (x - lo) / step is then at most one cell off,
// so that the correction in Cell takes a comparison or two.
bool EvenlySpaced(const std::vector<double>& p) {
  const std::size_t n = p.size();
  if (n < 2) return false;
  const double step = (p.back() - p.front()) / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const double expected = p.front() + static_cast<double>(i) * step;
    if (!(std::abs(p[i] - expected) <= 0.25 * step)) return false;
  }
  return true;
}

// The 1-D look-up at one coordinate (inlined into the array loop).
inline double Value1D(const LookupAxis& axis, const double* values, double x, Outside outside) {
  const double* p = axis.points().data();
  const int64_t n = axis.size();
  if (std::isnan(x)) return kNaN;
  if (n == 1) return outside == Outside::kInfeasible && x != p[0] ? kNaN : values[0];
  int64_t i;
  if (x <= p[0]) {
    if (x == p[0] || outside == Outside::kClamp) return values[0];
    if (outside == Outside::kInfeasible) return kNaN;
    i = 0;
  } else if (x >= p[n - 1]) {
    if (x == p[n - 1] || outside == Outside::kClamp) return values[n - 1];
    if (outside == Outside::kInfeasible) return kNaN;
    i = n - 2;
  } else {
    i = axis.Cell(x);
  }
  const double t = (x - p[i]) / (p[i + 1] - p[i]);
  return values[i] + t * (values[i + 1] - values[i]);
}

// Cell and fraction of one coordinate of a 2-D look-up; false where the result is NaN.
inline bool Locate(const LookupAxis& axis, double x, Outside outside, int64_t* i, double* t) {
  const double* p = axis.points().data();
  const int64_t n = axis.size();
  if (std::isnan(x)) return false;
  if (n == 1) {
    *i = 0;
    *t = 0.0;
    return outside != Outside::kInfeasible || x == p[0];
  }
  if (x < p[0]) {
    if (outside == Outside::kInfeasible) return false;
    *i = 0;
    *t = outside == Outside::kClamp ? 0.0 : (x - p[0]) / (p[1] - p[0]);
    return true;
  }
  if (x > p[n - 1]) {
    if (outside == Outside::kInfeasible) return false;
    *i = n - 2;
    *t = outside == Outside::kClamp ? 1.0 : (x - p[n - 2]) / (p[n - 1] - p[n - 2]);
    return true;
  }
  *i = axis.Cell(x);
  *t = (x - p[*i]) / (p[*i + 1] - p[*i]);
  return true;
}

inline double Value2D(const LookupAxis& x_axis, const LookupAxis& y_axis, const double* values,
                      double x, double y, Outside outside) {
  int64_t i, j;
  double t, u;
  if (!Locate(x_axis, x, outside, &i, &t) || !Locate(y_axis, y, outside, &j, &u)) return kNaN;
  const int64_t ny = y_axis.size();
  const int64_t i1 = x_axis.size() > 1 ? i + 1 : i;
  const int64_t j1 = ny > 1 ? j + 1 : j;
  const double z00 = values[i * ny + j], z01 = values[i * ny + j1];
  const double z10 = values[i1 * ny + j], z11 = values[i1 * ny + j1];
  return (1.0 - t) * ((1.0 - u) * z00 + u * z01) + t * ((1.0 - u) * z10 + u * z11);
}

}  // namespace

LookupAxis::LookupAxis(std::vector<double> points, const std::string& what)
    : points_(std::move(points)) {
  if (points_.empty()) throw DataError(what + ": at least one point is needed");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!std::isfinite(points_[i])) {
      throw DataError(what + ": point " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(points_[i] > points_[i - 1])) {
      throw DataError(what + ": points must be strictly increasing, but " +
                      std::to_string(points_[i]) + " follows " + std::to_string(points_[i - 1]));
    }
  }
  uniform_ = EvenlySpaced(points_);
  if (uniform_) {
    inverse_step_ = static_cast<double>(points_.size() - 1) / (points_.back() - points_.front());
  }
}

LookupAxis LookupAxis::Uniform(double lo, double hi, int n) {
  if (n < 1) throw DataError("LookupAxis::Uniform: at least one point is needed");
  std::vector<double> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    // The last point exactly hi, the others from lo by whole steps.
    p[static_cast<std::size_t>(i)] =
        i == n - 1 && n > 1 ? hi : lo + (hi - lo) * (static_cast<double>(i) / (n > 1 ? n - 1 : 1));
  }
  return LookupAxis(std::move(p), "LookupAxis::Uniform");
}

double Lookup1D(const LookupAxis& axis, const double* values, double x, Outside outside) {
  return Value1D(axis, values, x, outside);
}

void Lookup1D(const LookupAxis& axis, const double* values, const ConstArrayRef& x, ArrayRef y,
              Outside outside) {
  detail::RequireSameSize(x.size(), y.size(), "Lookup1D y");
  for (Eigen::Index k = 0; k < x.size(); ++k) y(k) = Value1D(axis, values, x(k), outside);
}

double Lookup2D(const LookupAxis& x_axis, const LookupAxis& y_axis, const double* values, double x,
                double y, Outside outside) {
  return Value2D(x_axis, y_axis, values, x, y, outside);
}

void Lookup2D(const LookupAxis& x_axis, const LookupAxis& y_axis, const double* values,
              const ConstArrayRef& x, const ConstArrayRef& y, ArrayRef z, Outside outside) {
  detail::RequireSameSize(x.size(), y.size(), "Lookup2D y");
  detail::RequireSameSize(x.size(), z.size(), "Lookup2D z");
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    z(k) = Value2D(x_axis, y_axis, values, x(k), y(k), outside);
  }
}

}  // namespace dpem::models
