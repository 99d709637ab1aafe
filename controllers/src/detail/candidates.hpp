// Choosing among the candidates of one stage (the evaluator's answers for every input of the
// grid at the present state): by a weighted cost (ECMS, PMP) or by how close a signal comes to a
// target (the rules). Nothing here allocates.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "dpem/dp/problem.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::controllers::detail {

// Signal `s` of candidate i.
inline double Signal(const dp::StageEvaluation& e, int s, int64_t i) {
  return e.signals[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)];
}

// The cheapest feasible candidate whose engine_on signal is `on`, -1 if there is none.
int64_t CheapestWithEngine(const dp::StageEvaluation& e, int engine_on, bool on);

// Index of a named signal of the problem's model, or -1.
int SignalIndex(const dp::Problem& problem, const std::string& name);
// The same; throws std::invalid_argument naming the controller and the missing signal.
int RequireSignal(const dp::Problem& problem, const std::string& name, const std::string& who);

// The feasible candidate of least cost[i] + weight * value[i], ties to the lowest index; -1 when
// none is feasible. Candidates with a non-finite value are skipped.
int64_t ArgMinWeighted(const dp::StageEvaluation& e, const double* value, double weight);

// The feasible candidate for which `accept(i)` holds whose signal comes closest to `target`;
// among equally close ones the cheapest, then the lowest index. -1 when there is none.
template <class Accept>
int64_t ClosestToTarget(const dp::StageEvaluation& e, int signal, double target, Accept accept) {
  int64_t best = -1;
  double best_distance = INFINITY, best_cost = INFINITY;
  const double* values = e.signals[static_cast<std::size_t>(signal)].data();
  for (int64_t i = 0; i < e.size; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!e.feasible[ui] || !std::isfinite(values[ui]) || !accept(i)) continue;
    const double distance = std::abs(values[ui] - target);
    // Grid rounding makes equal distances differ in the last bits: treat those as ties.
    const double slack = 1e-9 * (1.0 + std::abs(target));
    if (distance < best_distance - slack ||
        (distance <= best_distance + slack && e.cost[ui] < best_cost)) {
      best = i;
      best_distance = std::min(distance, best_distance);
      best_cost = e.cost[ui];
    }
  }
  return best;
}

// The feasible candidate for which `accept(i)` holds that minimizes the signal; ties to the
// cheapest. -1 when there is none.
template <class Accept>
int64_t ArgMinSignal(const dp::StageEvaluation& e, int signal, Accept accept) {
  int64_t best = -1;
  double best_value = INFINITY, best_cost = INFINITY;
  const double* values = e.signals[static_cast<std::size_t>(signal)].data();
  for (int64_t i = 0; i < e.size; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!e.feasible[ui] || !std::isfinite(values[ui]) || !accept(i)) continue;
    const double slack = 1e-9 * (1.0 + std::abs(values[ui]));
    if (values[ui] < best_value - slack ||
        (values[ui] <= best_value + slack && e.cost[ui] < best_cost)) {
      best = i;
      best_value = std::min(values[ui], best_value);
      best_cost = e.cost[ui];
    }
  }
  return best;
}

// Writes the input values of grid combination `c` to u.
void SetGridInput(const dp::Problem& problem, int64_t c, double* u);

}  // namespace dpem::controllers::detail
