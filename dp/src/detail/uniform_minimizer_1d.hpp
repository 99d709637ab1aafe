// The fast path of the node minimum for the most common problem: one state on a uniform axis
// (SOC), hard bounds, before the last stage. The SIMD kernel (uniform_kernel.hpp) computes exactly
// what Arrival::PairValue computes, operation for operation, so results stay bitwise identical;
// it only takes the per-pair decisions out of the general code (dimension loops, branches on the
// terminal cost and the lines, the axis search). Cells that touch a boundary line are left to the
// general line interpolation.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "detail/finite_values.hpp"
#include "detail/line_stage.hpp"
#include "detail/uniform_kernel.hpp"
#include "dpem/dp/axis.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

// Holds scratch space: one copy per thread.
class UniformMinimizer1D {
 public:
  struct Result {
    double value;
    int64_t index;  // relative to the first pair
  };

  // Whether the path serves `problem` under `options` (at every stage but the last).
  static bool Serves(const Problem& problem, const Options& options) {
    return options.fast_paths && problem.grid.dims() == 1 && problem.grid.axis(0).size() >= 2 &&
           problem.grid.axis(0).is_uniform() && options.boundary != Boundary::kLevelSet;
  }

  UniformMinimizer1D(const Problem& problem, const Options& options)
      : problem_(&problem), mode_(options.interpolation), eligible_(Serves(problem, options)) {
    kernel_.infeasible = options.infeasible_cost;
    kernel_.nearest = options.interpolation == Interpolation::kNearest;
    if (eligible_) {
      cell_pairs_.resize(2 * static_cast<std::size_t>(problem.grid.axis(0).size() - 1));
      Reserve(problem.inputs.num_combinations());  // a node's pairs: sized once per solve
    }
  }

  // Prepares for next states at stage k_next with cost-to-go `table` and, for the boundary line,
  // its stage `line`. Returns whether the fast path applies to this stage.
  bool SetStage(int k_next, const double* table, const LineStage* line) {
    active_ = eligible_ && k_next < problem_->num_stages && (line == nullptr || !line->respaced);
    if (!active_) return false;
    const Axis& axis = problem_->grid.axis(0);
    const double tol = problem_->bound_tolerance;
    kernel_.lower = problem_->LowerBound(k_next, 0) - tol;
    kernel_.upper = problem_->UpperBound(k_next, 0) + tol;
    kernel_.lo = axis.lo();
    kernel_.inverse_step = axis.inverse_step();
    kernel_.last = axis.size() - 1;
    kernel_.table = table;
    // Blocks of one stage share the table: interleave it once per stage and thread.
    if (table != paired_table_ || k_next != paired_stage_) {
      for (int i = 0; i < kernel_.last; ++i) {
        cell_pairs_[2 * static_cast<std::size_t>(i)] = table[i];
        cell_pairs_[2 * static_cast<std::size_t>(i) + 1] = table[i + 1];
      }
      plain_cells_ = AllFiniteAndNoNegativeZero(table, kernel_.last + 1);
      paired_table_ = table;
      paired_stage_ = k_next;
      range_increment_ = nullptr;  // a new stage's shifts
    }
    kernel_.plain_cells = plain_cells_;
    kernel_.cell_pairs = cell_pairs_.data();
    kernel_.line = line != nullptr;
    // The clear cells of the stage's lines, once per stage and thread (a NaN line never
    // compares equal, and is scanned each time).
    if (line != nullptr && !(line->lower == clear_lower_ && line->upper == clear_upper_)) {
      ClearCells(axis.points().data(), axis.size(), line->lower, line->upper, &first_clear_cell_,
                 &last_clear_cell_);
      clear_lower_ = line->lower;
      clear_upper_ = line->upper;
    }
    kernel_.first_clear_cell = first_clear_cell_;
    kernel_.last_clear_cell = last_clear_cell_;
    clear_kernel_ = kernel_;
    clear_kernel_.line = false;
    line_ = line;
    return true;
  }

  bool active() const { return active_; }

  // min over pairs first .. first + count - 1 of cost + J(x_next), ties to the lowest pair; the
  // value is the infeasible cost when no pair is feasible (index 0 then).
  Result Minimize(const double* x_next, const double* cost, const uint8_t* feasible, int64_t first,
                  int64_t count) const {
    Reserve(count);
    const UniformKernelResult r =
        UniformValues(kernel_, x_next + first, cost + first, feasible + first, count,
                      values_.data(), deferred_.data());
    return Finish(
        r, [&](int64_t j) { return x_next[first + j]; }, cost + first, count);
  }

