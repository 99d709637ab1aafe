// The N-dimensional fast path of the node minimum (1 to 4 states, any axes, plain rule or level
// set, before the last stage; one state where the 1-state kernel does not serve it: the level
// set, or an axis that is not uniform): the pair values come from the kernel of nd_kernel.hpp, the
// choice among them from NodeMinimizer's shared rules. The last stage (terminal cost function or
// table, the final box or the exact distance to it) stays with the general code.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "detail/bilinear_kernel.hpp"
#include "detail/finite_values.hpp"
#include "detail/nd_kernel.hpp"
#include "detail/one_state_level.hpp"
#include "detail/uniform_minimizer_1d.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

// Holds scratch space: one copy per thread.
class NdMinimizer {
 public:
  NdMinimizer(const Problem& problem, const Options& options)
      : problem_(&problem),
        level_set_(options.boundary == Boundary::kLevelSet),
        eligible_(options.fast_paths && problem.grid.dims() >= 1 &&
                  problem.grid.dims() <= kMaxKernelDims && options.boundary != Boundary::kLine &&
                  !UniformMinimizer1D::Serves(problem, options)),
        one_state_level_(problem, options) {
    if (!eligible_) return;
    const StateGrid& grid = problem.grid;
    stage_.dims = grid.dims();
    stage_.infeasible = options.infeasible_cost;
    stage_.nearest = options.interpolation == Interpolation::kNearest;
    int continuous = 0;
    int64_t strides[kMaxKernelDims] = {};
    for (int i = 0; i < grid.dims(); ++i) {
      const Axis& axis = grid.axis(i);
      NdKernelAxis& a = stage_.axes[i];
      a.axis = &axis;
      a.discrete = axis.is_discrete();
      a.uniform = !a.discrete && axis.is_uniform() && axis.size() >= 2;
      a.lo = axis.lo();
      a.hi = axis.hi();
      a.last = axis.size() - 1;
      a.stride = grid.stride(i);
      const double span = axis.hi() - axis.lo();
      a.scale = OffGridScale(axis);
      if (a.uniform) a.inverse_step = axis.inverse_step();
      if (a.discrete && axis.size() >= 2) {
        // Evenly spaced labels (0, 1, 2, ... gears): the node guessed by arithmetic, then checked.
        a.even = true;
        const double step = span / a.last;
        for (int n = 0; n <= a.last; ++n) a.even = a.even && axis[n] == axis.lo() + n * step;
        a.inverse_step = a.even ? 1.0 / step : 0.0;
      }
      if (!a.discrete) strides[continuous++] = a.stride;
    }
    stage_.continuous = continuous;
    for (unsigned c = 0; c < (1u << continuous); ++c) {
      int64_t offset = 0;
      for (int j = 0; j < continuous; ++j) {
        if ((c >> j) & 1u) offset += strides[j];
      }
      stage_.offsets[c] = offset;
    }
    Reserve(problem.inputs.num_combinations());  // a node's pairs: sized once per solve
    // Two continuous states on uniform axes, interpolated: the fused kernel.
    bilinear_ = grid.dims() == 2 && continuous == 2 && stage_.axes[0].uniform &&
                stage_.axes[1].uniform && !stage_.nearest;
    // The level set's kernel locates next states clamped to the axes without testing that they
    // lie on them: each axis's last node must.
    for (int i = 0; i < 2 && bilinear_ && level_set_; ++i) {
      const NdKernelAxis& a = stage_.axes[i];
      bilinear_ = (a.hi - a.lo) * a.inverse_step <= a.last + Axis::kEdgeTolerance;
    }
    if (bilinear_) {
      for (int i = 0; i < 2; ++i) {
        bilinear_stage_.lo[i] = stage_.axes[i].lo;
        bilinear_stage_.hi[i] = stage_.axes[i].hi;
        bilinear_stage_.inverse_step[i] = stage_.axes[i].inverse_step;
        bilinear_stage_.last[i] = stage_.axes[i].last;
        bilinear_stage_.scale[i] = stage_.axes[i].scale;
      }
      bilinear_stage_.stride = static_cast<int>(grid.stride(1));
      bilinear_stage_.infeasible = stage_.infeasible;
      cells_.Resize(static_cast<std::size_t>(grid.num_nodes() * (level_set_ ? 8 : 4)));
    }
  }

  // What the fused two-state kernel's cell tables take per thread (0 where it does not apply).
  static int64_t CellBytes(const Problem& problem, const Options& options) {
    const StateGrid& grid = problem.grid;
    if (!options.fast_paths || grid.dims() != 2 || options.boundary == Boundary::kLine ||
        options.interpolation == Interpolation::kNearest) {
      return 0;
    }
    for (int i = 0; i < 2; ++i) {
      const Axis& a = grid.axis(i);
      if (a.is_discrete() || !a.is_uniform() || a.size() < 2) return 0;
    }
    const int64_t tables = options.boundary == Boundary::kLevelSet ? 2 : 1;
    return tables * 4 * (grid.num_nodes() + 2) * 8;
  }

