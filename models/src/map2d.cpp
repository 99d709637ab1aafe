#include "dpem/models/map2d.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "dpem/models/csv_table.hpp"
#include "dpem/models/data_error.hpp"

namespace dpem::models {

namespace {

void CheckAxis(const std::vector<double>& a, const std::string& what, const char* name) {
  if (a.empty()) throw DataError(what + ": the " + name + " axis is empty");
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (!(a[i] > a[i - 1])) {
      throw DataError(what + ": the " + name + " axis must be strictly increasing");
    }
  }
}

}  // namespace

Map2D::Map2D(std::vector<double> x, std::vector<double> y, std::vector<double> values,
             const std::string& what)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(values)) {
  CheckAxis(x_, what, "x");
  CheckAxis(y_, what, "y");
  if (z_.size() != x_.size() * y_.size()) {
    throw DataError(what + ": expected " + std::to_string(x_.size() * y_.size()) + " values, got " +
                    std::to_string(z_.size()));
  }
  x_axis_ = LookupAxis(x_, what);
  y_axis_ = LookupAxis(y_, what);
}

Map2D Map2D::FromLongFormat(const CsvTable& table, const std::string& x_column,
                            const std::string& y_column, const std::string& z_column) {
  const std::vector<double> xs = table.Numbers(x_column);
  const std::vector<double> ys = table.Numbers(y_column);
  const std::vector<double> zs = table.Numbers(z_column);
  std::vector<double> x(xs), y(ys);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  std::sort(y.begin(), y.end());
  y.erase(std::unique(y.begin(), y.end()), y.end());
  std::vector<double> z(x.size() * y.size(), std::nan(""));
  std::vector<int> seen_row(z.size(), -1);
  for (int r = 0; r < table.num_rows(); ++r) {
    const auto i = static_cast<std::size_t>(
        std::lower_bound(x.begin(), x.end(), xs[static_cast<std::size_t>(r)]) - x.begin());
    const auto j = static_cast<std::size_t>(
        std::lower_bound(y.begin(), y.end(), ys[static_cast<std::size_t>(r)]) - y.begin());
    const std::size_t k = i * y.size() + j;
    if (seen_row[k] >= 0) {
      throw DataError(table.Where(r) + "the point (" + x_column + ", " + y_column +
                      ") of this row already appeared on line " +
                      std::to_string(table.line(seen_row[k])));
    }
    seen_row[k] = r;
    z[k] = zs[static_cast<std::size_t>(r)];
  }
  for (std::size_t k = 0; k < z.size(); ++k) {
    if (seen_row[k] < 0) {
      throw DataError(table.source() + ": the grid is incomplete: no row for " + x_column + " = " +
                      std::to_string(x[k / y.size()]) + ", " + y_column + " = " +
                      std::to_string(y[k % y.size()]));
    }
  }
  return Map2D(std::move(x), std::move(y), std::move(z), table.source());
}

double Map2D::operator()(double x, double y) const {
  return Lookup2D(x_axis_, y_axis_, z_.data(), x, y);
}

Eigen::ArrayXd Map2D::operator()(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y) const {
  Eigen::ArrayXd out(x.size());
  Lookup2D(x_axis_, y_axis_, z_.data(), x, y, out);
  return out;
}

}  // namespace dpem::models
