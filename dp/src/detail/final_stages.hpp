// The forward run's last stages chosen by exact enumeration: every sequence of grid inputs over the
// last L stages is simulated from the continuous state and the final box is checked on the
// continuous final state, so that the run lands in the box whenever some sequence does. Before the
// end the interpolated cost-to-go (and level set) decides; there, one cell of interpolation error
// is the difference between meeting the final constraint and missing it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "detail/terminal_cost.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::dp::detail {

class FinalStagesSearch {
 public:
  // `requested` is Options::exact_final_stages; no final box, or 0, switches the search off.
  // `cost_sign` is +1, or -1 to maximize (the search minimizes cost_sign * cost).
  FinalStagesSearch(const Problem& problem, int requested, double cost_sign = 1.0);

  // The stages searched exactly (after the pair budget), 0 when off.
  int stages() const { return stages_; }
  bool Applies(int k) const { return stages_ > 0 && k >= num_stages_ - stages_; }

  // What the best sequence from a state achieves.
  struct Choice {
    bool feasible = false;  // some input sequence is feasible at every stage
    bool lands = false;     // ... and the best one ends in the final box
    double cost = 0.0;      // its cost to the end (stage costs and terminal cost, times cost_sign)
  };

  // Writes the input of stage k (where Applies(k)) at state x to u: the first input of the best
  // sequence, whose outcome it returns (u is untouched when none is feasible).
  Choice Decide(int k, std::span<const double> x, StageEvaluator& evaluator, std::span<double> u);

  // The largest violation of the final box at x (each state in units of its grid span; <= 0
  // inside, with the bound tolerance), as the level set measures it.
  double BoxDistance(const double* x) const;
  // The terminal cost at x as the forward simulator totals it (not times cost_sign).
  double TerminalCostAt(const double* x) const { return terminal_cost_(x); }
  double cost_sign() const { return cost_sign_; }

 private:
  struct Outcome {
    bool feasible = false;  // some sequence is feasible at every stage
    bool lands = false;     // ... and ends in the box
    double distance = 0.0;  // the final box distance of the best sequence
    double cost = 0.0;      // its cost (stage costs and terminal cost, times cost_sign)
    int64_t first = -1;     // its first input combination
  };
  Outcome Search(int k, const double* x, StageEvaluator& evaluator);
  static bool Better(const Outcome& a, const Outcome& b);

  struct Level {  // the evaluation at one depth, copied out of the evaluator before recursing
    std::vector<std::vector<double>> x_next;
    std::vector<double> cost;
    std::vector<uint8_t> feasible;
    std::vector<double> next;  // the next state of one candidate
  };

  const Problem& problem_;
  int num_stages_;
  int dims_;
  int stages_ = 0;
  double cost_sign_;
  std::vector<double> scale_;
  std::vector<Level> levels_;
  TerminalCost terminal_cost_;
};

}  // namespace dpem::dp::detail
