// DPEM_SIMD_CLONES: builds a function also for AVX2 and AVX-512 and picks the widest one the CPU
// has when the program loads. A portable build (no -march) vectorizes a model's loops for SSE2
// only, two doubles at a time; on a CPU with AVX-512 the same loop runs eight at a time.
//
//   DPEM_SIMD_CLONES void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override;
//
// Results do not depend on the clone the CPU picks: none of them contracts a * b + c into a fused
// multiply-add (the AVX-512 clone could; GCC is told not to, and under clang that clone is left
// out), so every clone rounds each operation as the source says.
#pragma once

#if defined(__x86_64__) && defined(__clang__)
#define DPEM_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#elif defined(__x86_64__) && defined(__GNUC__)
#define DPEM_SIMD_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "avx2", "default"), optimize("fp-contract=off")))
#else
#define DPEM_SIMD_CLONES
#endif
