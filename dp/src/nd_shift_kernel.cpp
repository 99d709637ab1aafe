#include "detail/nd_shift_kernel.hpp"

#include <cstring>
#include <limits>

// The kernels pass vectors only between inlined functions; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "dpem/dp/axis.hpp"

namespace dpem::dp::detail {

namespace {

using Vec = double __attribute__((vector_size(32)));
using Mask = int64_t __attribute__((vector_size(32)));
using Index = int32_t __attribute__((vector_size(16)));
using Vec2 = double __attribute__((vector_size(16)));
constexpr double kTol = Axis::kEdgeTolerance;
constexpr double kInf = std::numeric_limits<double>::infinity();

inline Vec Splat(double v) { return Vec{v, v, v, v}; }

// Four pairs j .. j + 3 as NdKernelValues gives them: the plain rule's values; with the level set
// the value and V, and `take` where NodeMinimizer lets the pair into LevelMinimum (a usable pair
// with V < inf and a value below the infeasible cost: elsewhere value and V are not used).
struct Lanes {
  Vec value, level;
  Mask take;
};

template <bool kLevel, bool kNearest>
inline __attribute__((always_inline)) Lanes PairLanes(const NdShiftKernelStage& st,
                                                      const Vec origin, const NdShiftInputs& in,
                                                      int64_t j) {
  const Vec lo = Splat(st.lo), hi = Splat(st.hi), inverse_step = Splat(st.inverse_step);
  const Vec zero = Splat(0.0), one = Splat(1.0), half = Splat(0.5);
  const Vec low_tol = Splat(-kTol), high_s = Splat(st.last + kTol);
  const Vec snap_low = Splat(kTol), snap_high = Splat(1.0 - kTol);
  const Index last_cell = Index{1, 1, 1, 1} * (st.last - 1);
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
    const Vec below = lo - x, above = x - hi;
    const Vec off = (below < above ? above : below) * Splat(st.scale);
    outside = discrete < off ? off : discrete;
    x = x < lo ? lo : (hi < x ? hi : x);
  } else {
    ok &= (x >= Splat(st.lower)) & (x <= Splat(st.upper));
  }
  // Axis::LocateUniform.
  const Vec s = (x - lo) * inverse_step;
  const Mask inside = (s >= low_tol) & (s <= high_s);
  ok &= inside;
  const Vec s_safe = inside ? s : zero;
  Index i = __builtin_convertvector(s_safe, Index);
  i = i > last_cell ? last_cell : i;
  const Vec f = s_safe - __builtin_convertvector(i, Vec);
  const Vec t0 = f < snap_low ? zero : f;
  const Vec t = f > snap_high ? one : t0;
  Index base;
  std::memcpy(&base, in.base + j, sizeof base);
  const Index node = base + i * st.stride;
  // Each lane's cell is one load from the interleaved tables; unpacks put the values in order.
  Vec j0, j1, v0 = zero, v1 = zero;
  if constexpr (kLevel) {
    Vec q0, q1, q2, q3;
    std::memcpy(&q0, st.cells + 4 * int64_t{node[0]}, sizeof q0);
    std::memcpy(&q1, st.cells + 4 * int64_t{node[1]}, sizeof q1);
    std::memcpy(&q2, st.cells + 4 * int64_t{node[2]}, sizeof q2);
    std::memcpy(&q3, st.cells + 4 * int64_t{node[3]}, sizeof q3);
    const Vec a = __builtin_shufflevector(q0, q1, 0, 4, 2, 6);
    const Vec b = __builtin_shufflevector(q0, q1, 1, 5, 3, 7);
    const Vec e = __builtin_shufflevector(q2, q3, 0, 4, 2, 6);
    const Vec g = __builtin_shufflevector(q2, q3, 1, 5, 3, 7);
    j0 = __builtin_shufflevector(a, e, 0, 1, 4, 5);
    v0 = __builtin_shufflevector(a, e, 2, 3, 6, 7);
    j1 = __builtin_shufflevector(b, g, 0, 1, 4, 5);
    v1 = __builtin_shufflevector(b, g, 2, 3, 6, 7);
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
    const Vec with_off = vv < outside ? outside : vv;  // WithOffGrid
    r.level = outside > zero ? with_off : vv;
    r.take = ok & (r.level < Splat(kInf)) & (jv < infeasible) & (r.value < infeasible);
  } else {
    r.value = ok ? (jv >= infeasible ? infeasible : c + jv) : infeasible;  // PairTotal
  }
  return r;
}

// Of the lanes' (value, pair) candidates where `valid`, the least value and among equal ones the
// lowest pair: every lane kept its own first occurrence, so this is the first occurrence overall.
// `carried` is the candidate's other value (the level set's cost at the least V).
struct Pick {
  double value = kInf;
  int64_t index = -1;
  double carried = 0.0;
};
inline Pick Least(const Vec& value, const Vec& index, const Mask& valid, const Vec& carried) {
  Pick p;
  for (int l = 0; l < 4; ++l) {
    if (!valid[l]) continue;
    const auto i = static_cast<int64_t>(index[l]);
    if (p.index < 0 || value[l] < p.value || (value[l] == p.value && i < p.index)) {
      p = {value[l], i, carried[l]};
    }
  }
  return p;
}

template <bool kNearest>
inline __attribute__((always_inline)) PlainMinimum Plain(const NdShiftKernelStage& st, double x0,
                                                         const NdShiftInputs& in) {
  const Vec origin = Splat(x0), four = Splat(4.0), count = Splat(static_cast<double>(in.count));
  Vec best = Splat(kInf), best_index = Splat(0.0), index = Vec{0.0, 1.0, 2.0, 3.0};
  for (int64_t j = 0; j < in.padded; j += 4) {
    const Lanes r = PairLanes<false, kNearest>(st, origin, in, j);
    // The padding never wins: it is not a pair.
    const Vec value = index < count ? r.value : Splat(kInf);
    const Mask better = value < best;
    best = better ? value : best;
    best_index = better ? index : best_index;
    index += four;
  }
  // PlainMinimum takes the first pair whatever its value: a lane that kept nothing holds +inf at
  // pair 0, so that pair 0 is found where no value lies below +inf.
  const Pick p = Least(best, best_index, Mask{-1, -1, -1, -1}, best);
  PlainMinimum m(st.infeasible, 0);
  m.best = p.value;
  m.best_p = p.index;
  return m;
}

template <bool kNearest>
inline __attribute__((always_inline)) LevelMinimum Level(const NdShiftKernelStage& st, double x0,
                                                         const NdShiftInputs& in) {
  const Vec origin = Splat(x0), four = Splat(4.0), zero = Splat(0.0);
  const Vec infeasible = Splat(st.infeasible), inf = Splat(kInf);
  Vec best = infeasible, best_index = Splat(-1.0);
  Vec least = inf, least_value = infeasible, least_index = Splat(-1.0);
  Vec index = Vec{0.0, 1.0, 2.0, 3.0};
  for (int64_t j = 0; j < in.padded; j += 4) {
    const Lanes r = PairLanes<true, kNearest>(st, origin, in, j);
    // LevelMinimum::Take over the pairs NodeMinimizer lets in.
    const Mask take = r.take;
    const Mask lower = take & (r.level < least);
    least = lower ? r.level : least;
    least_value = lower ? r.value : least_value;
    least_index = lower ? index : least_index;
    const Mask better = take & (r.level <= zero) & (r.value < best);
    best = better ? r.value : best;
    best_index = better ? index : best_index;
    index += four;
  }
  LevelMinimum m(st.infeasible, kInf);
  const Pick b = Least(best, best_index, best_index >= zero, best);
  if (b.index >= 0) {
    m.best = b.value;
    m.best_p = b.index;
  }
  const Pick l = Least(least, least_index, least_index >= zero, least_value);
  if (l.index >= 0) {
    m.least_level = l.value;
    m.least_level_value = l.carried;
    m.least_p = l.index;
  }
  return m;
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
