// A map z(x, y) on a rectilinear grid (fuel rate over engine speed and torque, efficiency over
// motor speed and torque), interpolated bilinearly: the 2-D look-up of lookup.hpp. Outside the
// grid the point is clamped onto it; callers check the operating range with contains().
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dpem/models/lookup.hpp"

namespace dpem::models {

class CsvTable;

class Map2D {
 public:
  Map2D() = default;
  // values[i * y.size() + j] = z(x_i, y_j). Throws DataError (naming `what`) on bad sizes or
  // axes that are not strictly increasing.
  Map2D(std::vector<double> x, std::vector<double> y, std::vector<double> values,
        const std::string& what = "map");

  // From a CSV in long format, one row per grid point (the format of ../shared/data/components):
  static Map2D FromLongFormat(const CsvTable& table, const std::string& x_column,
                              const std::string& y_column, const std::string& z_column);

  double operator()(double x, double y) const;
  Eigen::ArrayXd operator()(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y) const;
  bool contains(double x, double y) const {
    return x >= x_.front() && x <= x_.back() && y >= y_.front() && y <= y_.back();
  }

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  double at(std::size_t i, std::size_t j) const { return z_[i * y_.size() + j]; }
  bool empty() const { return z_.empty(); }
  // The grid as look-up axes (Lookup2D(x_axis(), y_axis(), values().data(), ...) is this map).
  const LookupAxis& x_axis() const { return x_axis_; }
  const LookupAxis& y_axis() const { return y_axis_; }
  const std::vector<double>& values() const { return z_; }

 private:
  std::vector<double> x_, y_, z_;
  LookupAxis x_axis_, y_axis_;
};

}  // namespace dpem::models
