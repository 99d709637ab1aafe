// Evaluates a table over the state grid (a cost-to-go) at continuous states.
#pragma once

#include <cstdint>
#include <vector>

#include "detail/multilinear.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/state_grid.hpp"

namespace dpem::dp::detail {

// Multilinear interpolation or nearest node. A point outside the grid gets `outside`. With linear
// interpolation only corners of positive weight enter the sum, so a point on a node takes that
// node's value exactly, and an infinite (infeasible) corner of positive weight makes the result
// infinite: interpolation never turns an infeasible neighbour into a finite cost.
// It holds scratch space, so each thread uses its own copy.
class Interpolator {
 public:
  Interpolator(const StateGrid& grid, Interpolation mode, double outside)
      : grid_(&grid), mode_(mode), outside_(outside), dims_(grid.dims()) {
    corner_offsets_.resize(std::size_t{1} << dims_);
    for (std::size_t c = 0; c < corner_offsets_.size(); ++c) {
      int64_t offset = 0;
      for (int i = 0; i < dims_; ++i) {
        if ((c >> i) & 1u) offset += grid.stride(i);
      }
      corner_offsets_[c] = offset;
    }
    for (int i = 0; i < dims_; ++i) discrete_.push_back(grid.axis(i).is_discrete());
    point_.resize(static_cast<std::size_t>(dims_));
    cell_.resize(static_cast<std::size_t>(dims_));
    t_.resize(static_cast<std::size_t>(dims_));
    u_.resize(static_cast<std::size_t>(dims_));
  }

  void set_table(const double* table) { table_ = table; }
  const double* table() const { return table_; }
  Interpolation mode() const { return mode_; }
  double outside() const { return outside_; }

  // x[i] is state i of the point.
  double operator()(const double* x) const {
    if (dims_ == 1) return Evaluate1(x[0]);
    return EvaluateN(x);
  }

  // The value at point p of a structure-of-arrays set: x[i][p].
  double At(const double* const* x, int64_t p) const {
    if (dims_ == 1) return Evaluate1(x[0][p]);
    for (int i = 0; i < dims_; ++i) point_[static_cast<std::size_t>(i)] = x[i][p];
    return EvaluateN(point_.data());
  }

  // Grid cell and fractions of a point (false when outside the grid); for the forward policy.
  bool Locate(const double* x, int* cell, double* t) const {
    for (int i = 0; i < dims_; ++i) {
      if (!grid_->axis(i).Locate(x[i], &cell[i], &t[i])) return false;
    }
    return true;
  }
  const std::vector<int64_t>& corner_offsets() const { return corner_offsets_; }

 private:
  double Evaluate1(double x) const {
    int cell;
    double t;
    if (!grid_->axis(0).Locate(x, &cell, &t)) return outside_;
    if (discrete_[0] && t != 0.0 && t != 1.0) return outside_;  // off the labels
    if (mode_ == Interpolation::kNearest) return table_[t > 0.5 ? cell + 1 : cell];
    if (t == 0.0) return table_[cell];
    if (t == 1.0) return table_[cell + 1];
    return (1.0 - t) * table_[cell] + t * table_[cell + 1];
  }

  double EvaluateN(const double* x) const {
    int* cell = cell_.data();
    double* t = t_.data();
    if (!Locate(x, cell, t)) return outside_;
    for (int i = 0; i < dims_; ++i) {
      if (discrete_[static_cast<std::size_t>(i)] && t[i] != 0.0 && t[i] != 1.0) return outside_;
    }
    int64_t base = 0;
    if (mode_ == Interpolation::kNearest) {
      for (int i = 0; i < dims_; ++i)
        base += (t[i] > 0.5 ? cell[i] + 1 : cell[i]) * grid_->stride(i);
      return table_[base];
    }
    double* u = u_.data();
    for (int i = 0; i < dims_; ++i) {
      base += cell[i] * grid_->stride(i);
      u[i] = 1.0 - t[i];
    }
    return CornerSumN(dims_, table_, base, corner_offsets_.data(), t, u);
  }

  const StateGrid* grid_;
  Interpolation mode_;
  double outside_;
  int dims_;
  const double* table_ = nullptr;
  std::vector<int64_t> corner_offsets_;
  // Per state: Axis::is_discrete (a value off the labels is outside).
  std::vector<uint8_t> discrete_;
  mutable std::vector<double> point_;
  mutable std::vector<int> cell_;
  mutable std::vector<double> t_;
  mutable std::vector<double> u_;
};

}  // namespace dpem::dp::detail
