// The one forward simulator: every controller (the DP policy, rule-based, ECMS, ...) runs through
// it on the same model with the same feasibility rules, so comparisons are fair by construction.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dpem/dp/model.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/dp/status.hpp"
#include "dpem/dp/trajectory.hpp"

namespace dpem::dp {

// The model evaluated at one continuous state over a set of inputs, after the feasibility rules:
// the model's own mask, non-finite outputs, the input bounds of the stage, and the grid limits and
// bounds of the next stage.
struct StageEvaluation {
  int64_t size = 0;
  std::vector<std::vector<double>> x_next;   // [state][input]
  std::vector<double> cost;                  // [input]
  std::vector<uint8_t> feasible;             // [input]
  std::vector<std::vector<double>> signals;  // [signal][input]
};

class StageEvaluator {
 public:
  explicit StageEvaluator(const Problem& problem);

  // All combinations of the problem's input grid at state x (index i is combination i). Without
  // signals the model may take its fast path (the signals are then left NaN).
  const StageEvaluation& EvaluateGrid(int k, std::span<const double> x, bool with_signals = true);
  // Given inputs: u[j][i] is input j of candidate i.
  const StageEvaluation& Evaluate(int k, std::span<const double> x, const InputSet& inputs);
  // One input vector.
  const StageEvaluation& EvaluateOne(int k, std::span<const double> x, std::span<const double> u);

  const Problem& problem() const { return problem_; }
  int64_t pairs_evaluated() const { return pairs_evaluated_; }

 private:
  void Run(int k, std::span<const double> x, const InputSet& inputs, bool grid, bool with_signals);

  const Problem& problem_;
  std::vector<std::vector<double>> grid_inputs_;  // [input][combination]
  std::vector<const double*> grid_input_ptrs_;
  std::vector<double> stage_values_;
  std::vector<double> node_values_;  // Model::PrepareNodes at the state evaluated
  int prepared_grid_stage_ = -1;
  std::vector<std::vector<double>> x_;  // [state][candidate]: x repeated
  std::vector<std::vector<double>> u_;  // [input][candidate]
  std::vector<int32_t> input_index_;
  std::vector<const double*> x_ptrs_, u_ptrs_, one_ptrs_;
  std::vector<double*> x_next_ptrs_, signal_ptrs_;
  StageEvaluation result_;
  int64_t pairs_evaluated_ = 0;
};

// A causal strategy: at stage k it sees the stage (and its exogenous values) and the present
// state, and may evaluate the model at that state through the evaluator.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Called before each simulation.
  virtual void Reset(const Problem& /*problem*/) {}
  // Writes the input of stage k at state x to u. Returns false when no input is acceptable.
  virtual bool Decide(const Stage& stage, std::span<const double> x, StageEvaluator& evaluator,
                      std::span<double> u) = 0;
  // Called with the outcome of the stage, so a controller with memory (adaptive ECMS) can update.
  virtual void Observe(const Stage& /*stage*/, std::span<const double> /*x_next*/) {}
};

struct SimulationResult {
  Status status = Status::kOptimal;  // kOptimal when every stage was feasible, else kInfeasible
  std::string message;
  int failed_stage = -1;  // stage whose chosen input was infeasible
  double cost = 0.0;      // sum of stage costs plus the terminal cost
  double terminal_cost = 0.0;
  bool final_state_in_box = false;
  Trajectory trajectory;
  int64_t pairs_evaluated = 0;
  double seconds = 0.0;
};

// Runs the controller from the problem's initial state over all stages. The final box is checked
// and reported, not enforced; grid limits and per-stage bounds are enforced.
SimulationResult Simulate(const Problem& problem, Controller& controller);

}  // namespace dpem::dp
