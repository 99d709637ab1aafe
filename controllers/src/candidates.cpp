#include "detail/candidates.hpp"

#include <stdexcept>

namespace dpem::controllers::detail {

int64_t CheapestWithEngine(const dp::StageEvaluation& e, int engine_on, bool on) {
  int64_t best = -1;
  for (int64_t i = 0; i < e.size; ++i) {
    if (!e.feasible[static_cast<std::size_t>(i)] || (Signal(e, engine_on, i) > 0.5) != on) {
      continue;
    }
    if (best < 0 || e.cost[static_cast<std::size_t>(i)] < e.cost[static_cast<std::size_t>(best)]) {
      best = i;
    }
  }
  return best;
}

int SignalIndex(const dp::Problem& problem, const std::string& name) {
  const std::vector<std::string> names = problem.model->signal_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int RequireSignal(const dp::Problem& problem, const std::string& name, const std::string& who) {
  const int i = SignalIndex(problem, name);
  if (i < 0) {
    throw std::invalid_argument(who + " needs the model signal '" + name +
                                "', which this problem does not record");
  }
  return i;
}

int64_t ArgMinWeighted(const dp::StageEvaluation& e, const double* value, double weight) {
  int64_t best = -1;
  double best_cost = INFINITY;
  for (int64_t i = 0; i < e.size; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!e.feasible[ui]) continue;
    const double j = e.cost[ui] + weight * value[ui];
    if (std::isfinite(j) && j < best_cost) {
      best_cost = j;
      best = i;
    }
  }
  return best;
}

void SetGridInput(const dp::Problem& problem, int64_t c, double* u) {
  problem.inputs.CombinationValues(c, u);
}

}  // namespace dpem::controllers::detail
