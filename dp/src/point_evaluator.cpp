#include "detail/point_evaluator.hpp"

#include <algorithm>

namespace dpem::dp::detail {

PointEvaluator::PointEvaluator(const Problem& problem, const InputTable& inputs,
                               bool one_pair_at_a_time)
    : problem_(problem),
      inputs_(inputs),
      scalar_(one_pair_at_a_time),
      dims_(problem.grid.dims()),
      nu_(problem.inputs.num_combinations()) {
  const auto nu = static_cast<std::size_t>(nu_);
  const auto dims = static_cast<std::size_t>(dims_);
  x_.assign(dims, std::vector<double>(scalar_ ? 1 : nu));
  x_next_.assign(dims, std::vector<double>(nu));
  cost_.resize(nu);
  feasible_.resize(nu);
  for (std::size_t i = 0; i < dims; ++i) {
    x_ptrs_.push_back(x_[i].data());
    x_next_ptrs_.push_back(x_next_[i].data());
  }
  pair_x_next_ptrs_.resize(dims);
  prepared_.resize(static_cast<std::size_t>(problem.model->num_node_values()));
  u_ptrs_.resize(static_cast<std::size_t>(problem.inputs.dims()));
}

int64_t PointEvaluator::Bytes(const Problem& problem) {
  const int64_t nu = problem.inputs.num_combinations();
  return nu * (static_cast<int64_t>(2 * problem.grid.dims() + 1) * 8 + 1) +
         problem.model->num_node_values() * 8;
}

void PointEvaluator::Evaluate(const Stage& stage, const double* x) {
  const Model& model = *problem_.model;
  ++points_;
  pairs_ += nu_;
  std::fill(feasible_.begin(), feasible_.end(), uint8_t{1});
  for (int i = 0; i < dims_; ++i) {
    std::fill(x_[static_cast<std::size_t>(i)].begin(), x_[static_cast<std::size_t>(i)].end(), x[i]);
  }
  // The state-only part once for the point, as the set implementation does it once per state.
  if (!prepared_.empty()) model.PrepareNodes(stage, StateSet{1, x_ptrs_.data()}, prepared_.data());
  const double* prepared = prepared_.empty() ? nullptr : prepared_.data();
  if (!scalar_) {
    PairSet set = inputs_.Pairs(nu_, 1);
    set.node_values = prepared;
    set.node_values_stride = 1;
    set.x = x_ptrs_.data();
    set.x_next = x_next_ptrs_.data();
    set.cost = cost_.data();
    set.feasible = feasible_.data();
    model.Evaluate(stage, set);
    return;
  }
  // One pair at a time, as the book's Appendix III does it.
  const InputSet& combinations = inputs_.combinations();
  PairSet pair;
  pair.size = 1;
  pair.num_set_states = 1;
  pair.num_set_inputs = 1;
  pair.x = x_ptrs_.data();
  pair.u = u_ptrs_.data();
  pair.input_index = &index_;
  pair.stage_values = inputs_.stage_values();
  pair.stage_values_stride = nu_;
  pair.node_values = prepared;
  pair.node_values_stride = 1;
  pair.x_next = pair_x_next_ptrs_.data();
  for (int64_t c = 0; c < nu_; ++c) {
    for (std::size_t j = 0; j < u_ptrs_.size(); ++j) u_ptrs_[j] = combinations.u[j] + c;
    for (int i = 0; i < dims_; ++i) {
      pair_x_next_ptrs_[static_cast<std::size_t>(i)] =
          x_next_[static_cast<std::size_t>(i)].data() + c;
    }
    index_ = static_cast<int32_t>(c);
    pair.cost = cost_.data() + c;
    pair.feasible = feasible_.data() + c;
    model.Evaluate(stage, pair);
  }
}

}  // namespace dpem::dp::detail
