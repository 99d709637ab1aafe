// The fast path for shift models with discrete states (Model::StateShift): one continuous state
// on a uniform axis beside discrete ones (the parallel HEV's SOC with the engine flag and the
// previous gear), or alone with the level set (Model::StateIncrement, no labels). Once per stage,
// from one thread, it asks the model for the shifts of every combination of the discrete states'
// labels (Ask); then the stage's threads share the rest of the preparation (SettlePart): per
// combination, settling per input what depends on the labels alone (the model's feasibility and
// cost, the discrete next labels' nodes, limits and level-set distance), and per range of nodes,
// interleaving the next stage's tables by cell. The nodes then go through nd_shift_kernel.hpp with
// no Evaluate and no per-pair arrays.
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

  // The first part of preparing stage `stage`, from one thread: the model's shifts for every
  // combination of labels (Model::StateShift is called from one thread) and the next stage's
  // limits. Returns whether the path applies to this stage: the problem suits it and the model
  // offers its shifts for every combination of labels.
  bool Ask(const Model& model, const Stage& stage, const InputTable& inputs);

  // The rest of the preparation after Ask, in num_parts() independent parts that threads may
  // share (each part writes its own entries): part p < the number of label combinations settles
  // that combination, the others interleave a range of nodes of the next stage's cost-to-go
  // `table` and, for the level set, V = `level`. Every part must be done before a node is
  // minimized: a node reads all its combination's inputs and any cell.
  int64_t num_parts() const { return combinations_ + interleave_parts_; }
  void SettlePart(int64_t part, const double* table, const double* level);

  // Ask and every part, from one thread.
  bool Prepare(const Model& model, const Stage& stage, const InputTable& inputs,
               const double* table, const double* level) {
    if (!Ask(model, stage, inputs)) return false;
    for (int64_t p = 0; p < num_parts(); ++p) SettlePart(p, table, level);
    return true;
  }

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
  // The per-input values of label combination d from the model's answers for it, with the
  // discrete states' limits of the stage being prepared.
  void Settle(int64_t d);
  // Interleaves the cells of nodes [begin, end); returns whether all their values are finite.
  bool InterleaveTables(const double* table, const double* level, int64_t begin, int64_t end);
  // Whether every part's cells are finite (read once every part is done).
  bool CellsFinite() const;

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
  // Per combination: NdShiftInputs' least and largest increment and whether it is interior.
  std::vector<double> least_increment_, most_increment_;
  std::vector<uint8_t> interior_;
  int64_t interleave_parts_ = 0, interleave_nodes_ = 0;  // parts of InterleaveTables, their size
  std::vector<uint8_t> part_finite_;                     // per part: its cells' values finite
  // The model's answers, per combination d: next state i of input c at next_[(d * dims + i) * nu
  // + c], cost and feasibility at d * nu + c; kept from Ask to SettlePart.
  std::vector<double> labels_;
  std::vector<double> next_;
  std::vector<double*> next_ptrs_;  // [d * dims + i]
  std::vector<double> cost_;
  std::vector<uint8_t> feasible_;
};

}  // namespace dpem::dp::detail
