#include "detail/nd_kernel.hpp"

#include <algorithm>
#include <limits>

#include "detail/multilinear.hpp"
#include "detail/pair_rules.hpp"

namespace dpem::dp::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The node of a discrete state: an exact node is found by one comparison (the common case: the
// model sends a label); anything else goes through the shared rule.
inline int DiscreteNode(const NdKernelAxis& a, double x) {
  if (a.even) {
    const double s = (x - a.lo) * a.inverse_step + 0.5;
    if (s >= 0.0 && s < a.last + 1.0) {
      const int i = static_cast<int>(s);
      if ((*a.axis)[i] == x) return i;
    }
  }
  return DiscreteIndex(*a.axis, x);
}

inline bool LocateContinuous(const NdKernelAxis& a, double x, int* cell, double* t) {
  if (a.uniform) return Axis::LocateUniform(x, a.lo, a.inverse_step, a.last, cell, t);
  return a.axis->Locate(x, cell, t);
}

// C: the number of interpolated states (the corner sum over 2^C corners; with nearest, 0).
template <int C, bool kNearest, bool kLevel>
void Values(const NdKernelStage& st, const double* const* x, const double* cost,
            const uint8_t* feasible, int64_t first, int64_t count, double* values,
            double* levels) {
  const int dims = st.dims;
  const double infeasible = st.infeasible;
  for (int64_t q = 0; q < count; ++q) {
    const int64_t p = first + q;
    const double c = cost[p];
    if (!UsablePair(feasible[p], c)) {
      values[q] = infeasible;
      if constexpr (kLevel) levels[q] = kInf;
      continue;
    }
    // Plain: the hard limits of every state first, as Arrival::At, then the cell.
    bool ok = true;
    if constexpr (!kLevel) {
      for (int i = 0; i < dims; ++i) {
        const double xi = x[i][p];
        if (!(xi >= st.axes[i].lower && xi <= st.axes[i].upper)) ok = false;
      }
      if (!ok) {
        values[q] = infeasible;
        continue;
      }
    }
    // The cell, once for J and V. The level set measures leaving the grid and takes the
    // projection onto it (LevelArrival::At, Arrival::ProjectedAt).
    double outside = -kInf;
    int64_t base = 0;
    double t[C > 0 ? C : 1], u[C > 0 ? C : 1];
    int j = 0;
    for (int i = 0; i < dims; ++i) {
      const NdKernelAxis& a = st.axes[i];
      double xi = x[i][p];
      if constexpr (kLevel) {
        outside = std::max(outside, OffGrid(xi, a.lo, a.hi, a.scale));
        xi = std::clamp(xi, a.lo, a.hi);
      }
      if (a.discrete) {
        const int node = DiscreteNode(a, xi);
        if (node < 0) {
          ok = false;
          break;
        }
        base += node * a.stride;
        continue;
      }
      int cell;
      double ti;
      if (!LocateContinuous(a, xi, &cell, &ti)) {
        ok = false;
        break;
      }
      if constexpr (kNearest) {
        base += (ti > 0.5 ? cell + 1 : cell) * a.stride;
      } else {
        base += cell * a.stride;
        if (j < C) {  // always, by the count of interpolated states
          t[j] = ti;
          u[j] = 1.0 - ti;
        }
        ++j;
      }
    }
    if (!ok) {  // off the grid or a discrete state off its nodes: the interpolators' `outside`
      values[q] = infeasible;
      if constexpr (kLevel) levels[q] = kInf;
      continue;
    }
    if constexpr (kLevel) {
      double jv, vv;
      if constexpr (kNearest) {
        jv = st.table[base];
        vv = st.level[base];
      } else {
        CornerSum2<C>(st.table, st.level, base, st.offsets, t, u, &jv, &vv);
      }
      levels[q] = WithOffGrid(vv, outside);
      values[q] = PairTotal(c, jv, infeasible);
    } else {
      const double jv = kNearest ? st.table[base] : CornerSum<C>(st.table, base, st.offsets, t, u);
      values[q] = PairTotal(c, jv, infeasible);
    }
  }
}

template <bool kNearest, bool kLevel>
void Dispatch(const NdKernelStage& st, const double* const* x, const double* cost,
              const uint8_t* feasible, int64_t first, int64_t count, double* values,
              double* levels) {
  if constexpr (kNearest) {
    Values<0, true, kLevel>(st, x, cost, feasible, first, count, values, levels);
  } else {
    switch (st.continuous) {
      case 0:
        return Values<0, false, kLevel>(st, x, cost, feasible, first, count, values, levels);
      case 1:
        return Values<1, false, kLevel>(st, x, cost, feasible, first, count, values, levels);
      case 2:
        return Values<2, false, kLevel>(st, x, cost, feasible, first, count, values, levels);
      case 3:
        return Values<3, false, kLevel>(st, x, cost, feasible, first, count, values, levels);
      default:
        return Values<4, false, kLevel>(st, x, cost, feasible, first, count, values, levels);
    }
  }
}

}  // namespace

void NdKernelValues(const NdKernelStage& st, const double* const* x_next, const double* cost,
                    const uint8_t* feasible, int64_t first, int64_t count, double* values,
                    double* levels) {
  const bool level = st.level != nullptr;
  if (st.nearest) {
    if (level) return Dispatch<true, true>(st, x_next, cost, feasible, first, count, values, levels);
    return Dispatch<true, false>(st, x_next, cost, feasible, first, count, values, levels);
  }
  if (level) return Dispatch<false, true>(st, x_next, cost, feasible, first, count, values, levels);
  Dispatch<false, false>(st, x_next, cost, feasible, first, count, values, levels);
}

}  // namespace dpem::dp::detail
