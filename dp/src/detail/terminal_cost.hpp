// G_N at a continuous final state, as the forward simulator totals it: the problem's function,
// or its node table interpolated linearly (+inf off the grid), or 0 when it has neither.
#pragma once

#include <limits>
#include <span>

#include "detail/interpolator.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

// Holds scratch space: one copy per thread.
class TerminalCost {
 public:
  explicit TerminalCost(const Problem& problem)
      : problem_(problem),
        table_(problem.grid, Interpolation::kLinear, std::numeric_limits<double>::infinity()) {
    if (problem.terminal_cost_table.size() > 0)
      table_.set_table(problem.terminal_cost_table.data());
  }

  double operator()(const double* x) const {
    if (problem_.terminal_cost) {
      return problem_.terminal_cost(
          std::span<const double>(x, static_cast<std::size_t>(problem_.grid.dims())));
    }
    if (table_.table() != nullptr) return table_(x);
    return 0.0;
  }

 private:
  const Problem& problem_;
  Interpolator table_;
};

}  // namespace dpem::dp::detail
