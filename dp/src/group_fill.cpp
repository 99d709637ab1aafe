#include "detail/group_fill.hpp"

#include "dpem/dp/simd_clones.hpp"

namespace dpem::dp::detail {

DPEM_SIMD_CLONES void FillGroups(const double* values, int64_t groups, int64_t inputs,
                                 double* out) {
  for (int64_t g = 0; g < groups; ++g) {
    double* __restrict row = out + g * inputs;
    const double value = values[g];
    for (int64_t j = 0; j < inputs; ++j) row[j] = value;
  }
}

}  // namespace dpem::dp::detail
