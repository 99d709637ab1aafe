#include "detail/linear_level_kernel.hpp"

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
  Vec x, cost;
  uint32_t feasible;
};

// The pairs p .. p + 3, padded past count with pairs the model broke, whose next state is `pad`
// (a point of the axis, so that the padding keeps a node interior).
DPEM_LANES_INLINE Group GroupAt(const double* x, const double* cost, const uint8_t* feasible,
                                int64_t count, int64_t p, double pad) {
  Group g;
  if (p + 4 <= count) {
    std::memcpy(&g.x, x + p, sizeof g.x);
    std::memcpy(&g.cost, cost + p, sizeof g.cost);
    std::memcpy(&g.feasible, feasible + p, sizeof g.feasible);
    return g;
  }
  double a[4] = {pad, pad, pad, pad}, c[4] = {};
  uint8_t f[4] = {};
  for (int64_t l = 0; p + l < count; ++l) {
    a[l] = x[p + l];
    c[l] = cost[p + l];
    f[l] = feasible[p + l];
  }
  std::memcpy(&g.x, a, sizeof g.x);
  std::memcpy(&g.cost, c, sizeof g.cost);
  std::memcpy(&g.feasible, f, sizeof g.feasible);
  return g;
}

struct Constants {
  Vec lo, hi, inverse_step, scale, infeasible;
  Index last_cell;
};

// Four pairs' J, value and V, with the steps of the two-state kernel's level set: the next
// states are numbers on the lanes that count (a NaN one is not usable), and clamped to the axis
// they lie on it, so the location's test of the axis goes; the clamp maps NaN to lo so that
// every lane reads a cell. Interior (kInterior): every next state lies on the axis (checked
// before the loop), so the clamp and WithOffGrid do nothing and go. kFinite: see LinearJAndV.
template <bool kNearest, bool kInterior, bool kFinite>
DPEM_LANES_INLINE LevelGroup Lanes(const LinearLevelStage& st, const Constants& k, Group g) {
  const Vec zero = Splat(0.0);
  const Mask byte_of_lane = Mask{0xff, 0xff00, 0xff0000, 0xff000000};
  LevelGroup r;
  r.ok = ((Mask{0, 0, 0, 0} + static_cast<int64_t>(g.feasible)) & byte_of_lane) != 0;
  r.ok &= (g.cost - g.cost) == zero;
  Vec x = g.x;
  Vec outside = zero;
  if constexpr (!kInterior) {
    r.ok &= x == x;
    const Vec below = k.lo - x, above = x - k.hi;  // OffGrid, from the hoisted constants
    outside = (below < above ? above : below) * k.scale;
    // std::clamp for numbers (a zero's sign aside, which the location does not see); NaN -> lo.
    x = x > k.lo ? x : k.lo;
    x = x < k.hi ? x : k.hi;
  }
  const OnAxis at = LocateOnAxis(x, k.lo, k.inverse_step, k.last_cell);
  const JAndV jv = LinearJAndV<kNearest, kFinite>(at.t, LoadQuads(st.cells, at.cell));
  r.jv = jv.j;
  const Vec vv = jv.v;
  r.value = g.cost + r.jv;
  r.level = kInterior ? vv : WithOffGrid(vv, outside);
  return r;
}

// A node's pairs for LevelOverPairs.
template <bool kNearest, bool kInterior, bool kFinite>
struct Pairs {
  const LinearLevelStage& st;
  const Constants& k;
  const double *x, *cost;
  const uint8_t* feasible;
  int64_t count;
  DPEM_LANES_INLINE LevelGroup At(int64_t p) const {
    return Lanes<kNearest, kInterior, kFinite>(st, k, GroupAt(x, cost, feasible, count, p, st.lo));
  }
};

template <bool kNearest, bool kInterior, bool kFinite>
DPEM_LANES_INLINE LevelMinimum Run(const LinearLevelStage& st, const Constants& k, const double* x,
                                   const double* cost, const uint8_t* feasible, int64_t count) {
  const Pairs<kNearest, kInterior, kFinite> pairs{st, k, x, cost, feasible, count};
  return LevelOverPairs(pairs, count, st.infeasible);
}

// Whether every group's next states lie on the axis.
DPEM_LANES_INLINE bool AllOnAxis(const LinearLevelStage& st, const double* x, const double* cost,
                                 const uint8_t* feasible, int64_t count) {
  const Vec lo = Splat(st.lo), hi = Splat(st.hi);
  Mask on = Mask{-1, -1, -1, -1};
  for (int64_t p = 0; p < count; p += 4) {
    const Group g = GroupAt(x, cost, feasible, count, p, st.lo);
    on &= (g.x >= lo) & (g.x <= hi);  // NaN is off
  }
  return (on[0] & on[1] & on[2] & on[3]) != 0;
}

template <bool kNearest, bool kFinite>
DPEM_LANES_INLINE LevelMinimum Choose(const LinearLevelStage& st, const Constants& k,
                                      const double* x, const double* cost, const uint8_t* feasible,
                                      int64_t count) {
  if (AllOnAxis(st, x, cost, feasible, count)) {
    return Run<kNearest, true, kFinite>(st, k, x, cost, feasible, count);
  }
  return Run<kNearest, false, kFinite>(st, k, x, cost, feasible, count);
}

DPEM_SIMD_CLONES LevelMinimum Level(const LinearLevelStage& st, const double* x, const double* cost,
                                    const uint8_t* feasible, int64_t count) {
  Constants k;
  k.lo = Splat(st.lo);
  k.hi = Splat(st.hi);
  k.inverse_step = Splat(st.inverse_step);
  k.scale = Splat(st.scale);
  k.infeasible = Splat(st.infeasible);
  k.last_cell = Index{1, 1, 1, 1} * (st.last - 1);
  if (st.nearest) return Choose<true, false>(st, k, x, cost, feasible, count);
  if (st.finite) return Choose<false, true>(st, k, x, cost, feasible, count);
  return Choose<false, false>(st, k, x, cost, feasible, count);
}

}  // namespace

LevelMinimum LinearLevel(const LinearLevelStage& stage, const double* x, const double* cost,
                         const uint8_t* feasible, int64_t count) {
  return Level(stage, x, cost, feasible, count);
}

}  // namespace dpem::dp::detail
