// The fast path for shift models with discrete states (Model::StateShift): one continuous state
// on a uniform axis beside discrete ones (the parallel HEV's SOC with the engine flag and the
// previous gear). Once per stage, from one thread, it asks the model for the shifts of every
// combination of the discrete states' labels, settles per input what depends on the labels alone
// (the model's feasibility and cost, the discrete next labels' nodes, limits and level-set
// distance), and interleaves the next stage's tables by cell; the nodes then go through
// nd_shift_kernel.hpp with no Evaluate and no per-pair arrays.
#pragma once

#include <cstdint>
#include <vector>

#include "detail/input_table.hpp"
#include "detail/nd_shift_kernel.hpp"
#include "dpem/dp/model.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

class NdShift {
 public:
  NdShift(const Problem& problem, const Options& options);

  // What the path allocates for `problem` under `options` (0 where it does not apply).
  static int64_t Bytes(const Problem& problem, const Options& options);

  // Prepares stage `stage` (next stage stage.k + 1 with cost-to-go `table` and, for the level
  // set, V = `level`). Returns whether the path applies to this stage: the problem suits it and
  // the model offers its shifts for every combination of labels.
  bool Prepare(const Model& model, const Stage& stage, const InputTable& inputs,
               const double* table, const double* level);

  // The minimum over the inputs at grid node `node`, whose continuous state has value x; the
  // plain rule's or the level set's (level_set()).
  PlainMinimum MinimizePlain(int64_t node, double x) const {
    return NdShiftPlain(kernel_, x, InputsOf(node), nearest_);
  }
  LevelMinimum MinimizeLevel(int64_t node, double x) const {
    return NdShiftLevel(kernel_, x, InputsOf(node), nearest_);
  }

  bool level_set() const { return level_set_; }
  // The state values of grid node `node` (all states), kept once per solve: the stage loop's
  // rules read them for every node.
  const double* NodeValues(int64_t node) const {
    return node_values_.data() + node * problem_.grid.dims();
  }
  // The continuous state's value at grid node `node`.
  double ContinuousValue(int64_t node) const { return NodeValues(node)[continuous_]; }

 private:
  NdShiftInputs InputsOf(int64_t node) const;
  // The per-input values of label combination d from the model's answers in next_, cost_ and
  // feasible_, with the discrete states' limits of the stage being prepared.
  void Settle(int64_t d);
  void InterleaveTables(const double* table, const double* level);

  const Problem& problem_;
  bool eligible_ = false;
  bool level_set_ = false;
  bool nearest_ = false;
  int continuous_ = -1;        // the continuous state
  std::vector<int> discrete_;  // the discrete states, in state order
  // Theirs: OffGrid's scale, and the limits of the next stage with tolerance (set per stage).
  std::vector<double> discrete_scale_, discrete_lower_, discrete_upper_;
  int64_t combinations_ = 0;  // of the discrete states' labels
  int64_t nu_ = 0, padded_ = 0;
  std::vector<int32_t> combination_of_node_;
  std::vector<double> node_values_;  // [node][state]
  NdShiftKernelStage kernel_;
  std::vector<double> cells_;
  double* cells_begin_ = nullptr;  // 64-byte aligned, within cells_
  // Per combination d of labels, entries d * padded_ .. : the kernel's inputs.
  std::vector<double> increment_, cost_d_, outside_;
  std::vector<int64_t> usable_;
  std::vector<int32_t> base_;
  // The model's answers for one combination.
  std::vector<double> labels_;
  std::vector<std::vector<double>> next_;
  std::vector<double*> next_ptrs_;
  std::vector<double> cost_;
  std::vector<uint8_t> feasible_;
};

}  // namespace dpem::dp::detail
