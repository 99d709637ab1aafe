#include "detail/nd_kernel.hpp"

// The kernels pass vectors only between inlined functions; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include <algorithm>
#include <limits>

#include "detail/multilinear.hpp"
#include "detail/pair_rules.hpp"
#include "dpem/dp/simd_clones.hpp"

namespace dpem::dp::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The node of a discrete state: an exact node is found by one comparison (the common case: the
// model sends a label); anything else goes through the shared rule.
inline int DiscreteNode(const NdKernelAxis& a, const double* labels, double x) {
  if (a.even) {
    const double s = (x - a.lo) * a.inverse_step + 0.5;
    if (s >= 0.0 && s < a.last + 1.0) {
      const int i = static_cast<int>(s);
      if (labels[i] == x) return i;
    }
  }
  return DiscreteIndex(*a.axis, x);
}

// One state over the block: its part of the cell's base index and, interpolated, its fraction.
// The passes run state by state in state order, so the level set's off-grid maximum is taken in
// the order of LevelArrival::At. Each pass has its axis' constants hoisted and, on a uniform
// axis, no branch, so that it vectorizes.
#define DPEM_INLINE inline __attribute__((always_inline))

template <bool kNearest, bool kLevel>
DPEM_INLINE void AxisPass(const NdKernelAxis& a, const double* __restrict x, int64_t count,
                          int64_t* __restrict base, double* __restrict t,
                          uint8_t* __restrict rejected, double* __restrict outside,
                          uint8_t* __restrict miss) {
  const double lo = a.lo, hi = a.hi, scale = a.scale, inverse_step = a.inverse_step;
  const int last = a.last;
  const int64_t stride = a.stride;
  if (a.discrete) {
    const double* labels = a.axis->points().data();
    if (a.even) {
      // Branch-free over the block: the label guessed by arithmetic and checked; t[q] marks the
      // pairs whose value is not exactly the guessed label, settled by the shared rule after.
      const double top = a.last + 1.0;
      bool any_miss = false;
      for (int64_t q = 0; q < count; ++q) {
        double xi = x[q];
        if constexpr (kLevel) {
          outside[q] = std::max(outside[q], OffGrid(xi, lo, hi, scale));
          xi = std::clamp(xi, lo, hi);
        }
        const double s = (xi - lo) * inverse_step + 0.5;
        const bool in = s >= 0.0 && s < top;
        const int i = static_cast<int>(in ? s : 0.0);
        const bool hit = in && labels[i] == xi;
        base[q] += (hit ? i : 0) * stride;
        any_miss |= !hit;
        miss[q] = !hit;
      }
      if (!any_miss) return;
      for (int64_t q = 0; q < count; ++q) {
        if (!miss[q]) continue;
        double xi = x[q];
        if constexpr (kLevel) xi = std::clamp(xi, lo, hi);
        const int node = DiscreteIndex(*a.axis, xi);
        rejected[q] |= node < 0;
        base[q] += (node < 0 ? 0 : node) * stride;
      }
      return;
    }
    for (int64_t q = 0; q < count; ++q) {
      double xi = x[q];
      if constexpr (kLevel) {
        outside[q] = std::max(outside[q], OffGrid(xi, lo, hi, scale));
        xi = std::clamp(xi, lo, hi);
      }
      const int node = DiscreteNode(a, labels, xi);
      rejected[q] |= node < 0;
      base[q] += (node < 0 ? 0 : node) * stride;
    }
    return;
  }
  // The two ways of locating, each in a loop of its own.
  auto pass = [&](auto locate) {
    for (int64_t q = 0; q < count; ++q) {
      double xi = x[q];
      if constexpr (kLevel) {
        outside[q] = std::max(outside[q], OffGrid(xi, lo, hi, scale));
        xi = std::clamp(xi, lo, hi);
      }
      int cell = 0;
      double ti = 0.0;
      const bool inside = locate(xi, &cell, &ti);
      rejected[q] |= !inside;
      if constexpr (kNearest) {
        base[q] += (ti > 0.5 ? cell + 1 : cell) * stride;
      } else {
        base[q] += cell * stride;
        t[q] = ti;
      }
    }
  };
  if (a.uniform) {
    pass([&](double xi, int* cell, double* ti) {
      return Axis::LocateUniform(xi, lo, inverse_step, last, cell, ti);
    });
  } else {
    const Axis& axis = *a.axis;
    pass([&](double xi, int* cell, double* ti) { return axis.Locate(xi, cell, ti); });
  }
}

// C: the number of interpolated states (the corner sum over 2^C corners; with nearest, 0).
template <int C, bool kNearest, bool kLevel>
DPEM_INLINE void Values(const NdKernelStage& st, const double* const* x, const double* cost,
                        const uint8_t* feasible, int64_t first, int64_t count,
                        const NdKernelScratch& w, double* values, double* levels) {
  const double infeasible = st.infeasible;
  int64_t* base = w.base;
  uint8_t* rejected = w.rejected;
  double* outside = w.outside;
  for (int64_t q = 0; q < count; ++q) {
    rejected[q] = !UsablePair(feasible[first + q], cost[first + q]);
    base[q] = 0;
    if constexpr (kLevel) outside[q] = -kInf;
  }
  if constexpr (!kLevel) {
    // Arrival::At's hard limits of the next stage.
    for (int i = 0; i < st.dims; ++i) {
      const double lower = st.axes[i].lower, upper = st.axes[i].upper;
      const double* xi = x[i] + first;
      for (int64_t q = 0; q < count; ++q) rejected[q] |= !(xi[q] >= lower && xi[q] <= upper);
    }
  }
  int j = 0;
  for (int i = 0; i < st.dims; ++i) {
    const NdKernelAxis& a = st.axes[i];
    double* t = a.discrete || kNearest ? nullptr : w.t[j++];
    AxisPass<kNearest, kLevel>(a, x[i] + first, count, base, t, rejected, outside, w.miss);
  }
  // The corner sums: J, and V in the same cell with the same weights.
  const double* table = st.table;
  const double* level = st.level;
  for (int64_t q = 0; q < count; ++q) {
    if (rejected[q]) {  // a broken pair, off the grid, a discrete state off its labels
      values[q] = infeasible;
      if constexpr (kLevel) levels[q] = kInf;
      continue;
    }
    double t[C > 0 ? C : 1], u[C > 0 ? C : 1];
    for (int c = 0; c < C; ++c) {
      t[c] = w.t[c][q];
      u[c] = 1.0 - t[c];
    }
    const int64_t b = base[q];
    double jv, vv = 0.0;
    if constexpr (kNearest) {
      jv = table[b];
      if constexpr (kLevel) vv = level[b];
    } else if constexpr (kLevel) {
      CornerSum2<C>(table, level, b, st.offsets, t, u, &jv, &vv);
    } else {
      jv = CornerSum<C>(table, b, st.offsets, t, u);
    }
    if constexpr (kLevel) levels[q] = WithOffGrid(vv, outside[q]);
    values[q] = PairTotal(cost[first + q], jv, infeasible);
  }
}

template <bool kNearest, bool kLevel>
DPEM_INLINE void Dispatch(const NdKernelStage& st, const double* const* x, const double* cost,
                          const uint8_t* feasible, int64_t first, int64_t count,
                          const NdKernelScratch& w, double* values, double* levels) {
  if constexpr (kNearest) {
    Values<0, true, kLevel>(st, x, cost, feasible, first, count, w, values, levels);
  } else {
    switch (st.continuous) {
      case 0:
        return Values<0, false, kLevel>(st, x, cost, feasible, first, count, w, values, levels);
      case 1:
        return Values<1, false, kLevel>(st, x, cost, feasible, first, count, w, values, levels);
      case 2:
        return Values<2, false, kLevel>(st, x, cost, feasible, first, count, w, values, levels);
      case 3:
        return Values<3, false, kLevel>(st, x, cost, feasible, first, count, w, values, levels);
      default:
        return Values<4, false, kLevel>(st, x, cost, feasible, first, count, w, values, levels);
    }
  }
}

}  // namespace

// Compiled for AVX-512, AVX2 and the baseline, chosen at load time (DPEM_SIMD_CLONES, as the
// 1-state kernel): wider vectors for the axis passes. No clone contracts a * b + c, so every
// clone rounds every operation alike and results do not depend on the clone.
DPEM_SIMD_CLONES void NdKernelValues(const NdKernelStage& st, const double* const* x_next,
                                     const double* cost, const uint8_t* feasible, int64_t first,
                                     int64_t count, const NdKernelScratch& scratch, double* values,
                                     double* levels) {
  const bool level = st.level != nullptr;
  if (st.nearest) {
    if (level) {
      return Dispatch<true, true>(st, x_next, cost, feasible, first, count, scratch, values,
                                  levels);
    }
    return Dispatch<true, false>(st, x_next, cost, feasible, first, count, scratch, values, levels);
  }
  if (level) {
    return Dispatch<false, true>(st, x_next, cost, feasible, first, count, scratch, values, levels);
  }
  Dispatch<false, false>(st, x_next, cost, feasible, first, count, scratch, values, levels);
}

}  // namespace dpem::dp::detail
