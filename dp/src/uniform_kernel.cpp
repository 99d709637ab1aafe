#include "detail/uniform_kernel.hpp"

#include <cstring>

// The kernels pass vectors only between inlined functions; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "dpem/dp/axis.hpp"
#include "dpem/dp/simd_clones.hpp"

namespace dpem::dp::detail {

namespace {

using Vec = double __attribute__((vector_size(32)));
using Mask = int64_t __attribute__((vector_size(32)));
using Index = int32_t __attribute__((vector_size(16)));  // converts with one instruction
using Vec2 = double __attribute__((vector_size(16)));
using Offset = uint32_t __attribute__((vector_size(16)));
using Bytes4 = uint8_t __attribute__((vector_size(4)));
constexpr double kTol = Axis::kEdgeTolerance;

inline __attribute__((always_inline)) Vec Splat(double v) { return Vec{v, v, v, v}; }

// One pair, for the lanes that do not fill a vector: the same operations as a lane.
template <bool kLine, bool kNearest>
inline double ScalarValue(const UniformKernelStage& st, double x, double c, uint8_t feasible,
                          bool* defer) {
  *defer = false;
  const double s = (x - st.lo) * st.inverse_step;
  const bool in_bounds = x >= st.lower && x <= st.upper;
  const bool on_axis = s >= -kTol && s <= st.last + kTol;
  const bool usable = feasible != 0 && c - c == 0.0 && in_bounds;
  const double s_safe = on_axis ? s : 0.0;
  int64_t i = static_cast<int64_t>(s_safe);
  i = i > st.last - 1 ? st.last - 1 : i;
  const double f = s_safe - static_cast<double>(i);
  const double t0 = f < kTol ? 0.0 : f;
  const double t = f > 1.0 - kTol ? 1.0 : t0;
  const double j0 = st.table[i], j1 = st.table[i + 1];
  double v;
  if constexpr (kNearest) {
    v = t > 0.5 ? j1 : j0;
  } else {
    const double p0 = t < 1.0 ? (1.0 - t) * j0 : 0.0;
    const double p1 = t > 0.0 ? t * j1 : 0.0;
    v = p0 + p1;
  }
  bool touches = false;
  if constexpr (kLine) {
    touches = !on_axis || i < st.first_clear_cell || i > st.last_clear_cell;
  }
  *defer = kLine && usable && touches;
  return usable && on_axis && v < st.infeasible && !touches ? c + v : st.infeasible;
}

// kShift: `x_next` holds increments, and the next state of pair j is x0 + x_next[j] (the one
// addition a shift model's Evaluate performs), computed here instead of read.
// kPlainCells (UniformKernelStage::plain_cells): no value of J is infinite, NaN or -0. Then the
// corner of zero weight may enter the sum: at t = 0, j0 + 0 j1 = j0 + (+-0) is j0 whatever the
// sign of that zero (j0 is not -0), as j0 + 0 is; at t = 1 likewise for j1. The sum's bits are the
// same, and the tests and selects per corner go.
template <bool kLine, bool kNearest, bool kShift, bool kPlainCells>
inline __attribute__((always_inline)) UniformKernelResult Kernel(
    const UniformKernelStage& st, double x0, const double* __restrict x_next,
    const double* __restrict cost, const uint8_t* __restrict feasible, int64_t count,
    double* __restrict values, uint8_t* __restrict deferred) {
  const Vec origin = Splat(x0);
  const Vec lower = Splat(st.lower), upper = Splat(st.upper), lo = Splat(st.lo);
  const Vec inverse_step = Splat(st.inverse_step), infeasible = Splat(st.infeasible);
  const Vec zero = Splat(0.0), one = Splat(1.0), half = Splat(0.5);
  const Vec low_tol = Splat(-kTol), high_s = Splat(st.last + kTol);
  const Vec snap_low = Splat(kTol), snap_high = Splat(1.0 - kTol);
  const Index first_clear = Index{1, 1, 1, 1} * static_cast<int32_t>(st.first_clear_cell);
  const Index last_clear = Index{1, 1, 1, 1} * static_cast<int32_t>(st.last_clear_cell);
  const Index last_cell = Index{1, 1, 1, 1} * static_cast<int32_t>(st.last - 1);
  // Per lane, the least value so far and its pair (lane l sees pairs j = l mod 4).
  Vec best = Splat(__builtin_inf());  // not the penalty: values above it must compete too
  Vec best_index = Splat(0.0);
  Vec index = Vec{0.0, 1.0, 2.0, 3.0};
  const Vec four = Splat(4.0);
  const double* __restrict cell_pairs = st.cell_pairs;
  Mask any = Mask{0, 0, 0, 0};
  // Little endian: pair j + l's byte is byte l of the word.
  const Mask byte_of_lane = Mask{0xff, 0xff00, 0xff0000, 0xff000000};
  int64_t j = 0;
  for (; j + 4 <= count; j += 4) {
    Vec x, c;
    std::memcpy(&x, x_next + j, sizeof x);
    if constexpr (kShift) x = origin + x;
    std::memcpy(&c, cost + j, sizeof c);
    // The four feasibility bytes as one word, broadcast, each lane testing its own byte.
    uint32_t word;
    std::memcpy(&word, feasible + j, sizeof word);
    const Mask fe = ((Mask{0, 0, 0, 0} + static_cast<int64_t>(word)) & byte_of_lane) != 0;
    const Vec s = (x - lo) * inverse_step;
    const Mask in_bounds = (x >= lower) & (x <= upper);
    const Mask on_axis = (s >= low_tol) & (s <= high_s);
    const Mask usable = fe & ((c - c) == zero) & in_bounds;
    const Vec s_safe = on_axis ? s : zero;
    Index i = __builtin_convertvector(s_safe, Index);
    i = i > last_cell ? last_cell : i;
    const Vec f = s_safe - __builtin_convertvector(i, Vec);
    const Vec t0 = f < snap_low ? zero : f;
    const Vec t = f > snap_high ? one : t0;
    // Each lane's (J[i], J[i + 1]) is one 16-byte load from the interleaved table; two
    // concatenations and two unpacks put them in order.
    // (Offsets doubled in the vector and unsigned: no per-lane scaling or sign extension.)
    const Offset o = reinterpret_cast<Offset>(i + i);
    Vec2 q0, q1, q2, q3;
    std::memcpy(&q0, cell_pairs + o[0], sizeof q0);
    std::memcpy(&q1, cell_pairs + o[1], sizeof q1);
    std::memcpy(&q2, cell_pairs + o[2], sizeof q2);
    std::memcpy(&q3, cell_pairs + o[3], sizeof q3);
    const Vec a = __builtin_shufflevector(q0, q2, 0, 1, 2, 3);
    const Vec b = __builtin_shufflevector(q1, q3, 0, 1, 2, 3);
    const Vec j0 = __builtin_shufflevector(a, b, 0, 4, 2, 6);
    const Vec j1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);
    Vec v;
    if constexpr (kNearest) {
      v = t > half ? j1 : j0;
    } else if constexpr (kPlainCells) {
      v = (one - t) * j0 + t * j1;
    } else {
      const Vec p0 = t < one ? (one - t) * j0 : zero;
      const Vec p1 = t > zero ? t * j1 : zero;
      v = p0 + p1;
    }
    Mask touches = Mask{0, 0, 0, 0};
    if constexpr (kLine) {
      const Index outside = (i < first_clear) | (i > last_clear);
      touches = ~on_axis | __builtin_convertvector(outside, Mask);
    }
    const Mask take = usable & on_axis & (v < infeasible) & ~touches;
    const Vec out = take ? c + v : infeasible;
    // Only the deferred pairs' caller reads the values back.
    if constexpr (kLine) std::memcpy(values + j, &out, sizeof out);
    const Mask better = out < best;
    best = better ? out : best;
    best_index = better ? index : best_index;
    index += four;
    if constexpr (kLine) {
      const Mask defer = usable & touches;
      const Bytes4 flags = __builtin_convertvector(defer & 1, Bytes4);
      std::memcpy(deferred + j, &flags, sizeof flags);
      any |= defer;
    }
  }
  // The lanes' minima: the least value, and among equal ones the lowest pair, which is the first
  // occurrence overall since every lane kept its own first occurrence.
  UniformKernelResult r{__builtin_inf(), 0, (any[0] | any[1] | any[2] | any[3]) != 0};
  bool found = false;
  for (int l = 0; l < 4 && j >= 4; ++l) {
    const auto lane_index = static_cast<int64_t>(best_index[l]);
    if (!found || best[l] < r.best || (best[l] == r.best && lane_index < r.index)) {
      r.best = best[l];
      r.index = lane_index;
      found = true;
    }
  }
  for (; j < count; ++j) {
    bool defer;
    const double x = kShift ? x0 + x_next[j] : x_next[j];
    values[j] = ScalarValue<kLine, kNearest>(st, x, cost[j], feasible[j], &defer);
    if constexpr (kLine) deferred[j] = defer ? 1 : 0;
    r.deferred = r.deferred || defer;
    if (!found || values[j] < r.best) {
      r.best = values[j];
      r.index = j;
      found = true;
    }
  }
  return r;
}

// One clone pair per rule variant: the template's flags become constants in each.
#define DPEM_KERNEL(NAME, LINE, NEAREST, SHIFT, PLAIN_CELLS)                                    \
  DPEM_SIMD_CLONES UniformKernelResult NAME(const UniformKernelStage& st, double x0,            \
                                            const double* x, const double* c, const uint8_t* f, \
                                            int64_t n, double* v, uint8_t* d) {                 \
    return Kernel<LINE, NEAREST, SHIFT, PLAIN_CELLS>(st, x0, x, c, f, n, v, d);                 \
  }
DPEM_KERNEL(KernelPlain, false, false, false, false)
DPEM_KERNEL(KernelPlainCells, false, false, false, true)
DPEM_KERNEL(KernelNearest, false, true, false, false)
DPEM_KERNEL(KernelLine, true, false, false, false)
DPEM_KERNEL(KernelLineCells, true, false, false, true)
DPEM_KERNEL(KernelLineNearest, true, true, false, false)
DPEM_KERNEL(ShiftPlain, false, false, true, false)
DPEM_KERNEL(ShiftPlainCells, false, false, true, true)
DPEM_KERNEL(ShiftNearest, false, true, true, false)
DPEM_KERNEL(ShiftLine, true, false, true, false)
DPEM_KERNEL(ShiftLineCells, true, false, true, true)
DPEM_KERNEL(ShiftLineNearest, true, true, true, false)
#undef DPEM_KERNEL

// A rule variant's kernels, evaluated next states or increments, and the stage's choice among
// them.
using KernelFn = UniformKernelResult (*)(const UniformKernelStage&, double, const double*,
                                         const double*, const uint8_t*, int64_t, double*, uint8_t*);
struct Variants {
  KernelFn line_nearest, line_cells, line, nearest, plain_cells, plain;
};
constexpr Variants kEvaluated{KernelLineNearest, KernelLineCells,  KernelLine,
                              KernelNearest,     KernelPlainCells, KernelPlain};
constexpr Variants kShifted{ShiftLineNearest, ShiftLineCells,  ShiftLine,
                            ShiftNearest,     ShiftPlainCells, ShiftPlain};

KernelFn Choose(const Variants& v, const UniformKernelStage& stage) {
  if (stage.line) return stage.nearest ? v.line_nearest : stage.plain_cells ? v.line_cells : v.line;
  return stage.nearest ? v.nearest : stage.plain_cells ? v.plain_cells : v.plain;
}

}  // namespace

UniformKernelResult UniformValues(const UniformKernelStage& stage, const double* x_next,
                                  const double* cost, const uint8_t* feasible, int64_t count,
                                  double* values, uint8_t* deferred) {
  return Choose(kEvaluated, stage)(stage, 0.0, x_next, cost, feasible, count, values, deferred);
}

UniformKernelResult UniformShiftValues(const UniformKernelStage& stage, double x,
                                       const double* increment, const double* cost,
                                       const uint8_t* feasible, int64_t count, double* values,
                                       uint8_t* deferred) {
  return Choose(kShifted, stage)(stage, x, increment, cost, feasible, count, values, deferred);
}

}  // namespace dpem::dp::detail
