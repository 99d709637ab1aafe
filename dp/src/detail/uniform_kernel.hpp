// The inner loop of the fast path (one state on a uniform axis): the value cost + J(x_next) of
// every pair of a state, in explicit 4-wide SIMD, compiled for AVX-512, AVX2 and the baseline
// x86-64 and chosen at run time, so that binaries stay portable. Lane by lane it performs exactly
// the operations of Arrival::PairValue, so results do not depend on the instruction set.
#pragma once

#include <cstdint>

namespace dpem::dp::detail {

struct UniformKernelStage {
  double lower = 0.0, upper = 0.0;  // bounds of the next stage, tolerance included
  double lo = 0.0;                  // the axis' first point
  double inverse_step = 0.0;
  int last = 0;                   // the axis' last index
  const double* table = nullptr;  // J of the next stage
  // J[0], J[1], J[1], J[2], ..., J[last - 1], J[last]: each cell's two values side by side, so
  // that a lane reads them with one load.
  const double* cell_pairs = nullptr;
  // No value of J is infinite, NaN or -0: the interpolation need not test its weights (see
  // uniform_kernel.cpp).
  bool plain_cells = false;
  double infeasible = 0.0;
  bool nearest = false;
  // The boundary lines apply: cells touching them are deferred. Cell i (points x_i, x_i+1) lies
  // strictly between the lines, x_i > lower and x_i+1 < upper, exactly for the cells
  // first_clear_cell <= i <= last_clear_cell, since the points increase (ClearCells).
  bool line = false;
  int first_clear_cell = 0, last_clear_cell = -1;
};

// The cells of `points` (n > 1, increasing) strictly between the lines: first and last, or
// first > last where none is (NaN lines included).
inline void ClearCells(const double* points, int n, double lower, double upper, int* first,
                       int* last) {
  int f = 0;
  while (f < n - 1 && !(points[f] > lower)) ++f;
  int l = n - 2;
  while (l >= 0 && !(points[l + 1] < upper)) --l;
  *first = f;
  *last = l;
}

struct UniformKernelResult {
  double best;    // the least value
  int64_t index;  // its first pair
  bool deferred;  // some pair was deferred: best and index ignore them
};

// With boundary lines (stage.line), values[j] = cost[j] + J(x_next[j]), or stage.infeasible for a
// pair that breaks a rule (without lines nobody reads them back, and only the tail is written);
// deferred[j] = 1 for a feasible pair whose cell touches a boundary line (its value is left to the
// caller, and values[j] holds the infeasible cost meanwhile). Also the least value and its first
// pair (count >= 1), as a running strict minimum would find them.
UniformKernelResult UniformValues(const UniformKernelStage& stage, const double* x_next,
                                  const double* cost, const uint8_t* feasible, int64_t count,
                                  double* values, uint8_t* deferred);

// The same for a shift model's stage (Model::StateIncrement): the next state of pair j is
// x + increment[j], computed as that one addition, so that the values are bitwise those of
// UniformValues over the next states Evaluate would have written.
UniformKernelResult UniformShiftValues(const UniformKernelStage& stage, double x,
                                       const double* increment, const double* cost,
                                       const uint8_t* feasible, int64_t count, double* values,
                                       uint8_t* deferred);

}  // namespace dpem::dp::detail
