// The value of arriving at a next state: the feasibility rules of the next stage (grid limits,
// per-stage bounds, and at the last stage the final box) and its cost-to-go or terminal cost.
// With the boundary lines the cost-to-go is interpolated between the lines and the nodes inside
// them; for the level set the bounds and the box are left to the level-set table (soft) and only
// the grid limits remain hard.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "detail/interpolator.hpp"
#include "detail/line_stage.hpp"
#include "detail/pair_rules.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

// Holds scratch space: one copy per thread.
class Arrival {
 public:
  // hard_bounds: whether the grid limits, per-stage bounds and the final box make a next state
  // infeasible. The level set passes false: it measures those violations in V instead, and the
  // cost-to-go of a next state off the grid is taken at its projection onto the grid, so that it
  // stays finite (and interpolates smoothly) beyond the edge.
  Arrival(const Problem& problem, const Options& options, bool hard_bounds = true)
      : problem_(&problem),
        hard_bounds_(hard_bounds),
        node_final_(options.final_constraint == FinalConstraint::kNodes && hard_bounds),
        mode_(options.interpolation),
        infeasible_(options.infeasible_cost),
        interpolator_(problem.grid, options.interpolation, options.infeasible_cost),
        dims_(problem.grid.dims()),
        lower_(static_cast<std::size_t>(dims_)),
        upper_(static_cast<std::size_t>(dims_)),
        point_(static_cast<std::size_t>(dims_)) {}

  // Prepares for next states at stage k_next (1..N). `table` is J_k_next; ignored at k_next == N,
  // where the terminal cost applies, unless the final box is checked on the nodes
  // (FinalConstraint::kNodes): then J_N is a node table like any other. `line`, for the boundary
  // lines of k_next < N, replaces the grid interpolation (it must outlive the stage).
  void SetStage(int k_next, const double* table, const LineStage* line = nullptr) {
    const int n = problem_->num_stages;
    terminal_ = k_next == n && !node_final_;
    line_ = terminal_ ? nullptr : line;
    table_ = table;
    const double tol = problem_->bound_tolerance;
    for (int i = 0; i < dims_; ++i) {
      double lo = hard_bounds_ ? problem_->LowerBound(k_next, i) : problem_->grid.axis(i).lo();
      double hi = hard_bounds_ ? problem_->UpperBound(k_next, i) : problem_->grid.axis(i).hi();
      if (terminal_ && hard_bounds_) {
        lo = std::max(lo, problem_->FinalLower(i));
        hi = std::min(hi, problem_->FinalUpper(i));
      }
      lower_[static_cast<std::size_t>(i)] = lo - tol;
      upper_[static_cast<std::size_t>(i)] = hi + tol;
    }
    if (terminal_) {
      terminal_function_ = problem_->terminal_cost ? &problem_->terminal_cost : nullptr;
      interpolator_.set_table(problem_->terminal_cost_table.size() > 0
                                  ? problem_->terminal_cost_table.data()
                                  : nullptr);
    } else {
      terminal_function_ = nullptr;
      interpolator_.set_table(table);
    }
  }

  double infeasible() const { return infeasible_; }

  // The cost-to-go at the next state x[i][p], or infeasible() when it breaks a rule.
  double At(const double* const* x, int64_t p) const {
    if (!hard_bounds_) return ProjectedAt(x, p);
    for (int i = 0; i < dims_; ++i) {
      const double xi = x[i][p];
      if (!(xi >= lower_[static_cast<std::size_t>(i)] &&
            xi <= upper_[static_cast<std::size_t>(i)])) {
        return infeasible_;
      }
    }
    if (terminal_function_ != nullptr) {
      for (int i = 0; i < dims_; ++i) point_[static_cast<std::size_t>(i)] = x[i][p];
      const double g = (*terminal_function_)(std::span<const double>(point_));
      return std::isfinite(g) ? g : infeasible_;
    }
    if (line_ != nullptr) {
      return LineValue(problem_->grid.axis(0), *line_, table_, mode_, problem_->bound_tolerance,
                       infeasible_, x[0][p]);
    }
    if (interpolator_.table() == nullptr) return 0.0;  // no terminal cost
    return interpolator_.At(x, p);
  }

  // The value of pair p: its stage cost plus the cost-to-go of its next state, or infeasible().
  double PairValue(const double* const* x_next, const double* cost, const uint8_t* feasible,
                   int64_t p) const {
    if (!UsablePair(feasible[p], cost[p])) return infeasible_;
    return PairTotal(cost[p], At(x_next, p), infeasible_);
  }

 private:
  double ProjectedAt(const double* const* x, int64_t p) const {
    for (int i = 0; i < dims_; ++i) {
      const double xi = x[i][p];
      if (!std::isfinite(xi)) return infeasible_;
      const Axis& axis = problem_->grid.axis(i);
      point_[static_cast<std::size_t>(i)] = std::clamp(xi, axis.lo(), axis.hi());
    }
    if (terminal_function_ != nullptr) {
      const double g = (*terminal_function_)(std::span<const double>(point_));
      return std::isfinite(g) ? g : infeasible_;
    }
    if (interpolator_.table() == nullptr) return 0.0;
    return interpolator_(point_.data());
  }

  const Problem* problem_;
  bool hard_bounds_;
  bool node_final_;  // J_N is the node table of the final box (FinalConstraint::kNodes)
  Interpolation mode_;
  double infeasible_;
  Interpolator interpolator_;
  int dims_;
  bool terminal_ = false;
  const LineStage* line_ = nullptr;
  const double* table_ = nullptr;
  const std::function<double(std::span<const double>)>* terminal_function_ = nullptr;
  std::vector<double> lower_, upper_;
  mutable std::vector<double> point_;
};

}  // namespace dpem::dp::detail
