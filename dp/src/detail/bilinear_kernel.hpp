// The N-dimensional path's kernel for its commonest case, two continuous states on uniform axes
// (the general, non-shift path: the model's next states are given per pair): a node's pairs
// located, interpolated in J (and V, level set) and minimized in one pass, in explicit 4-wide SIMD
// compiled for AVX-512, AVX2 and the baseline x86-64 (DPEM_SIMD_CLONES). Lane by lane it performs
// the arithmetic of NdKernelValues (Arrival::PairValue, LevelArrival::At) and of the minimum rules
// in the same order, so results are bitwise those of the general code whatever the instruction set.
// The level set's lanes skip tests that others imply or that cannot fail there (see
// bilinear_kernel.cpp): the same pairs are let in, with the same values.
#pragma once

#include <cstdint>

#include "detail/pair_rules.hpp"

namespace dpem::dp::detail {

struct BilinearKernelStage {
  double lo[2] = {}, hi[2] = {}, inverse_step[2] = {};
  int last[2] = {};
  int stride = 0;                       // of state 1 (state 0's is 1)
  double scale[2] = {1.0, 1.0};         // level set: 1 / span
  double lower[2] = {}, upper[2] = {};  // plain rule: the limits of the next stage, tolerance in
  // Per node b that starts a cell: its four corners in corner order (b, b + 1, b + stride,
  // b + 1 + stride), of J at j_cells + 4 b (plain rule) and, for the level set, of J and V in
  // one 64-byte record, at j_cells + 8 b and v_cells + 8 b = j_cells + 8 b + 4 (one cache line
  // per pair instead of two).
  const double* j_cells = nullptr;
  const double* v_cells = nullptr;
  bool finite = false;  // every value of J (and V) is finite: no corner needs its weight tested
  double infeasible = 0.0;
};

// The plain rule's minimum over pairs 0 .. count - 1 with next states (x0[p], x1[p]), stage costs
// cost[p] and the model's feasibility; and the level set's.
PlainMinimum BilinearPlain(const BilinearKernelStage& stage, const double* x0, const double* x1,
                           const double* cost, const uint8_t* feasible, int64_t count);
LevelMinimum BilinearLevel(const BilinearKernelStage& stage, const double* x0, const double* x1,
                           const double* cost, const uint8_t* feasible, int64_t count);

}  // namespace dpem::dp::detail
