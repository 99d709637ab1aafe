// The inner loop of the shift fast path with discrete states (Model::StateShift): one continuous
// state on a uniform axis beside discrete ones. From a node's continuous value x, input c goes to
// x + increment[c] along the continuous axis and to a fixed slice of the table along the discrete
// ones (base[c]), so the pair's value is the 1-state interpolation in that slice. In explicit
// 4-wide SIMD, compiled for AVX-512, AVX2 and the baseline x86-64 and chosen at load time; lane by
// lane it performs the arithmetic of NdKernelValues and of the minimum rules (pair_rules.hpp) in
// the same order, so results are bitwise those of the general code whatever the instruction set.
// The level set's lanes skip tests that others imply or that cannot fail there (see
// nd_shift_kernel.cpp): the same pairs are let in, with the same values.
#pragma once

#include <cstdint>

#include "detail/pair_rules.hpp"

namespace dpem::dp::detail {

struct NdShiftKernelStage {
  double lo = 0.0, hi = 0.0, inverse_step = 0.0;  // the continuous axis
  int last = 0;                                   // its last index
  int stride = 0;                                 // its stride in the grid
  double scale = 1.0;                             // level set: 1 / span
  double lower = 0.0, upper = 0.0;  // plain rule: its limits at the next stage, with tolerance
  // Per grid node b that starts a cell along the continuous axis: J[b], J[b + stride] (plain
  // rule) or J[b], J[b + stride], V[b], V[b + stride] (level set), so that a lane reads its cell
  // with one load.
  const double* cells = nullptr;
  double infeasible = 0.0;
};

// The per-input values of one combination of the discrete states' labels, padded with unusable
// entries to a multiple of 4 (`padded`); `count` is the number of input combinations.
struct NdShiftInputs {
  // Of the continuous state. Level set: 0 where the pair is not usable.
  const double* increment = nullptr;
  // Level set: NaN where the pair is not usable (`usable` is not read).
  const double* cost = nullptr;
  // The model's feasibility and finite cost, the discrete next labels on their nodes and within
  // their limits (plain rule): whether the pair may be taken at all.
  const int64_t* usable = nullptr;  // -1 (all bits) or 0, the kernel's lane mask
  const int32_t* base = nullptr;    // the discrete next labels' part of the cell's node index
  const double* outside = nullptr;  // level set: the discrete states' largest OffGrid
  int64_t count = 0;
  int64_t padded = 0;
  // Level set: the least and the largest increment over the padded entries, and whether every
  // entry's `outside` is <= 0: where x + both lie on the continuous axis, no pair leaves the grid.
  double least_increment = 0.0, most_increment = 0.0;
  bool interior = false;
  // Every value of the stage's cells is finite (no corner of the interpolation needs its weight
  // tested: see nd_shift_kernel.cpp).
  bool finite = false;
  // No discrete state: every entry of `base` is 0.
  bool alone = false;
};

// The plain rule's minimum (PlainMinimum over pairs 0 .. count - 1) and the level-set rule's
// (LevelMinimum), from continuous value x. `nearest` takes the nearest node instead of the
// interpolation. The level set's least_level_value is set only where best_p < 0, the one case in
// which it is used. The level set needs (hi - lo) * inverse_step <= last + Axis::kEdgeTolerance:
// a next state clamped to the axis then lies on it.
PlainMinimum NdShiftPlain(const NdShiftKernelStage& stage, double x, const NdShiftInputs& inputs,
                          bool nearest);
LevelMinimum NdShiftLevel(const NdShiftKernelStage& stage, double x, const NdShiftInputs& inputs,
                          bool nearest);

}  // namespace dpem::dp::detail
