#include "detail/nd_shift_kernel.hpp"

#include <cstring>

// The kernels pass vectors only between inlined functions; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "detail/simd_lanes.hpp"
#include "dpem/dp/simd_clones.hpp"

namespace dpem::dp::detail {

namespace {

using namespace simd;  // NOLINT: the kernel's vocabulary

// Four pairs j .. j + 3 as NdKernelValues gives them: the plain rule's values.
// kFinite (NdShiftInputs::finite): every value of the cells is finite, and then a corner of zero
// weight adds w c = +-0 to a sum that starts at +0 and so is never -0: the sum's bits are the
// same with it as without it, so the corners' tests and selects go. (An infinite corner of zero
// weight would add NaN.)
template <bool kNearest, bool kFinite>
DPEM_LANES_INLINE Vec PairLanes(const NdShiftKernelStage& st, const Vec origin,
                                const NdShiftInputs& in, int64_t j) {
  const Vec zero = Splat(0.0), one = Splat(1.0), half = Splat(0.5);
  Vec increment, c;
  std::memcpy(&increment, in.increment + j, sizeof increment);
  std::memcpy(&c, in.cost + j, sizeof c);
  Mask ok;
  std::memcpy(&ok, in.usable + j, sizeof ok);
  const Vec x = origin + increment;  // the one addition of the model's Evaluate
  ok &= (x >= Splat(st.lower)) & (x <= Splat(st.upper));
  const Located at = LocateUniform(x, st.lo, st.inverse_step, st.last);
  ok &= at.inside;
  const Vec t = at.t;
  const Index i = at.cell;
  Index base;
  std::memcpy(&base, in.base + j, sizeof base);
  const Index node = base + i * st.stride;
  // Each lane's cell is one load from the interleaved table; unpacks put the values in order.
  Vec2 q0, q1, q2, q3;
  std::memcpy(&q0, st.cells + 2 * int64_t{node[0]}, sizeof q0);
  std::memcpy(&q1, st.cells + 2 * int64_t{node[1]}, sizeof q1);
  std::memcpy(&q2, st.cells + 2 * int64_t{node[2]}, sizeof q2);
  std::memcpy(&q3, st.cells + 2 * int64_t{node[3]}, sizeof q3);
  const Vec a = __builtin_shufflevector(q0, q2, 0, 1, 2, 3);
  const Vec b = __builtin_shufflevector(q1, q3, 0, 1, 2, 3);
  const Vec j0 = __builtin_shufflevector(a, b, 0, 4, 2, 6);
  const Vec j1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);
  Vec jv;
  if constexpr (kNearest) {
    jv = t > half ? j1 : j0;
  } else {
    // CornerSum<1>: 0 + the corners of positive weight, in corner order.
    const Vec w0 = one - t;
    if constexpr (kFinite) {
      jv = (zero + w0 * j0) + t * j1;
    } else {
      const Mask left = w0 > zero, right = t > zero;
      jv = (zero + (left ? w0 * j0 : zero)) + (right ? t * j1 : zero);
    }
  }
  const Vec infeasible = Splat(st.infeasible);
  return ok ? (jv >= infeasible ? infeasible : c + jv) : infeasible;  // PairTotal
}

template <bool kNearest, bool kFinite>
DPEM_LANES_INLINE PlainMinimum PlainLoop(const NdShiftKernelStage& st, double x0,
                                         const NdShiftInputs& in) {
  const Vec origin = Splat(x0), four = Splat(4.0), count = Splat(static_cast<double>(in.count));
  PlainLanes m;
  Vec index = Vec{0.0, 1.0, 2.0, 3.0};
  for (int64_t j = 0; j < in.padded; j += 4) {
    const Vec value = PairLanes<kNearest, kFinite>(st, origin, in, j);
    m.Take(index < count ? value : Splat(kInf), index);  // the padding is not a pair
    index += four;
  }
  return m.Result(st.infeasible);
}

template <bool kNearest>
DPEM_LANES_INLINE PlainMinimum Plain(const NdShiftKernelStage& st, double x0,
                                     const NdShiftInputs& in) {
  if (!kNearest && in.finite) return PlainLoop<kNearest, true>(st, x0, in);
  return PlainLoop<kNearest, false>(st, x0, in);
}

// The level set's lanes take fewer steps than PairLanes<true> gives them, with the same results
// (register pressure made the running minima spill there, and the level set cost 1.5x to 1.9x the
// plain rule). Settle gives the level set's unusable pairs a NaN cost and a zero increment, so that
// `value` = cost + J is NaN there and fails every comparison that lets a pair in (no mask to load
// or combine), and every next state is a number: clamped to the axis it lies on the axis, which
// Suits checked for the axis's last node, so LocateUniform's test of the axis is always true.
// Interior (kInterior): every input of the node's combination keeps the continuous state on the
// grid and the discrete next labels' OffGrid <= 0 (NdShiftInputs::interior_low and _high), so
// that the clamp does nothing and WithOffGrid returns V: both are skipped.
struct LevelConstants {
  Vec origin, lo, hi, scale, inverse_step, infeasible;
  Index last_cell, stride;
};

template <bool kNearest, bool kInterior, bool kFinite, bool kAlone = false>
DPEM_LANES_INLINE LevelGroup LevelPairLanes(const NdShiftKernelStage& st, const LevelConstants& k,
                                            const NdShiftInputs& in, int64_t j) {
  const Vec zero = Splat(0.0);
  Vec increment, c;
  std::memcpy(&increment, in.increment + j, sizeof increment);
  std::memcpy(&c, in.cost + j, sizeof c);
  Vec x = k.origin + increment;
  Vec outside = zero;
  if constexpr (!kInterior) {
    Vec discrete;
    std::memcpy(&discrete, in.outside + j, sizeof discrete);
    const Vec below = k.lo - x, above = x - k.hi;  // OffGrid, from the hoisted constants
    outside = Max(discrete, (below < above ? above : below) * k.scale);
    // std::clamp for numbers (a zero's sign aside, which the location below does not see).
    x = x > k.lo ? x : k.lo;
    x = x < k.hi ? x : k.hi;
  }
  const OnAxis at = LocateOnAxis(x, k.lo, k.inverse_step, k.last_cell);
  Index node = at.cell;  // kAlone: the continuous state alone, stride 1 and no discrete part
  if constexpr (!kAlone) {
    Index base;
    std::memcpy(&base, in.base + j, sizeof base);
    node = base + at.cell * k.stride;
  }
  const JAndV jv = LinearJAndV<kNearest, kFinite>(at.t, LoadQuads(st.cells, node));
  LevelGroup r;
  r.ok = Mask{-1, -1, -1, -1};  // an unusable pair's NaN cost keeps it out
  r.jv = jv.j;
  const Vec vv = jv.v;
  r.value = c + r.jv;
  r.level = kInterior ? vv : WithOffGrid(vv, outside);
  return r;
}

// A node's pairs for LevelOverPairs (the padded entries: Settle's unusable pairs).
template <bool kNearest, bool kInterior, bool kFinite, bool kAlone>
struct LevelPairs {
  const NdShiftKernelStage& st;
  const LevelConstants& k;
  const NdShiftInputs& in;
  DPEM_LANES_INLINE LevelGroup At(int64_t j) const {
    return LevelPairLanes<kNearest, kInterior, kFinite, kAlone>(st, k, in, j);
  }
};

template <bool kNearest, bool kInterior, bool kFinite, bool kAlone = false>
DPEM_LANES_INLINE LevelMinimum LevelLoop(const NdShiftKernelStage& st, const LevelConstants& k,
                                         const NdShiftInputs& in) {
  const LevelPairs<kNearest, kInterior, kFinite, kAlone> pairs{st, k, in};
  return LevelOverPairs(pairs, in.padded, st.infeasible);
}

template <bool kNearest>
DPEM_LANES_INLINE LevelMinimum Level(const NdShiftKernelStage& st, double x0,
                                     const NdShiftInputs& in) {
  LevelConstants k;
  k.origin = Splat(x0);
  k.lo = Splat(st.lo);
  k.hi = Splat(st.hi);
  k.scale = Splat(st.scale);
  k.inverse_step = Splat(st.inverse_step);
  k.infeasible = Splat(st.infeasible);
  k.last_cell = Index{1, 1, 1, 1} * (st.last - 1);
  k.stride = Index{1, 1, 1, 1} * st.stride;
  // Every next state on the grid (the sums are monotone in the increment) and no discrete one
  // off it.
  const bool interior =
      x0 + in.least_increment >= st.lo && x0 + in.most_increment <= st.hi && in.interior;
  if (!kNearest && in.finite) {
    // The commonest case without discrete states (one state, a constant battery) in its own loop.
    if (interior && st.stride == 1 && in.alone)
      return LevelLoop<kNearest, true, true, true>(st, k, in);
    return interior ? LevelLoop<kNearest, true, true>(st, k, in)
                    : LevelLoop<kNearest, false, true>(st, k, in);
  }
  return interior ? LevelLoop<kNearest, true, false>(st, k, in)
                  : LevelLoop<kNearest, false, false>(st, k, in);
}

DPEM_SIMD_CLONES PlainMinimum PlainLinear(const NdShiftKernelStage& st, double x,
                                          const NdShiftInputs& in) {
  return Plain<false>(st, x, in);
}
DPEM_SIMD_CLONES PlainMinimum PlainNearest(const NdShiftKernelStage& st, double x,
                                           const NdShiftInputs& in) {
  return Plain<true>(st, x, in);
}
DPEM_SIMD_CLONES LevelMinimum LevelLinear(const NdShiftKernelStage& st, double x,
                                          const NdShiftInputs& in) {
  return Level<false>(st, x, in);
}
DPEM_SIMD_CLONES LevelMinimum LevelNearest(const NdShiftKernelStage& st, double x,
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
