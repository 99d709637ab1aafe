// What the 4-wide SIMD kernels of the multi-state fast paths share (nd_shift_kernel.cpp,
// bilinear_kernel.cpp): the lane types, the location on a uniform axis (Axis::LocateUniform lane
// by lane) and the running minimum of the plain rule over groups of four pairs, reduced to what
// PlainMinimum would find pair by pair (each level-set kernel keeps its own, with fewer tests).
// Only for translation units compiled with -Wno-psabi semantics (the vectors pass between inlined
// functions only).
#pragma once

#include <cstdint>
#include <limits>

#include "detail/pair_rules.hpp"
#include "dpem/dp/axis.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace dpem::dp::detail::simd {

using Vec = double __attribute__((vector_size(32)));
using Mask = int64_t __attribute__((vector_size(32)));
using Index = int32_t __attribute__((vector_size(16)));  // converts with one instruction
using Vec2 = double __attribute__((vector_size(16)));

#define DPEM_LANES_INLINE inline __attribute__((always_inline))

inline constexpr double kInf = std::numeric_limits<double>::infinity();

DPEM_LANES_INLINE Vec Splat(double v) { return Vec{v, v, v, v}; }

// Axis::LocateUniform over four values: the cell, the snapped fraction, and whether x lies on the
// axis (cell 0 elsewhere).
struct Located {
  Index cell;
  Vec t;
  Mask inside;
};
DPEM_LANES_INLINE Located LocateUniform(Vec x, double lo, double inverse_step, int last) {
  constexpr double kTol = Axis::kEdgeTolerance;
  const Vec zero = Splat(0.0);
  const Vec s = (x - Splat(lo)) * Splat(inverse_step);
  Located r;
  r.inside = (s >= Splat(-kTol)) & (s <= Splat(last + kTol));
  const Vec s_safe = r.inside ? s : zero;
  Index i = __builtin_convertvector(s_safe, Index);
  const Index last_cell = Index{1, 1, 1, 1} * (last - 1);
  i = i > last_cell ? last_cell : i;
  const Vec f = s_safe - __builtin_convertvector(i, Vec);
  const Vec t0 = f < Splat(kTol) ? zero : f;
  r.t = f > Splat(1.0 - kTol) ? Splat(1.0) : t0;
  r.cell = i;
  return r;
}

// LocateUniform for four values known to lie on the axis (s in [0, last]: clamped to it, which
// the level-set kernels' setup allows), so without its test: the cell and the snapped fraction.
struct OnAxis {
  Index cell;
  Vec t;
};
DPEM_LANES_INLINE OnAxis LocateOnAxis(Vec x, Vec lo, Vec inverse_step, Index last_cell) {
  constexpr double kTol = Axis::kEdgeTolerance;
  const Vec s = (x - lo) * inverse_step;
  Index i = __builtin_convertvector(s, Index);
  i = i > last_cell ? last_cell : i;
  const Vec f = s - __builtin_convertvector(i, Vec);
  const Vec t0 = f < Splat(kTol) ? Splat(0.0) : f;
  return {i, f > Splat(1.0 - kTol) ? Splat(1.0) : t0};
}

DPEM_LANES_INLINE Vec Max(Vec a, Vec b) { return a < b ? b : a; }  // std::max(a, b)

// The four values at each lane's `node` of a table of quads (a quad of 4 doubles every kRecord
// doubles, 32-byte aligned), as four vectors: column i holds each lane's value i.
struct Quads {
  Vec c0, c1, c2, c3;
};
template <int kRecord = 4>
DPEM_LANES_INLINE Quads LoadQuads(const double* table, Index node) {
  Vec q0, q1, q2, q3;
  __builtin_memcpy(&q0, table + kRecord * int64_t{node[0]}, sizeof q0);
  __builtin_memcpy(&q1, table + kRecord * int64_t{node[1]}, sizeof q1);
  __builtin_memcpy(&q2, table + kRecord * int64_t{node[2]}, sizeof q2);
  __builtin_memcpy(&q3, table + kRecord * int64_t{node[3]}, sizeof q3);
  const Vec a = __builtin_shufflevector(q0, q1, 0, 4, 2, 6);
  const Vec b = __builtin_shufflevector(q0, q1, 1, 5, 3, 7);
  const Vec e = __builtin_shufflevector(q2, q3, 0, 4, 2, 6);
  const Vec g = __builtin_shufflevector(q2, q3, 1, 5, 3, 7);
  return {__builtin_shufflevector(a, e, 0, 1, 4, 5), __builtin_shufflevector(b, g, 0, 1, 4, 5),
          __builtin_shufflevector(a, e, 2, 3, 6, 7), __builtin_shufflevector(b, g, 2, 3, 6, 7)};
}

