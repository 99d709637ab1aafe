// The level set's fast path for one state on a uniform axis whose next states the model evaluates
// (no Model::StateIncrement: an SOC-dependent battery, a user's own model): the next stage's J
// and V interleaved by cell once per stage and thread, and each node's pairs through the one-pass
// kernel of linear_level_kernel.hpp.
#pragma once

#include <cstdint>
#include <vector>

#include "detail/finite_values.hpp"
#include "detail/linear_level_kernel.hpp"
#include "detail/pair_rules.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

// Holds scratch space: one copy per thread.
class OneStateLevel {
 public:
  // Whether the path serves `problem` under `options` (at every stage but the last): the
  // kernel's location needs the axis's last node on the axis.
  static bool Serves(const Problem& problem, const Options& options) {
    if (!options.fast_paths || options.boundary != Boundary::kLevelSet) return false;
    if (problem.grid.dims() != 1) return false;
    const Axis& axis = problem.grid.axis(0);
    return axis.is_uniform() && axis.size() >= 2 &&
           (axis.hi() - axis.lo()) * axis.inverse_step() <=
               (axis.size() - 1) + Axis::kEdgeTolerance;
  }

  // What the path allocates per thread (0 where it does not serve).
  static int64_t Bytes(const Problem& problem, const Options& options) {
    return Serves(problem, options) ? (problem.grid.num_nodes() * 4 + 8) * 8 : 0;
  }

  OneStateLevel(const Problem& problem, const Options& options) {
    serves_ = Serves(problem, options);
    if (!serves_) return;
    const Axis& axis = problem.grid.axis(0);
    stage_.lo = axis.lo();
    stage_.hi = axis.hi();
    stage_.inverse_step = axis.inverse_step();
    stage_.last = axis.size() - 1;
    stage_.scale = OffGridScale(axis);
    stage_.infeasible = options.infeasible_cost;
    stage_.nearest = options.interpolation == Interpolation::kNearest;
    // A cell's four values are one 32-byte load: aligned, no load spans two lines.
    cells_.assign(static_cast<std::size_t>(axis.size() * 4 + 8), 0.0);
    const auto address = reinterpret_cast<std::uintptr_t>(cells_.data());
    cells_begin_ = cells_.data() + ((64 - address % 64) % 64) / sizeof(double);
    stage_.cells = cells_begin_;
  }

  bool serves() const { return serves_; }

  // Prepares for next states at stage k_next with J = `table` and V = `level`. The cells are
  // interleaved at the stage's first Minimize: a stage that another path serves (NdShift's) pays
  // nothing.
  void SetStage(int k_next, const double* table, const double* level) {
    if (table == table_ && level == level_ && k_next == stage_k_) return;
    table_ = table;
    level_ = level;
    stage_k_ = k_next;
    interleaved_ = false;
  }

  // The level-set rule's minimum over the pairs 0 .. count - 1 (NodeMinimizer's rules; indices
  // relative to the first pair).
  LevelMinimum Minimize(const double* x_next, const double* cost, const uint8_t* feasible,
                        int64_t count) const {
    if (!interleaved_) Interleave();
    return LinearLevel(stage_, x_next, cost, feasible, count);
  }

 private:
  void Interleave() const {
    for (int b = 0; b < stage_.last; ++b) {
      cells_begin_[4 * b] = table_[b];
      cells_begin_[4 * b + 1] = table_[b + 1];
      cells_begin_[4 * b + 2] = level_[b];
      cells_begin_[4 * b + 3] = level_[b + 1];
    }
    stage_.finite = AllFinite(table_, stage_.last + 1) && AllFinite(level_, stage_.last + 1);
    interleaved_ = true;
  }

  bool serves_ = false;
  mutable LinearLevelStage stage_;  // its `finite` set as the cells are interleaved
  std::vector<double> cells_;
  double* cells_begin_ = nullptr;  // 64-byte aligned, within cells_
  const double* table_ = nullptr;
  const double* level_ = nullptr;
  int stage_k_ = -1;
  mutable bool interleaved_ = false;
};

}  // namespace dpem::dp::detail
