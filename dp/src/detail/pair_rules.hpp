// The solver's per-pair rules and minimum rules, each defined once: the general code (Arrival,
// LevelArrival, NodeMinimizer) and the fast kernels call these, so that a change of rule is made
// in one place and every path keeps choosing alike, bitwise.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dpem/dp/axis.hpp"

namespace dpem::dp::detail {

// Whether the model left pair p usable: flagged feasible, with a finite stage cost.
inline bool UsablePair(uint8_t feasible, double cost) {
  return feasible != 0 && std::isfinite(cost);
}

// A pair's value from its stage cost and the cost-to-go j of its next state.
inline double PairTotal(double cost, double j, double infeasible) {
  return j >= infeasible ? infeasible : cost + j;
}

// Level set: how far x lies beyond the grid's [lo, hi] along one state, in units of the grid's
// span (scale = 1 / span); positive outside.
inline double OffGrid(double x, double lo, double hi, double scale) {
  return std::max(lo - x, x - hi) * scale;
}

// Level set: OffGrid's scale of one state, 1 / its grid's span (1 for a one-point axis), so that
// states of different units weigh alike in the maximum.
inline double OffGridScale(const Axis& axis) {
  const double span = axis.hi() - axis.lo();
  return span > 0.0 ? 1.0 / span : 1.0;
}

// Level set: V at a next state from V at its projection onto the grid and the largest OffGrid.
inline double WithOffGrid(double v, double outside) {
  return outside > 0.0 ? std::max(v, outside) : v;
}

// The node of a discrete state's value x: the node it lies on (within Axis::kEdgeTolerance, as
// Axis::Locate snaps), or -1 when x lies off the nodes, which makes the pair infeasible.
inline int DiscreteIndex(const Axis& axis, double x) {
  int cell;
  double t;
  if (!axis.Locate(x, &cell, &t)) return -1;
  if (t == 0.0) return cell;
  if (t == 1.0) return cell + 1;
  return -1;
}

// The plain rule: the least value, ties to the first pair; the first pair is taken whatever its
// value, so that a state without a feasible pair reports the first.
struct PlainMinimum {
  double best;
  int64_t best_p;

  PlainMinimum(double infeasible, int64_t first) : best(infeasible), best_p(first) {}
  void Take(int64_t p, int64_t first, double value) {
    if (p == first || value < best) {
      best = value;
      best_p = p;
    }
  }
};

// The level-set rule (Elbert et al. 2013), over the pairs with a usable value and V < inf: the
// least cost among the pairs whose next state has V <= 0; where there is none, the pair of least
// V, whose cost is kept so that the cost-to-go stays finite beyond the edge of the feasible set
// and interpolates smoothly across it. Ties go to the first pair.
struct LevelMinimum {
  double best;
  int64_t best_p = -1;
  double least_level;
  double least_level_value;
  int64_t least_p = -1;

  LevelMinimum(double infeasible, double level_inf)
      : best(infeasible), least_level(level_inf), least_level_value(infeasible) {}
  void Take(int64_t p, double level, double value) {
    if (level < least_level) {
      least_level = level;
      least_level_value = value;
      least_p = p;
    }
    if (level <= 0.0 && value < best) {
      best = value;
      best_p = p;
    }
  }
};

}  // namespace dpem::dp::detail
