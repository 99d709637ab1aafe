// The level set's kernel for one state on a uniform axis whose next states the model evaluates
// (OneStateLevel): a node's pairs located, interpolated in J and V and minimized in one pass, in
// explicit 4-wide SIMD compiled for AVX-512, AVX2 and the baseline x86-64 (DPEM_SIMD_CLONES). It
// is the two-state kernel's level set (bilinear_kernel.hpp) on one axis: lane by lane the
// arithmetic of NdKernelValues (LevelArrival::At, CornerSum<1>) and of the minimum rules in the
// same order, so results are bitwise those of the general code whatever the instruction set.
#pragma once

#include <cstdint>

#include "detail/pair_rules.hpp"

namespace dpem::dp::detail {

struct LinearLevelStage {
  double lo = 0.0, hi = 0.0, inverse_step = 0.0;
  int last = 0;        // the axis's last index
  double scale = 1.0;  // 1 / span (OffGrid)
  // Per node b < last: J[b], J[b + 1], V[b], V[b + 1], 32-byte aligned: a lane's cell is one load.
  const double* cells = nullptr;
  bool finite = false;  // every value of J and V is finite: no corner needs its weight tested
  bool nearest = false;
  double infeasible = 0.0;
};

// The level-set rule's minimum over pairs 0 .. count - 1 with next states x[p], stage costs
// cost[p] and the model's feasibility. The axis's last node must lie on it,
// (hi - lo) * inverse_step <= last + Axis::kEdgeTolerance: a next state clamped to the axis is
// then located without a test.
LevelMinimum LinearLevel(const LinearLevelStage& stage, const double* x, const double* cost,
                         const uint8_t* feasible, int64_t count);

}  // namespace dpem::dp::detail
