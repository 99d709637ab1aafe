// The multilinear corner sum over a cell, defined once for the general interpolator and the
// N-dimensional kernel: the weight of corner c is the product over the axes, in axis order, of t_i
// (bit i of c set) or 1 - t_i; only corners of positive weight enter the sum, in corner order, so
// that a point on a node takes that node's value exactly and an infinite neighbour of weight 0
// does not poison the value.
#pragma once

#include <cstdint>

namespace dpem::dp::detail {

// The weight of corner c over n axes of fractions t and complements u = 1 - t.
inline double CornerWeight(unsigned c, int n, const double* t, const double* u) {
  double weight = 1.0;
  for (int i = 0; i < n; ++i) weight *= ((c >> i) & 1u) ? t[i] : u[i];
  return weight;
}

// sum over the corners of the cell at `base` (corner c at base + offsets[c]) of weight * table.
template <int N>
inline double CornerSum(const double* table, int64_t base, const int64_t* offsets, const double* t,
                        const double* u) {
  double value = 0.0;
  for (unsigned c = 0; c < (1u << N); ++c) {
    const double weight = CornerWeight(c, N, t, u);
    if (weight > 0.0) value += weight * table[base + offsets[c]];
  }
  return value;
}

// The same sums over two tables sharing the cell and weights (the cost-to-go and the level set):
// each sum runs the same operations in the same order as CornerSum.
template <int N>
inline void CornerSum2(const double* table_a, const double* table_b, int64_t base,
                       const int64_t* offsets, const double* t, const double* u, double* a,
                       double* b) {
  double va = 0.0, vb = 0.0;
  for (unsigned c = 0; c < (1u << N); ++c) {
    const double weight = CornerWeight(c, N, t, u);
    if (weight > 0.0) {
      va += weight * table_a[base + offsets[c]];
      vb += weight * table_b[base + offsets[c]];
    }
  }
  *a = va;
  *b = vb;
}

// Runtime n, for grids of any dimension.
inline double CornerSumN(int n, const double* table, int64_t base, const int64_t* offsets,
                         const double* t, const double* u) {
  double value = 0.0;
  for (unsigned c = 0; c < (1u << n); ++c) {
    const double weight = CornerWeight(c, n, t, u);
    if (weight > 0.0) value += weight * table[base + offsets[c]];
  }
  return value;
}

}  // namespace dpem::dp::detail
