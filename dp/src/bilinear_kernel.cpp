#include "detail/bilinear_kernel.hpp"

#include <cstring>

// The kernels pass vectors only between inlined functions; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "detail/simd_lanes.hpp"
#include "dpem/dp/simd_clones.hpp"

namespace dpem::dp::detail {

namespace {

using namespace simd;  // NOLINT: the kernel's vocabulary

// Four pairs' next states, costs and feasibility bytes (as one word).
struct Group {
  Vec x0, x1, cost;
  uint32_t feasible;
};

DPEM_LANES_INLINE Group Load(const double* x0, const double* x1, const double* cost,
                             const uint8_t* feasible) {
  Group g;
  std::memcpy(&g.x0, x0, sizeof g.x0);
  std::memcpy(&g.x1, x1, sizeof g.x1);
  std::memcpy(&g.cost, cost, sizeof g.cost);
  std::memcpy(&g.feasible, feasible, sizeof g.feasible);
  return g;
}

// The last count % 4 pairs, padded with pairs the model broke.
DPEM_LANES_INLINE Group LoadTail(const double* x0, const double* x1, const double* cost,
                                 const uint8_t* feasible, int64_t n) {
  double a[4] = {}, b[4] = {}, c[4] = {};
  uint8_t f[4] = {};
  for (int64_t l = 0; l < n; ++l) {
    a[l] = x0[l];
    b[l] = x1[l];
    c[l] = cost[l];
    f[l] = feasible[l];
  }
  return Load(a, b, c, f);
}

// Four pairs' values under the plain rule.
template <bool kFinite>
DPEM_LANES_INLINE Vec PlainLanes4(const BilinearKernelStage& st, Group g) {
  const Vec zero = Splat(0.0), one = Splat(1.0);
  // UsablePair: flagged feasible (pair l's byte is byte l of the word) with a finite cost.
  const Mask byte_of_lane = Mask{0xff, 0xff00, 0xff0000, 0xff000000};
  Mask ok = ((Mask{0, 0, 0, 0} + static_cast<int64_t>(g.feasible)) & byte_of_lane) != 0;
  ok &= (g.cost - g.cost) == zero;
  const Vec x[2] = {g.x0, g.x1};
  for (int i = 0; i < 2; ++i) ok &= (x[i] >= Splat(st.lower[i])) & (x[i] <= Splat(st.upper[i]));
  const Located a = LocateUniform(x[0], st.lo[0], st.inverse_step[0], st.last[0]);
  const Located b = LocateUniform(x[1], st.lo[1], st.inverse_step[1], st.last[1]);
  ok &= a.inside & b.inside;
  const Index node = a.cell + b.cell * st.stride;
  // CornerSum2<2>: the weights as CornerWeight forms them, the corners of positive weight added
  // to 0 in corner order.
  const Vec u0 = one - a.t, u1 = one - b.t;
  const Vec w[4] = {u0 * u1, a.t * u1, u0 * b.t, a.t * b.t};
  const Quads q = LoadQuads(st.j_cells, node);
  const Vec corner[4] = {q.c0, q.c1, q.c2, q.c3};
  Vec jv = zero;
  for (int c = 0; c < 4; ++c) {
    jv = jv + (kFinite || w[c] > zero ? w[c] * corner[c] : zero);  // see CornerSum
  }
  const Vec infeasible = Splat(st.infeasible);
  return ok ? (jv >= infeasible ? infeasible : g.cost + jv) : infeasible;  // PairTotal
}

// The level set's lanes, with fewer steps than NdKernelValues and LevelArrival take and the same
// results where they are used. The model's next states are numbers on the lanes that count (a
// NaN one is not usable), and clamped to the axes they lie on them (the minimizer's setup checks
// each axis's last node), so LocateUniform's test of the axes goes; the clamp maps NaN to lo so
// that every lane reads a cell of the table. Interior (kInterior): every next state of the node
// lies on the grid (checked before the loop), so the clamp and WithOffGrid do nothing and go.
struct LevelConstants {
  Vec lo[2], hi[2], inverse_step[2], scale[2], infeasible;
  Index last_cell[2], stride;
};

// The bilinear corner sum of four lanes' cells, each weight's corner only where it is positive.
// kFinite: every corner of the stage's tables is finite (CellQuads::finite), and then a corner of
// zero weight adds w c = +-0 to a sum that starts at +0 and so is never -0: the sum's bits are the
// same with it as without it, and the test and select per corner go. (An infinite corner of zero
// weight would add NaN.)
// (A function, not a lambda: a lambda's body is not inlined at -O0, and a vector returned by value
// across the ISA boundary of the AVX2 clone comes back in the wrong register.)
template <bool kFinite>
DPEM_LANES_INLINE Vec CornerSum(const Vec (&w)[4], const Mask (&positive)[4], const Quads& q) {
  const Vec corner[4] = {q.c0, q.c1, q.c2, q.c3};
  Vec sum = Splat(0.0);
  for (int c = 0; c < 4; ++c) {
    sum = sum + (kFinite || positive[c] ? w[c] * corner[c] : Splat(0.0));
  }
  return sum;
}

template <bool kInterior, bool kFinite>
DPEM_LANES_INLINE LevelGroup LevelLanes4(const BilinearKernelStage& st, const LevelConstants& k,
                                         Group g) {
  const Vec zero = Splat(0.0), one = Splat(1.0);
  constexpr double kTol = Axis::kEdgeTolerance;
  const Mask byte_of_lane = Mask{0xff, 0xff00, 0xff0000, 0xff000000};
  LevelGroup r;
  r.ok = ((Mask{0, 0, 0, 0} + static_cast<int64_t>(g.feasible)) & byte_of_lane) != 0;
  r.ok &= (g.cost - g.cost) == zero;
  Vec x[2] = {g.x0, g.x1};
  Vec outside = zero;
  if constexpr (!kInterior) {
    r.ok &= (x[0] == x[0]) & (x[1] == x[1]);
    // max(max(-inf, OffGrid 0), OffGrid 1) for numbers, as LevelArrival::At.
    Vec off[2];
    for (int i = 0; i < 2; ++i) {  // OffGrid, from the hoisted constants
      const Vec below = k.lo[i] - x[i], above = x[i] - k.hi[i];
      off[i] = (below < above ? above : below) * k.scale[i];
    }
    outside = Max(off[0], off[1]);
    for (int i = 0; i < 2; ++i) {
      // std::clamp for numbers (a zero's sign aside, which the location does not see); NaN -> lo.
      x[i] = x[i] > k.lo[i] ? x[i] : k.lo[i];
      x[i] = x[i] < k.hi[i] ? x[i] : k.hi[i];
    }
  }
  // LocateUniform for x on the axis: s in [0, last].
  Vec t[2];
  Index cell[2];
  for (int i = 0; i < 2; ++i) {
    const Vec s = (x[i] - k.lo[i]) * k.inverse_step[i];
    Index c = __builtin_convertvector(s, Index);
    c = c > k.last_cell[i] ? k.last_cell[i] : c;
    const Vec f = s - __builtin_convertvector(c, Vec);
    const Vec t0 = f < Splat(kTol) ? zero : f;
    t[i] = f > Splat(1.0 - kTol) ? one : t0;
    cell[i] = c;
  }
  const Index node = cell[0] + cell[1] * k.stride;
  const Vec u0 = one - t[0], u1 = one - t[1];
  const Vec w[4] = {u0 * u1, t[0] * u1, u0 * t[1], t[0] * t[1]};
  Mask positive[4] = {};
  if constexpr (!kFinite) {
    for (int c = 0; c < 4; ++c) positive[c] = w[c] > zero;
  }
  r.jv = CornerSum<kFinite>(w, positive, LoadQuads<8>(st.j_cells, node));
  const Vec vv = CornerSum<kFinite>(w, positive, LoadQuads<8>(st.v_cells, node));
  r.value = g.cost + r.jv;
  r.level = kInterior ? vv : WithOffGrid(vv, outside);
  return r;
}

template <bool kFinite>
DPEM_LANES_INLINE PlainMinimum RunPlain(const BilinearKernelStage& st, const double* x0,
                                        const double* x1, const double* cost,
                                        const uint8_t* feasible, int64_t count) {
  const Vec four = Splat(4.0), n = Splat(static_cast<double>(count));
  PlainLanes m;
  Vec index = Vec{0.0, 1.0, 2.0, 3.0};
  int64_t p = 0;
  for (; p + 4 <= count; p += 4) {
    m.Take(PlainLanes4<kFinite>(st, Load(x0 + p, x1 + p, cost + p, feasible + p)), index);
    index += four;
  }
  if (p < count) {  // the padding is not a pair
    const Vec tail =
        PlainLanes4<kFinite>(st, LoadTail(x0 + p, x1 + p, cost + p, feasible + p, count - p));
    m.Take(index < n ? tail : Splat(kInf), index);
  }
  return m.Result(st.infeasible);
}

// The group of pairs p .. p + 3 (padded past count).
DPEM_LANES_INLINE Group GroupAt(const double* x0, const double* x1, const double* cost,
                                const uint8_t* feasible, int64_t count, int64_t p) {
  if (p + 4 <= count) return Load(x0 + p, x1 + p, cost + p, feasible + p);
  return LoadTail(x0 + p, x1 + p, cost + p, feasible + p, count - p);
}

// A node's pairs for LevelOverPairs.
template <bool kInterior, bool kFinite>
struct LevelPairs {
  const BilinearKernelStage& st;
  const LevelConstants& k;
  const double *x0, *x1, *cost;
  const uint8_t* feasible;
  int64_t count;
  DPEM_LANES_INLINE LevelGroup At(int64_t p) const {
    return LevelLanes4<kInterior, kFinite>(st, k, GroupAt(x0, x1, cost, feasible, count, p));
  }
};

template <bool kInterior, bool kFinite>
DPEM_LANES_INLINE LevelMinimum RunLevel(const BilinearKernelStage& st, const LevelConstants& k,
                                        const double* x0, const double* x1, const double* cost,
                                        const uint8_t* feasible, int64_t count) {
  const LevelPairs<kInterior, kFinite> pairs{st, k, x0, x1, cost, feasible, count};
  return LevelOverPairs(pairs, count, st.infeasible);
}

// Whether every group's next states (the padding's zeros included) lie on both axes.
DPEM_LANES_INLINE bool AllOnGrid(const BilinearKernelStage& st, const double* x0, const double* x1,
                                 const double* cost, const uint8_t* feasible, int64_t count) {
  const Vec lo0 = Splat(st.lo[0]), hi0 = Splat(st.hi[0]);
  const Vec lo1 = Splat(st.lo[1]), hi1 = Splat(st.hi[1]);
  Mask on = Mask{-1, -1, -1, -1};
  for (int64_t p = 0; p < count; p += 4) {
    const Group g = GroupAt(x0, x1, cost, feasible, count, p);
    on &= (g.x0 >= lo0) & (g.x0 <= hi0) & (g.x1 >= lo1) & (g.x1 <= hi1);  // NaN is off
  }
  return (on[0] & on[1] & on[2] & on[3]) != 0;
}

DPEM_SIMD_CLONES PlainMinimum Plain(const BilinearKernelStage& st, const double* x0,
                                    const double* x1, const double* cost, const uint8_t* feasible,
                                    int64_t count) {
  if (st.finite) return RunPlain<true>(st, x0, x1, cost, feasible, count);
  return RunPlain<false>(st, x0, x1, cost, feasible, count);
}

DPEM_SIMD_CLONES LevelMinimum Level(const BilinearKernelStage& st, const double* x0,
                                    const double* x1, const double* cost, const uint8_t* feasible,
                                    int64_t count) {
  LevelConstants k;
  for (int i = 0; i < 2; ++i) {
    k.lo[i] = Splat(st.lo[i]);
    k.hi[i] = Splat(st.hi[i]);
    k.inverse_step[i] = Splat(st.inverse_step[i]);
    k.scale[i] = Splat(st.scale[i]);
    k.last_cell[i] = Index{1, 1, 1, 1} * (st.last[i] - 1);
  }
  k.stride = Index{1, 1, 1, 1} * st.stride;
  k.infeasible = Splat(st.infeasible);
  const bool interior = AllOnGrid(st, x0, x1, cost, feasible, count);
  if (st.finite) {
    return interior ? RunLevel<true, true>(st, k, x0, x1, cost, feasible, count)
                    : RunLevel<false, true>(st, k, x0, x1, cost, feasible, count);
  }
  return interior ? RunLevel<true, false>(st, k, x0, x1, cost, feasible, count)
                  : RunLevel<false, false>(st, k, x0, x1, cost, feasible, count);
}

}  // namespace

PlainMinimum BilinearPlain(const BilinearKernelStage& stage, const double* x0, const double* x1,
                           const double* cost, const uint8_t* feasible, int64_t count) {
  return Plain(stage, x0, x1, cost, feasible, count);
}

LevelMinimum BilinearLevel(const BilinearKernelStage& stage, const double* x0, const double* x1,
                           const double* cost, const uint8_t* feasible, int64_t count) {
  return Level(stage, x0, x1, cost, feasible, count);
}

}  // namespace dpem::dp::detail