  // The same for a shift model's stage (Model::StateIncrement): from state x, pair j goes to
  // x + increment[j] with cost[j] and feasible[j].
  Result MinimizeShift(double x, const double* increment, const double* cost,
                       const uint8_t* feasible, int64_t count) const {
    Reserve(count);
    const UniformKernelStage& stage =
        kernel_.line && ClearOfTheLines(x, increment, cost, feasible, count) ? clear_kernel_
                                                                             : kernel_;
    const UniformKernelResult r = UniformShiftValues(stage, x, increment, cost, feasible, count,
                                                     values_.data(), deferred_.data());
    return Finish(
        r, [&](int64_t j) { return x + increment[j]; }, cost, count);
  }

 private:
  void Reserve(int64_t count) const {
    if (static_cast<int64_t>(values_.size()) < count) {
      values_.resize(static_cast<std::size_t>(count));
      deferred_.resize(static_cast<std::size_t>(count));
    }
  }

  // Pairs next to a boundary line: their values, then the running strict minimum again.
  template <class NextState>
  Result Finish(const UniformKernelResult& r, NextState next_state, const double* cost,
                int64_t count) const {
    if (!r.deferred) return {r.best, r.index};
    double* values = values_.data();
    for (int64_t j = 0; j < count; ++j) {
      if (deferred_[static_cast<std::size_t>(j)]) values[j] = LineAt(next_state(j), cost[j]);
    }
    double best = values[0];
    int64_t best_j = 0;
    for (int64_t j = 1; j < count; ++j) {
      if (values[j] < best) {
        best = values[j];
        best_j = j;
      }
    }
    return {best, best_j};
  }

  // Whether no pair of a shift stage from x can touch a boundary line, so that the kernel
  // without the line's tests gives the same result (it defers nothing): the usable pairs' next
  // states x + increment lie between those of the least and the largest increment, since the
  // addition rounds monotonically, and so do their cells, located as the kernel locates them.
  // A pair that is not usable (infeasible, NaN or infinite cost, NaN next state) is never
  // deferred. The range of the stage's increments is found once per stage and thread.
  bool ClearOfTheLines(double x, const double* increment, const double* cost,
                       const uint8_t* feasible, int64_t count) const {
    if (increment != range_increment_) {
      least_increment_ = __builtin_inf();
      largest_increment_ = -__builtin_inf();
      for (int64_t j = 0; j < count; ++j) {
        if (feasible[j] == 0 || !(cost[j] - cost[j] == 0.0) || std::isnan(increment[j])) continue;
        least_increment_ = std::min(least_increment_, increment[j]);
        largest_increment_ = std::max(largest_increment_, increment[j]);
      }
      range_increment_ = increment;
    }
    if (!(least_increment_ <= largest_increment_)) return true;  // no usable pair
    int first, last;
    if (!ClearCell(x + least_increment_, &first) || !ClearCell(x + largest_increment_, &last)) {
      return false;
    }
    return first >= kernel_.first_clear_cell && last <= kernel_.last_clear_cell;
  }

  // The cell of next state y as the kernel finds it; false where y is off the axis.
  bool ClearCell(double y, int* cell) const {
    const double s = (y - kernel_.lo) * kernel_.inverse_step;
    if (!(s >= -Axis::kEdgeTolerance && s <= kernel_.last + Axis::kEdgeTolerance)) return false;
    const auto i = static_cast<int>(s);
    *cell = i > kernel_.last - 1 ? kernel_.last - 1 : i;
    return true;
  }

  double LineAt(double x, double cost) const {
    const double infeasible = kernel_.infeasible;
    const double j = LineValue(problem_->grid.axis(0), *line_, kernel_.table, mode_,
                               problem_->bound_tolerance, infeasible, x);
    if (j >= infeasible) return infeasible;
    return cost + j;
  }

  const Problem* problem_;
  Interpolation mode_;
  bool eligible_;
  bool active_ = false;
  UniformKernelStage kernel_;
  UniformKernelStage clear_kernel_;  // kernel_ without the lines' tests
  const LineStage* line_ = nullptr;
  // ClearOfTheLines' range of the usable increments of the stage's shifts (`range_increment_`).
  mutable const double* range_increment_ = nullptr;
  // The lines ClearCells last scanned, and its cells.
  double clear_lower_ = __builtin_nan(""), clear_upper_ = __builtin_nan("");
  int first_clear_cell_ = 0, last_clear_cell_ = -1;
  mutable double least_increment_ = 0.0, largest_increment_ = 0.0;
  std::vector<double> cell_pairs_;
  const double* paired_table_ = nullptr;
  int paired_stage_ = -1;
  bool plain_cells_ = false;  // of the paired table (UniformKernelStage::plain_cells)
  mutable std::vector<double> values_;
  mutable std::vector<uint8_t> deferred_;
};

}  // namespace dpem::dp::detail
