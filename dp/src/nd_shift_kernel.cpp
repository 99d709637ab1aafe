#include "detail/nd_shift_kernel.hpp"

#include <cstring>

// The kernels pass vectors only between inlined functions; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "detail/simd_lanes.hpp"

namespace dpem::dp::detail {

namespace {

using namespace simd;  // NOLINT: the kernel's vocabulary

// Four pairs j .. j + 3 as NdKernelValues gives them: the plain rule's values; with the level set
// the value and V, and `take` where NodeMinimizer lets the pair into LevelMinimum (a usable pair
// with V < inf and a value below the infeasible cost: elsewhere value and V are not used).
struct Lanes {
  Vec value, level;
  Mask take;
};

template <bool kLevel, bool kNearest>
DPEM_LANES_INLINE Lanes PairLanes(const NdShiftKernelStage& st, const Vec origin,
                                  const NdShiftInputs& in, int64_t j) {
  const Vec zero = Splat(0.0), one = Splat(1.0), half = Splat(0.5);
  Vec increment, c;
  std::memcpy(&increment, in.increment + j, sizeof increment);
  std::memcpy(&c, in.cost + j, sizeof c);
  Mask ok;
  std::memcpy(&ok, in.usable + j, sizeof ok);
  Vec x = origin + increment;  // the one addition of the model's Evaluate
  Vec outside = zero;
  if constexpr (kLevel) {
    // std::max(discrete part, OffGrid) and std::clamp, as LevelArrival::At.
    Vec discrete;
    std::memcpy(&discrete, in.outside + j, sizeof discrete);
    outside = Max(discrete, OffGrid(x, st.lo, st.hi, st.scale));
    x = Clamp(x, st.lo, st.hi);
  } else {
    ok &= (x >= Splat(st.lower)) & (x <= Splat(st.upper));
  }
  const Located at = LocateUniform(x, st.lo, st.inverse_step, st.last);
  ok &= at.inside;
  const Vec t = at.t;
  const Index i = at.cell;
  Index base;
  std::memcpy(&base, in.base + j, sizeof base);
  const Index node = base + i * st.stride;
  // Each lane's cell is one load from the interleaved tables; unpacks put the values in order.
  Vec j0, j1, v0 = zero, v1 = zero;
  if constexpr (kLevel) {
    const Quads q = LoadQuads(st.cells, node);  // J[b], J[b + stride], V[b], V[b + stride]
    j0 = q.c0;
    j1 = q.c1;
    v0 = q.c2;
    v1 = q.c3;
  } else {
    Vec2 q0, q1, q2, q3;
    std::memcpy(&q0, st.cells + 2 * int64_t{node[0]}, sizeof q0);
    std::memcpy(&q1, st.cells + 2 * int64_t{node[1]}, sizeof q1);
    std::memcpy(&q2, st.cells + 2 * int64_t{node[2]}, sizeof q2);
    std::memcpy(&q3, st.cells + 2 * int64_t{node[3]}, sizeof q3);
    const Vec a = __builtin_shufflevector(q0, q2, 0, 1, 2, 3);
    const Vec b = __builtin_shufflevector(q1, q3, 0, 1, 2, 3);
    j0 = __builtin_shufflevector(a, b, 0, 4, 2, 6);
    j1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);
  }
  Vec jv, vv = zero;
  if constexpr (kNearest) {
    const Mask up = t > half;
    jv = up ? j1 : j0;
    if constexpr (kLevel) vv = up ? v1 : v0;
  } else {
    // CornerSum<1>: 0 + the corners of positive weight, in corner order.
    const Vec w0 = one - t;
    const Mask left = w0 > zero, right = t > zero;
    jv = (zero + (left ? w0 * j0 : zero)) + (right ? t * j1 : zero);
    if constexpr (kLevel) vv = (zero + (left ? w0 * v0 : zero)) + (right ? t * v1 : zero);
  }
  const Vec infeasible = Splat(st.infeasible);
  Lanes r;
  if constexpr (kLevel) {
    // PairTotal is c + jv where it lies below the infeasible cost, the only pairs taken.
    r.value = c + jv;
    r.level = WithOffGrid(vv, outside);
    r.take = ok & (r.level < Splat(kInf)) & (jv < infeasible) & (r.value < infeasible);
  } else {
    r.value = ok ? (jv >= infeasible ? infeasible : c + jv) : infeasible;  // PairTotal
  }
  return r;
}

template <bool kNearest>
DPEM_LANES_INLINE PlainMinimum Plain(const NdShiftKernelStage& st, double x0,
                                     const NdShiftInputs& in) {
  const Vec origin = Splat(x0), four = Splat(4.0), count = Splat(static_cast<double>(in.count));
  PlainLanes m;
  Vec index = Vec{0.0, 1.0, 2.0, 3.0};
  for (int64_t j = 0; j < in.padded; j += 4) {
    const Lanes r = PairLanes<false, kNearest>(st, origin, in, j);
    m.Take(index < count ? r.value : Splat(kInf), index);  // the padding is not a pair
    index += four;
  }
  return m.Result(st.infeasible);
}

template <bool kNearest>
DPEM_LANES_INLINE LevelMinimum Level(const NdShiftKernelStage& st, double x0,
                                     const NdShiftInputs& in) {
  const Vec origin = Splat(x0), four = Splat(4.0);
  LevelLanes m(st.infeasible);
  Vec index = Vec{0.0, 1.0, 2.0, 3.0};
  for (int64_t j = 0; j < in.padded; j += 4) {
    const Lanes r = PairLanes<true, kNearest>(st, origin, in, j);
    m.Take(r.take, r.level, r.value, index);
    index += four;
  }
  return m.Result();
}

#define DPEM_KERNEL_CLONES __attribute__((target_clones("avx2", "default")))

DPEM_KERNEL_CLONES PlainMinimum PlainLinear(const NdShiftKernelStage& st, double x,
                                            const NdShiftInputs& in) {
  return Plain<false>(st, x, in);
}
DPEM_KERNEL_CLONES PlainMinimum PlainNearest(const NdShiftKernelStage& st, double x,
                                             const NdShiftInputs& in) {
  return Plain<true>(st, x, in);
}
DPEM_KERNEL_CLONES LevelMinimum LevelLinear(const NdShiftKernelStage& st, double x,
                                            const NdShiftInputs& in) {
  return Level<false>(st, x, in);
}
DPEM_KERNEL_CLONES LevelMinimum LevelNearest(const NdShiftKernelStage& st, double x,
                                             const NdShiftInputs& in) {
  return Level<true>(st, x, in);
}

}  // namespace

PlainMinimum NdShiftPlain(const NdShiftKernelStage& stage, double x, const NdShiftInputs& inputs,
                          bool nearest) {
  return nearest ? PlainNearest(stage, x, inputs) : PlainLinear(stage, x, inputs);
}

LevelMinimum NdShiftLevel(const NdShiftKernelStage& stage, double x, const NdShiftInputs& inputs,
                          bool nearest) {
  return nearest ? LevelNearest(stage, x, inputs) : LevelLinear(stage, x, inputs);
}

}  // namespace dpem::dp::detail
