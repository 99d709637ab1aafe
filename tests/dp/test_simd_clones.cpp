// DPEM_SIMD_CLONES: whichever clone the CPU runs, a * b + c is two roundings, as the source says,
// even in a translation unit compiled to allow contraction (tests/CMakeLists.txt gives this file
// -ffp-contract=fast). On a CPU with AVX-512 the x86-64-v4 clone runs, which has fused
// multiply-adds at hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "dpem/dp/simd_clones.hpp"

namespace {

DPEM_SIMD_CLONES void MultiplyAdd(const double* __restrict a, const double* __restrict b,
                                  const double* __restrict c, double* __restrict y, int64_t n) {
  for (int64_t i = 0; i < n; ++i) y[i] = a[i] * b[i] + c[i];
}

TEST(SimdClones, EveryCloneRoundsTheProductBeforeTheSum) {
  // (1 + 2^-30) (1 - 2^-30) = 1 - 2^-60 rounds to 1, so a * b + c is exactly 0 with the product
  // rounded first; a fused multiply-add gives -2^-60.
  const double e = std::ldexp(1.0, -30);
  ASSERT_EQ(std::fma(1.0 + e, 1.0 - e, -1.0), -std::ldexp(1.0, -60));  // the case tells them apart
  const int64_t n = 67;  // vector bodies and a scalar tail
  const std::vector<double> a(n, 1.0 + e), b(n, 1.0 - e), c(n, -1.0);
  std::vector<double> y(n, NAN);
  MultiplyAdd(a.data(), b.data(), c.data(), y.data(), n);
  for (int64_t i = 0; i < n; ++i) EXPECT_EQ(y[static_cast<std::size_t>(i)], 0.0) << "pair " << i;
}

}  // namespace
