// The pairs' states of a block of groups: each group's state repeated over its inputs, for
// models that read a state per pair. The library is built portable; this store loop runs in the
// widest vectors the CPU has (DPEM_SIMD_CLONES), where std::fill_n stored 16 bytes at a time.
#pragma once

#include <cstdint>

namespace dpem::dp::detail {

// out[g * inputs + j] = values[g] for every group g < groups and input j < inputs.
void FillGroups(const double* values, int64_t groups, int64_t inputs, double* out);

}  // namespace dpem::dp::detail
