// The N-dimensional kernel (1 to 4 states) of the general, non-shift path: for a block of pairs,
// the value of each pair (stage cost plus the cost-to-go at its next state) and, for the level
// set, V at its next state, from one location of the next state in the grid. It performs the
// operations of Arrival::PairValue and LevelArrival::At (through the shared rules of
// pair_rules.hpp, multilinear.hpp and Axis::Locate) in the same order, so results are bitwise
// those of the general code; what it removes is the per-pair overhead: the dimension-generic
// loops over scratch vectors, the second location of the next state for the second table,
// branches on the stage's kind, and the weights of discrete states (indexed directly).
#pragma once

#include <cstdint>

#include "dpem/dp/axis.hpp"

namespace dpem::dp::detail {

inline constexpr int kMaxKernelDims = 4;

// One state's axis as the kernel locates it.
struct NdKernelAxis {
  const Axis* axis = nullptr;
  bool uniform = false;   // located by index arithmetic (two or more evenly spaced points)
  bool discrete = false;  // indexed: its next values must be nodes (DiscreteIndex)
  bool even = false;      // discrete with evenly spaced labels: the node is guessed by arithmetic
  double lo = 0.0, hi = 0.0, inverse_step = 0.0;
  int last = 0;
  int64_t stride = 0;
  double scale = 1.0;               // level set: 1 / span
  double lower = 0.0, upper = 0.0;  // plain: the hard limits of the next stage, with tolerance
};

struct NdKernelStage {
  int dims = 0;
  int continuous = 0;  // the number of interpolated (non-discrete) states
  NdKernelAxis axes[kMaxKernelDims];
  int64_t offsets[1 << kMaxKernelDims] = {};  // corner offsets over the interpolated states
  const double* table = nullptr;              // J of the next stage
  const double* level = nullptr;              // V of the next stage (level set), else nullptr
  double infeasible = 0.0;
  bool nearest = false;
};

// Per-pair buffers of a block, sized once per solve (NdMinimizer): the cell's base index, the
// fractions of the interpolated states, whether a rule rejected the pair, the level set's
// off-grid distance.
struct NdKernelScratch {
  int64_t* base = nullptr;
  double* t[kMaxKernelDims] = {};
  uint8_t* rejected = nullptr;
  double* outside = nullptr;
  uint8_t* miss = nullptr;  // a discrete state's value that is not its guessed label
};

// For pairs p = first .. first + count - 1 (count at most the scratch's size): values[p - first] =
// what Arrival::PairValue gives (plain rule) and, with the level set, levels[p - first] = what
// LevelArrival::At gives, or +inf where NodeMinimizer skips the pair before asking (a pair the
// model broke).
void NdKernelValues(const NdKernelStage& stage, const double* const* x_next, const double* cost,
                    const uint8_t* feasible, int64_t first, int64_t count,
                    const NdKernelScratch& scratch, double* values, double* levels);

}  // namespace dpem::dp::detail
