#include "dpem/models/curve.hpp"

#include <algorithm>

#include "dpem/models/data_error.hpp"

namespace dpem::models {

Curve::Curve(std::vector<double> x, std::vector<double> y, const std::string& what)
    : x_(std::move(x)), y_(std::move(y)) {
  if (x_.empty()) throw DataError(what + ": at least one point is needed");
  if (x_.size() != y_.size()) {
    throw DataError(what + ": " + std::to_string(x_.size()) + " x values but " +
                    std::to_string(y_.size()) + " y values");
  }
  for (std::size_t i = 1; i < x_.size(); ++i) {
    if (!(x_[i] > x_[i - 1])) {
      throw DataError(what + ": breakpoints must be strictly increasing, but " +
                      std::to_string(x_[i]) + " follows " + std::to_string(x_[i - 1]));
    }
  }
  axis_ = LookupAxis(x_, what);
}

double Curve::operator()(double x) const { return Lookup1D(axis_, y_.data(), x); }

Eigen::ArrayXd Curve::operator()(const Eigen::ArrayXd& x) const {
  Eigen::ArrayXd out(x.size());
  Lookup1D(axis_, y_.data(), x, out);
  return out;
}

double Curve::max_value() const { return *std::max_element(y_.begin(), y_.end()); }
double Curve::min_value() const { return *std::min_element(y_.begin(), y_.end()); }

}  // namespace dpem::models
