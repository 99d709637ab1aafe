// Whether a stage's table holds only finite values, the condition under which the kernels leave
// an interpolation corner's weight untested (a corner of zero weight then adds +-0, not NaN; see
// uniform_kernel.cpp, nd_shift_kernel.cpp and bilinear_kernel.cpp).
#pragma once

#include <cmath>
#include <cstdint>

namespace dpem::dp::detail {

// v[0 .. n) all finite: v - v is 0 for a finite v and NaN otherwise, so the sum stays 0 iff all
// are (no branch per value).
inline bool AllFinite(const double* v, int64_t n) {
  double zero_if_finite = 0.0;
  for (int64_t i = 0; i < n; ++i) zero_if_finite += v[i] - v[i];
  return zero_if_finite == 0.0;
}

// The same, and none is -0 (the 1-state kernel's sum does not start at +0).
inline bool AllFiniteAndNoNegativeZero(const double* v, int64_t n) {
  bool negative_zero = false;
  for (int64_t i = 0; i < n; ++i) negative_zero |= v[i] == 0.0 && std::signbit(v[i]);
  return AllFinite(v, n) && !negative_zero;
}

}  // namespace dpem::dp::detail
