// The minimum over the inputs at one state: J_k(x) = min_u [ g_k(x, u) + J_k+1(f_k(x, u)) ], with
// the level set's rule where it applies. Shared by both sweeps and the re-optimizing forward run,
// so that all of them choose alike, bitwise.
#pragma once

#include <cmath>
#include <cstdint>

#include "detail/arrival.hpp"
#include "detail/level_set.hpp"
#include "detail/nd_minimizer.hpp"
#include "detail/nd_shift.hpp"
#include "detail/pair_rules.hpp"
#include "detail/uniform_minimizer_1d.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/policy_table.hpp"
#include "dpem/dp/problem.hpp"

namespace dpem::dp::detail {

struct NodeResult {
  double cost_to_go = 0.0;
  // Level set: min over the inputs of V_k+1 at the next state (+inf where no input is feasible).
  double level = 0.0;
  uint32_t combination = PolicyTable::kInfeasible;  // the chosen input, relative to `first`
};

// Holds scratch space: one copy per thread.
class NodeMinimizer {
 public:
  NodeMinimizer(const Problem& problem, const Options& options)
      : level_set_(options.boundary == Boundary::kLevelSet),
        arrival_(problem, options, !level_set_),
        level_(problem, options),
        uniform_(problem, options),
        nd_(problem, options) {}

  // Prepares for next states at stage k_next. `cost_table` is J_k_next, `level_table` V_k_next
  // (level set only), `line` the boundary lines of k_next (boundary line only).
  void SetStage(int k_next, const double* cost_table, const double* level_table,
                const LineStage* line) {
    arrival_.SetStage(k_next, cost_table, line);
    if (level_set_) level_.SetStage(k_next, level_table);
    uniform_.SetStage(k_next, cost_table, line);
    nd_.SetStage(k_next, cost_table, level_table);
  }

  double infeasible() const { return arrival_.infeasible(); }
  const Arrival& arrival() const { return arrival_; }
  bool level_set() const { return level_set_; }
  const LevelArrival& level() const { return level_; }

  // The minimum over the pairs first .. first + count - 1 (one state, all its inputs). Ties go to
  // the lowest pair.
  //
  // Plain rule: the least stage cost plus cost-to-go; infeasible when no pair is.
  // Level-set rule (Elbert et al. 2013): the least cost among the pairs whose next state has
  // V <= 0; where there is none, the pair of least V, whose cost is kept so that the cost-to-go
  // stays finite beyond the edge of the feasible set and interpolates smoothly across it.
  NodeResult Minimize(const double* const* x_next, const double* cost, const uint8_t* feasible,
                      int64_t first, int64_t count) const {
    if (uniform_.active())
      return FromUniform(uniform_.Minimize(x_next[0], cost, feasible, first, count));
    if (nd_.active()) return MinimizeNd(x_next, cost, feasible, first, count);
    if (!level_set_) {
      PlainMinimum m(arrival_.infeasible(), first);
      for (int64_t p = first; p < first + count; ++p) {
        m.Take(p, first, arrival_.PairValue(x_next, cost, feasible, p));
      }
      return FromPlain(m, first);
    }
    LevelMinimum m(arrival_.infeasible(), LevelArrival::kInf);
    for (int64_t p = first; p < first + count; ++p) {
      if (!UsablePair(feasible[p], cost[p])) continue;  // broken by the model
      const double v = level_.At(x_next, p);
      if (!(v < LevelArrival::kInf)) continue;
      const double value = arrival_.PairValue(x_next, cost, feasible, p);
      if (!(value < arrival_.infeasible())) continue;
      m.Take(p, v, value);
    }
    return FromLevel(m, first);
  }

  // Minimize on the N-dimensional kernel's pair values: the same rules over the same values.
  NodeResult MinimizeNd(const double* const* x_next, const double* cost, const uint8_t* feasible,
                        int64_t first, int64_t count) const {
    if (nd_.one_state_level()) {
      return FromLevel(nd_.OneStateLevelMinimum(x_next[0], cost, feasible, first, count), 0);
    }
    if (nd_.bilinear()) {
      if (level_set_) return FromLevel(nd_.BilinearLevel(x_next, cost, feasible, first, count), 0);
      return FromPlain(nd_.BilinearPlain(x_next, cost, feasible, first, count), 0);
    }
    nd_.Evaluate(x_next, cost, feasible, first, count);
    const double* values = nd_.values();
    if (!level_set_) {
      PlainMinimum m(arrival_.infeasible(), first);
      for (int64_t j = 0; j < count; ++j) m.Take(first + j, first, values[j]);
      return FromPlain(m, first);
    }
    const double* levels = nd_.levels();
    LevelMinimum m(arrival_.infeasible(), LevelArrival::kInf);
    for (int64_t j = 0; j < count; ++j) {
      if (!(levels[j] < LevelArrival::kInf)) continue;
      if (!(values[j] < arrival_.infeasible())) continue;
      m.Take(first + j, levels[j], values[j]);
    }
    return FromLevel(m, first);
  }

  // The node's result from the plain rule's minimum over pairs first .. .
  NodeResult FromPlain(const PlainMinimum& m, int64_t first) const {
    NodeResult r;
    const bool ok = m.best < arrival_.infeasible();
    r.cost_to_go = m.best;
    r.level = ok ? 0.0 : LevelArrival::kInf;
    r.combination = ok ? static_cast<uint32_t>(m.best_p - first) : PolicyTable::kInfeasible;
    return r;
  }

  // The node's result from the level-set rule's minimum over pairs first .. .
  NodeResult FromLevel(const LevelMinimum& m, int64_t first) const {
    NodeResult r;
    r.level = m.least_level;
    if (m.best_p >= 0) {
      r.cost_to_go = m.best;
      r.combination = static_cast<uint32_t>(m.best_p - first);
    } else if (m.least_p >= 0) {
      r.cost_to_go = m.least_level_value;
      r.combination = static_cast<uint32_t>(m.least_p - first);
    } else {
      r.cost_to_go = arrival_.infeasible();
    }
    return r;
  }

  // Minimize at grid node `node` of a stage that `shift` prepared (Model::StateShift), from the
  // node's continuous value x.
  NodeResult MinimizeNdShift(const NdShift& shift, int64_t node, double x) const {
    if (shift.level_set()) return FromLevel(shift.MinimizeLevel(node, x), 0);
    return FromPlain(shift.MinimizePlain(node, x), 0);
  }

  // Whether the fast path (one uniform state, no level set) applies at the stage set last, so
  // that MinimizeShift may be used.
  bool fast_path() const { return uniform_.active(); }

  // Minimize for a shift model's stage (Model::StateIncrement): from state x, combination j goes
  // to x + increment[j] with cost[j] and feasible[j]. Only where fast_path().
  NodeResult MinimizeShift(double x, const double* increment, const double* cost,
                           const uint8_t* feasible, int64_t count) const {
    return FromUniform(uniform_.MinimizeShift(x, increment, cost, feasible, count));
  }

 private:
  NodeResult FromUniform(const UniformMinimizer1D::Result& m) const {
    NodeResult r;
    const bool ok = m.value < arrival_.infeasible();
    r.cost_to_go = m.value;
    r.level = ok ? 0.0 : LevelArrival::kInf;
    r.combination = ok ? static_cast<uint32_t>(m.index) : PolicyTable::kInfeasible;
    return r;
  }

  bool level_set_;
  Arrival arrival_;
  LevelArrival level_;
  UniformMinimizer1D uniform_;  // the fast path where it applies
  NdMinimizer nd_;              // the N-dimensional fast path where it applies
};

}  // namespace dpem::dp::detail
