#include "detail/minimization_form.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace dpem::dp::detail {

MinimizationModel::MinimizationModel(const Problem& problem, bool maximize)
    : problem_(problem),
      inner_(problem.model),
      maximize_(maximize),
      bounded_(problem.has_input_bounds()) {}

void MinimizationModel::Evaluate(const Stage& stage, const PairSet& pairs) const {
  inner_->Evaluate(stage, pairs);
  if (maximize_) {
    for (int64_t p = 0; p < pairs.size; ++p) pairs.cost[p] = -pairs.cost[p];
  }
  if (bounded_) {
    for (int64_t p = 0; p < pairs.size; ++p) {
      if (!problem_.InputAllowed(stage.k, pairs.u, p)) pairs.feasible[p] = 0;
    }
  }
}

bool MinimizationModel::InverseState(const Stage& stage, const InputSet& inputs,
                                     const double* stage_values, const double* x_next,
                                     double* const* x) const {
  if (!inner_->InverseState(stage, inputs, stage_values, x_next, x)) return false;
  if (bounded_) {
    for (int64_t c = 0; c < inputs.size; ++c) {
      if (problem_.InputAllowed(stage.k, inputs.u, c)) continue;
      for (int i = 0; i < num_states(); ++i) x[i][c] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  return true;
}

bool MinimizationModel::StateIncrement(const Stage& stage, const InputSet& inputs,
                                       const double* stage_values, double* increment, double* cost,
                                       uint8_t* feasible) const {
  if (!inner_->StateIncrement(stage, inputs, stage_values, increment, cost, feasible)) {
    return false;
  }
  Adjust(stage, inputs, cost, feasible);
  return true;
}

bool MinimizationModel::StateShift(const Stage& stage, const InputSet& inputs,
                                   const double* stage_values, const double* labels,
                                   double* const* next, double* cost, uint8_t* feasible) const {
  if (!inner_->StateShift(stage, inputs, stage_values, labels, next, cost, feasible)) return false;
  Adjust(stage, inputs, cost, feasible);
  return true;
}

void MinimizationModel::Adjust(const Stage& stage, const InputSet& inputs, double* cost,
                               uint8_t* feasible) const {
  for (int64_t c = 0; c < inputs.size; ++c) {
    if (maximize_) cost[c] = -cost[c];
    if (bounded_ && !problem_.InputAllowed(stage.k, inputs.u, c)) feasible[c] = 0;
  }
}

std::shared_ptr<const Problem> MinimizationForm(const Problem& problem, const Options& options) {
  if (!options.maximize && !problem.has_input_bounds()) return nullptr;
  auto form = std::make_shared<Problem>(problem);
  form->model = std::make_shared<MinimizationModel>(problem, options.maximize);
  if (options.maximize) {
    if (problem.terminal_cost) {
      form->terminal_cost = [&problem](std::span<const double> x) {
        return -problem.terminal_cost(x);
      };
    }
    form->terminal_cost_table = -problem.terminal_cost_table;
  }
  return form;
}

}  // namespace dpem::dp::detail