// J and V along one interpolated axis from a cell's quad (J left, J right, V left, V right) at
// fraction t: the nearest node's (kNearest), or CornerSum<1>, 0 + the corners of positive weight
// in corner order. kFinite: every value of the cells is finite, and then a corner of zero weight
// adds w c = +-0 to a sum that starts at +0 and so is never -0: the sum's bits are the same with
// it as without it, so the tests and selects per corner go. (An infinite corner of zero weight
// would add NaN.)
struct JAndV {
  Vec j, v;
};
template <bool kNearest, bool kFinite>
DPEM_LANES_INLINE JAndV LinearJAndV(Vec t, const Quads& q) {
  const Vec zero = Splat(0.0);
  if constexpr (kNearest) {
    const Mask up = t > Splat(0.5);
    return {up ? q.c1 : q.c0, up ? q.c3 : q.c2};
  } else {
    const Vec w0 = Splat(1.0) - t;
    if constexpr (kFinite) return {(zero + w0 * q.c0) + t * q.c1, (zero + w0 * q.c2) + t * q.c3};
    const Mask left = w0 > zero, right = t > zero;
    return {(zero + (left ? w0 * q.c0 : zero)) + (right ? t * q.c1 : zero),
            (zero + (left ? w0 * q.c2 : zero)) + (right ? t * q.c3 : zero)};
  }
}

// WithOffGrid over four values.
DPEM_LANES_INLINE Vec WithOffGrid(Vec v, Vec outside) {
  return outside > Splat(0.0) ? Max(v, outside) : v;
}

// Of the lanes' (value, pair) candidates where `valid`, the least value and among equal ones the
// lowest pair: every lane kept its own first occurrence, so this is the first occurrence overall.
// `carried` is the candidate's other value (the level set's cost at the least V).
struct Pick {
  double value = kInf;
  int64_t index = -1;
  double carried = 0.0;
};
DPEM_LANES_INLINE Pick Least(const Vec& value, const Vec& index, const Mask& valid,
                             const Vec& carried) {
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

// PlainMinimum over groups of four pairs (lane l sees pairs 4 g + l).
struct PlainLanes {
  Vec best = Splat(kInf);  // not the penalty: values above it must compete too
  Vec best_index = Splat(0.0);
  // `value` of pairs `index`; lanes that are not pairs (padding) must hold +inf.
  DPEM_LANES_INLINE void Take(Vec value, Vec index) {
    const Mask better = value < best;
    best = better ? value : best;
    best_index = better ? index : best_index;
  }
  // PlainMinimum takes the first pair whatever its value: a lane that kept nothing holds +inf at
  // pair 0, so that pair 0 is found where no value lies below +inf.
  DPEM_LANES_INLINE PlainMinimum Result(double infeasible) const {
    const Pick p = Least(best, best_index, Mask{-1, -1, -1, -1}, best);
    PlainMinimum m(infeasible, 0);
    m.best = p.value;
    m.best_p = p.index;
    return m;
  }
};

// Four pairs as a level-set kernel gives them: value = cost + J, V and J at the next state, and
// `ok` where the model left the pair usable (all lanes for a kernel that keeps unusable pairs out
// by a NaN cost, which fails every comparison below).
struct LevelGroup {
  Vec value, level, jv;
  Mask ok;
};

// LevelMinimum over pairs 0 .. count - 1 (a multiple of 4, or the last group padded with pairs
// that are not usable), `pairs.At(p)` giving the LevelGroup of pairs p .. p + 3 (always inlined:
// the running minima stay in registers; held in a struct across calls they spilled). Lane l sees
// pairs 4 g + l and keeps its first occurrences, so the lanes' minima reduce to those of the
// pairs in order. NodeMinimizer lets a pair in where it is usable, V < inf and both J and the
// value lie below the infeasible cost. Here: usable and J < infeasible (`in`), and, for the least
// V, value < infeasible; V < least implies V < inf, and for the best value, V <= 0 does and
// value < best (<= infeasible) implies value < infeasible. The least V's value is found again
// only where it is used (no pair with V <= 0), from the same lanes.
template <class Pairs>
DPEM_LANES_INLINE LevelMinimum LevelOverPairs(const Pairs& pairs, int64_t count,
                                              double infeasible) {
  const Vec zero = Splat(0.0), four = Splat(4.0), ceiling = Splat(infeasible);
  Vec best = ceiling, best_index = Splat(-1.0);
  Vec least = Splat(kInf), least_index = Splat(-1.0);
  Vec index = Vec{0.0, 1.0, 2.0, 3.0};
  for (int64_t p = 0; p < count; p += 4) {
    const LevelGroup r = pairs.At(p);
    const Mask in = r.ok & (r.jv < ceiling);
    const Mask lower = in & (r.value < ceiling) & (r.level < least);
    least = lower ? r.level : least;
    least_index = lower ? index : least_index;
    const Mask better = in & (r.level <= zero) & (r.value < best);
    best = better ? r.value : best;
    best_index = better ? index : best_index;
    index += four;
  }
  LevelMinimum m(infeasible, kInf);
  const Pick b = Least(best, best_index, best_index >= zero, best);
  if (b.index >= 0) {
    m.best = b.value;
    m.best_p = b.index;
  }
  const Pick l = Least(least, least_index, least_index >= zero, least);
  if (l.index >= 0) {
    m.least_level = l.value;
    m.least_p = l.index;
    if (m.best_p < 0) m.least_level_value = pairs.At(l.index & ~int64_t{3}).value[l.index & 3];
  }
  return m;
}

}  // namespace dpem::dp::detail::simd

#pragma GCC diagnostic pop
