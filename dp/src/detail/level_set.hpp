// The level-set function of Elbert, Ebbesen & Guzzella ("Implementation of dynamic programming for
// n-dimensional optimal control problems with final state constraints", IEEE TCST 21(3), 2013):
// V_N is a signed distance to the final box (<= 0 inside), V_k(x) = min_u V_k+1(f_k(x, u)), so that
// {V_k <= 0} is the set from which the box can be reached. V is continuous across the edge of that
// set, so unlike an infinite cost-to-go it interpolates well there.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "detail/interpolator.hpp"
#include "detail/pair_rules.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

// Holds scratch space: one copy per thread.
class LevelArrival {
 public:
  LevelArrival(const Problem& problem, const Options& options)
      : problem_(&problem),
        dims_(problem.grid.dims()),
        exact_final_(options.final_constraint == FinalConstraint::kContinuous),
        interpolator_(problem.grid, options.interpolation, kInf),
        scale_(static_cast<std::size_t>(dims_)),
        point_(static_cast<std::size_t>(dims_)) {
    // Distances are measured in units of each state's grid span, so that states of different
    // units weigh alike in the maximum.
    for (int i = 0; i < dims_; ++i) {
      scale_[static_cast<std::size_t>(i)] = OffGridScale(problem.grid.axis(i));
    }
  }

  // The signed distance of x to the admissible box of stage k (the per-stage bounds given by the
  // problem, and at N the final box, widened by the bound tolerance): the largest violation over
  // the states, negative inside. The grid's own limits are not part of it: a state without bounds
  // (a gear, an engine flag) must not pull V towards 0 at its grid's ends and mask the distance of
  // the constrained states. Leaving the grid is measured in At.
  double Distance(int k, const double* x) const {
    const double tol = problem_->bound_tolerance;
    double d = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < dims_; ++i) {
      double lo = problem_->state_lower.size() > 0 ? problem_->state_lower(k, i) : -kInf;
      double hi = problem_->state_upper.size() > 0 ? problem_->state_upper(k, i) : kInf;
      if (k == problem_->num_stages) {
        lo = std::max(lo, problem_->FinalLower(i));
        hi = std::min(hi, problem_->FinalUpper(i));
      }
      const double di =
          std::max(lo - tol - x[i], x[i] - hi - tol) * scale_[static_cast<std::size_t>(i)];
      d = std::max(d, di);
    }
    return d;
  }

  // Prepares for next states at stage k_next; `table` is V_k_next (ignored at N, where the
  // distance to the box is exact at the continuous state, unless the box is checked on the nodes:
  // FinalConstraint::kNodes interpolates V_N from its node table like any other).
  void SetStage(int k_next, const double* table) {
    k_next_ = k_next;
    terminal_ = k_next == problem_->num_stages && exact_final_;
    interpolator_.set_table(table);
  }

  // V at the next state x[i][p] (+inf next to a node from which no input is feasible). Off the
  // grid, V is that of the state's projection onto the grid, or the distance to the grid if
  // larger: leaving the grid is measured like any other violation.
  double At(const double* const* x, int64_t p) const {
    for (int i = 0; i < dims_; ++i) point_[static_cast<std::size_t>(i)] = x[i][p];
    double outside = -kInf;
    for (int i = 0; i < dims_; ++i) {
      const Axis& axis = problem_->grid.axis(i);
      double& xi = point_[static_cast<std::size_t>(i)];
      outside =
          std::max(outside, OffGrid(xi, axis.lo(), axis.hi(), scale_[static_cast<std::size_t>(i)]));
      if (!terminal_) xi = std::clamp(xi, axis.lo(), axis.hi());
    }
    const double v = terminal_ ? Distance(k_next_, point_.data()) : interpolator_(point_.data());
    return WithOffGrid(v, outside);
  }

  static constexpr double kInf = std::numeric_limits<double>::infinity();

 private:
  const Problem* problem_;
  int dims_;
  bool exact_final_;
  Interpolator interpolator_;
  int k_next_ = 0;
  bool terminal_ = false;
  std::vector<double> scale_;
  mutable std::vector<double> point_;
};

}  // namespace dpem::dp::detail
