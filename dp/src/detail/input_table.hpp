// The input side of a block of pairs, built once per solve: the grid's input combinations, their
// pattern repeated for every state of a block, and the split model's stage values.
#pragma once

#include <cstdint>
#include <vector>

#include "dpem/dp/model.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

class InputTable {
 public:
  // `capacity` pairs: a whole number of repetitions of all combinations.
  InputTable(const Problem& problem, int64_t capacity);

  static int64_t Bytes(const Problem& problem, int64_t capacity);

  // Runs the model's PrepareStage on all combinations for this stage.
  void Prepare(const Stage& stage);

  // A PairSet with the input side filled in for `states` states times all combinations.
  PairSet Pairs(int64_t size, int64_t states) const;

  const InputSet& combinations() const { return combinations_; }
  const double* stage_values() const { return stage_values_.data(); }

 private:
  const Problem& problem_;
  int64_t num_combinations_;
  std::vector<std::vector<double>> grid_;     // [input][combination]
  std::vector<std::vector<double>> pattern_;  // [input][pair]
  std::vector<int32_t> index_;                // [pair]
  std::vector<const double*> grid_ptrs_, pattern_ptrs_;
  std::vector<double> stage_values_;
  InputSet combinations_;
};

}  // namespace dpem::dp::detail
