// The problem as the backward sweep and the DP controllers see it: a maximization turned into a
// minimization (the model's costs and the terminal cost negated) and the per-stage input bounds
// made part of the model's feasibility, so that no kernel needs to know of either.
#pragma once

#include <memory>

#include "dpem/dp/model.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

// Wraps the user's model: every hook is passed through, then the costs are negated (maximize)
// and the combinations outside the stage's input bounds marked infeasible (NaN for InverseState).
// `problem` (the user's, which holds the bounds) must outlive it.
class MinimizationModel final : public Model {
 public:
  MinimizationModel(const Problem& problem, bool maximize);

  int num_states() const override { return inner_->num_states(); }
  int num_inputs() const override { return inner_->num_inputs(); }
  std::vector<std::string> signal_names() const override { return inner_->signal_names(); }
  int num_stage_values() const override { return inner_->num_stage_values(); }
  void PrepareStage(const Stage& stage, const InputSet& inputs,
                    double* stage_values) const override {
    inner_->PrepareStage(stage, inputs, stage_values);
  }
  int num_node_values() const override { return inner_->num_node_values(); }
  bool reads_pair_states() const override { return inner_->reads_pair_states(); }
  void PrepareNodes(const Stage& stage, const StateSet& states,
                    double* node_values) const override {
    inner_->PrepareNodes(stage, states, node_values);
  }
  void Evaluate(const Stage& stage, const PairSet& pairs) const override;
  bool InverseState(const Stage& stage, const InputSet& inputs, const double* stage_values,
                    const double* x_next, double* const* x) const override;
  bool StateIncrement(const Stage& stage, const InputSet& inputs, const double* stage_values,
                      double* increment, double* cost, uint8_t* feasible) const override;
  bool StateShift(const Stage& stage, const InputSet& inputs, const double* stage_values,
                  const double* labels, double* const* next, double* cost,
                  uint8_t* feasible) const override;

 private:
  // A shift's costs and feasibility over all combinations, as Evaluate adjusts its pairs'.
  void Adjust(const Stage& stage, const InputSet& inputs, double* cost, uint8_t* feasible) const;

  const Problem& problem_;
  std::shared_ptr<const Model> inner_;
  bool maximize_;
  bool bounded_;
};

// The minimization form of `problem` under `options`, or nullptr when the problem is solved as it
// is (no maximize, no input bounds). It refers to `problem`, which must outlive it.
std::shared_ptr<const Problem> MinimizationForm(const Problem& problem, const Options& options);

}  // namespace dpem::dp::detail