  // Prepares for next states at stage k_next with J = `table` and, for the level set, V =
  // `level`. Returns whether the fast path applies to this stage.
  bool SetStage(int k_next, const double* table, const double* level) {
    active_ = eligible_ && k_next < problem_->num_stages;
    if (!active_) return false;
    stage_.table = table;
    stage_.level = level_set_ ? level : nullptr;
    if (!level_set_) {
      // Arrival's hard limits (no final box before the last stage).
      const double tol = problem_->bound_tolerance;
      for (int i = 0; i < stage_.dims; ++i) {
        stage_.axes[i].lower = problem_->LowerBound(k_next, i) - tol;
        stage_.axes[i].upper = problem_->UpperBound(k_next, i) + tol;
      }
    }
    if (one_state_level_.serves()) one_state_level_.SetStage(k_next, table, level);
    if (bilinear_) {
      for (int i = 0; i < 2; ++i) {
        bilinear_stage_.lower[i] = stage_.axes[i].lower;
        bilinear_stage_.upper[i] = stage_.axes[i].upper;
      }
      // Blocks of one stage share the tables: their cells are gathered once per stage and thread.
      if (table != quads_table_ || k_next != quads_stage_) {
        cells_.Fill(problem_->grid, table, level_set_ ? level : nullptr);
        quads_table_ = table;
        quads_stage_ = k_next;
      }
      bilinear_stage_.j_cells = cells_.data();
      bilinear_stage_.finite = cells_.finite();
      bilinear_stage_.v_cells = level_set_ ? cells_.data() + 4 : nullptr;
    }
    return true;
  }

  bool active() const { return active_; }
  // Whether the stage goes through the fused two-state kernel (Bilinear*), not Evaluate.
  bool bilinear() const { return active_ && bilinear_; }
  PlainMinimum BilinearPlain(const double* const* x_next, const double* cost,
                             const uint8_t* feasible, int64_t first, int64_t count) const {
    return detail::BilinearPlain(bilinear_stage_, x_next[0] + first, x_next[1] + first,
                                 cost + first, feasible + first, count);
  }
  LevelMinimum BilinearLevel(const double* const* x_next, const double* cost,
                             const uint8_t* feasible, int64_t first, int64_t count) const {
    return detail::BilinearLevel(bilinear_stage_, x_next[0] + first, x_next[1] + first,
                                 cost + first, feasible + first, count);
  }

  // Whether the stage goes through the 1-state level-set kernel (OneStateLevel).
  bool one_state_level() const { return active_ && one_state_level_.serves(); }
  LevelMinimum OneStateLevelMinimum(const double* x_next, const double* cost,
                                    const uint8_t* feasible, int64_t first, int64_t count) const {
    return one_state_level_.Minimize(x_next + first, cost + first, feasible + first, count);
  }

  // Fills values() (and levels()) for the pairs first .. first + count - 1, as
  // NdKernelValues.
  void Evaluate(const double* const* x_next, const double* cost, const uint8_t* feasible,
                int64_t first, int64_t count) const {
    Reserve(count);
    NdKernelScratch scratch;
    scratch.base = base_.data();
    for (int i = 0; i < kMaxKernelDims; ++i) scratch.t[i] = t_.data() + i * capacity_;
    scratch.rejected = rejected_.data();
    scratch.outside = outside_.data();
    scratch.miss = miss_.data();
    NdKernelValues(stage_, x_next, cost, feasible, first, count, scratch, values_.data(),
                   level_set_ ? levels_.data() : nullptr);
  }
  const double* values() const { return values_.data(); }
  const double* levels() const { return levels_.data(); }

 private:
  void Reserve(int64_t count) const {
    if (capacity_ >= count) return;
    capacity_ = count;
    const auto n = static_cast<std::size_t>(count);
    values_.resize(n);
    levels_.resize(n);
    base_.resize(n);
    t_.resize(n * kMaxKernelDims);
    rejected_.resize(n);
    miss_.resize(n);
    outside_.resize(n);
  }

  // The tables' cells as quads of their corners (BilinearKernelStage): J's alone, 32-byte
  // aligned, or J's and V's side by side in 64-byte aligned records.
  class CellQuads {
   public:
    void Resize(std::size_t n) {
      storage_.assign(n + 8, 0.0);
      const auto address = reinterpret_cast<std::uintptr_t>(storage_.data());
      begin_ = storage_.data() + ((64 - address % 64) % 64) / sizeof(double);
    }
    void Fill(const StateGrid& grid, const double* table, const double* level) {
      const int n0 = grid.axis(0).size(), n1 = grid.axis(1).size();
      const int record = level != nullptr ? 8 : 4;
      const int64_t nodes = int64_t{n0} * n1;
      finite_ = AllFinite(table, nodes) && (level == nullptr || AllFinite(level, nodes));
      for (int i1 = 0; i1 + 1 < n1; ++i1) {
        for (int i0 = 0; i0 + 1 < n0; ++i0) {
          const int64_t b = i0 + int64_t{i1} * n0;
          double* q = begin_ + record * b;
          const int64_t corner[4] = {b, b + 1, b + n0, b + 1 + n0};
          for (int c = 0; c < 4; ++c) q[c] = table[corner[c]];
          if (level == nullptr) continue;
          for (int c = 0; c < 4; ++c) q[4 + c] = level[corner[c]];
        }
      }
    }
    const double* data() const { return begin_; }
    bool finite() const { return finite_; }

   private:
    std::vector<double> storage_;
    double* begin_ = nullptr;
    bool finite_ = false;
  };

  const Problem* problem_;
  bool level_set_;
  bool eligible_;
  bool active_ = false;
  bool bilinear_ = false;
  BilinearKernelStage bilinear_stage_;
  CellQuads cells_;
  const double* quads_table_ = nullptr;
  int quads_stage_ = -1;
  NdKernelStage stage_;
  OneStateLevel one_state_level_;
  mutable int64_t capacity_ = 0;
  mutable std::vector<double> values_, levels_;
  // The kernel's per-pair buffers (NdKernelScratch).
  mutable std::vector<int64_t> base_;
  mutable std::vector<double> t_;
  mutable std::vector<uint8_t> rejected_, miss_;
  mutable std::vector<double> outside_;
};

}  // namespace dpem::dp::detail
