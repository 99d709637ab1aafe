#include "detail/bilinear_kernel.hpp"

#include <cstring>

// The kernels pass vectors only between inlined functions; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "detail/simd_lanes.hpp"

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

struct Lanes {
  Vec value, level;
  Mask take;  // level set: the pairs NodeMinimizer lets into LevelMinimum
};

template <bool kLevel>
DPEM_LANES_INLINE Lanes PairLanes(const BilinearKernelStage& st, Group g) {
  const Vec zero = Splat(0.0), one = Splat(1.0);
  // UsablePair: flagged feasible (pair l's byte is byte l of the word) with a finite cost.
  const Mask byte_of_lane = Mask{0xff, 0xff00, 0xff0000, 0xff000000};
  Mask ok = ((Mask{0, 0, 0, 0} + static_cast<int64_t>(g.feasible)) & byte_of_lane) != 0;
  ok &= (g.cost - g.cost) == zero;
  Vec outside = Splat(-kInf);
  Vec x[2] = {g.x0, g.x1};
  for (int i = 0; i < 2; ++i) {
    if constexpr (kLevel) {
      outside = Max(outside, OffGrid(x[i], st.lo[i], st.hi[i], st.scale[i]));
      x[i] = Clamp(x[i], st.lo[i], st.hi[i]);
    } else {
      ok &= (x[i] >= Splat(st.lower[i])) & (x[i] <= Splat(st.upper[i]));
    }
  }
  const Located a = LocateUniform(x[0], st.lo[0], st.inverse_step[0], st.last[0]);
  const Located b = LocateUniform(x[1], st.lo[1], st.inverse_step[1], st.last[1]);
  ok &= a.inside & b.inside;
  const Index node = a.cell + b.cell * st.stride;
  // CornerSum2<2>: the weights as CornerWeight forms them, the corners of positive weight added
  // to 0 in corner order.
  const Vec u0 = one - a.t, u1 = one - b.t;
  const Vec w[4] = {u0 * u1, a.t * u1, u0 * b.t, a.t * b.t};
  auto corner_sum = [&](const Quads& q) {
    const Vec corner[4] = {q.c0, q.c1, q.c2, q.c3};
    Vec sum = zero;
    for (int c = 0; c < 4; ++c) sum = sum + (w[c] > zero ? w[c] * corner[c] : zero);
    return sum;
  };
  const Vec jv = corner_sum(LoadQuads(st.j_cells, node));
  const Vec infeasible = Splat(st.infeasible);
  Lanes r;
  if constexpr (kLevel) {
    const Vec vv = corner_sum(LoadQuads(st.v_cells, node));
    // PairTotal is cost + jv where it lies below the infeasible cost, the only pairs taken.
    r.value = g.cost + jv;
    r.level = WithOffGrid(vv, outside);
    r.take = ok & (r.level < Splat(kInf)) & (jv < infeasible) & (r.value < infeasible);
  } else {
    r.value = ok ? (jv >= infeasible ? infeasible : g.cost + jv) : infeasible;  // PairTotal
  }
  return r;
}

template <bool kLevel, class Minimum>
DPEM_LANES_INLINE void Run(const BilinearKernelStage& st, const double* x0, const double* x1,
                           const double* cost, const uint8_t* feasible, int64_t count, Minimum* m) {
  const Vec four = Splat(4.0), n = Splat(static_cast<double>(count));
  Vec index = Vec{0.0, 1.0, 2.0, 3.0};
  auto take = [&](const Group& g) {
    const Lanes r = PairLanes<kLevel>(st, g);
    if constexpr (kLevel) {
      m->Take(r.take, r.level, r.value, index);
    } else {
      m->Take(index < n ? r.value : Splat(kInf), index);  // the padding is not a pair
    }
    index += four;
  };
  int64_t p = 0;
  for (; p + 4 <= count; p += 4) take(Load(x0 + p, x1 + p, cost + p, feasible + p));
  if (p < count) take(LoadTail(x0 + p, x1 + p, cost + p, feasible + p, count - p));
}

#define DPEM_KERNEL_CLONES __attribute__((target_clones("avx2", "default")))

DPEM_KERNEL_CLONES PlainMinimum Plain(const BilinearKernelStage& st, const double* x0,
                                      const double* x1, const double* cost, const uint8_t* feasible,
                                      int64_t count) {
  PlainLanes m;
  Run<false>(st, x0, x1, cost, feasible, count, &m);
  return m.Result(st.infeasible);
}

DPEM_KERNEL_CLONES LevelMinimum Level(const BilinearKernelStage& st, const double* x0,
                                      const double* x1, const double* cost, const uint8_t* feasible,
                                      int64_t count) {
  LevelLanes m(st.infeasible);
  Run<true>(st, x0, x1, cost, feasible, count, &m);
  return m.Result();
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
