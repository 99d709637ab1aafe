// How much memory a run may still allocate, for the checks made before any large allocation.
#pragma once

#include <cstdint>

namespace dpem::dp {

// The bytes this process can allocate now without swapping or being killed: MemAvailable of
// /proc/meminfo, lowered to what the control group's limit leaves (cgroup v2 memory.max minus
// memory.current, or v1 memory.limit_in_bytes minus memory.usage_in_bytes); the physical memory
// when /proc/meminfo is absent. Total memory is no bound: other processes may hold most of it.
int64_t AvailableMemoryBytes();

// `configured` when > 0 (an explicit limit), else AvailableMemoryBytes().
int64_t MemoryLimitBytes(int64_t configured);

}  // namespace dpem::dp
