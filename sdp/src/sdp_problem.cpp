#include "dpem/sdp/sdp_problem.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dpem/dp/available_memory.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::sdp {

std::string SdpSettings::Validate() const {
  std::ostringstream e;
  if (grids.state_points != 0 && grids.state_points < 2) {
    e << "SdpSettings.grids.state_points: expected 0 (the problem's default) or at least 2, got "
      << grids.state_points;
    return e.str();
  }
  if (grids.input_points < 0) {
    e << "SdpSettings.grids.input_points: expected 0 or a positive count, got "
      << grids.input_points;
    return e.str();
  }
  if (criterion != Criterion::kDiscounted && criterion != Criterion::kAverage) {
    return "SdpSettings.criterion: expected kDiscounted or kAverage";
  }
  if (criterion == Criterion::kDiscounted && !(discount > 0.0 && discount < 1.0)) {
    e << "SdpSettings.discount: expected a value in (0, 1), got " << discount;
    return e.str();
  }
  if (!std::isnan(soc_target) && !std::isfinite(soc_target))
    return "SdpSettings.soc_target: not finite";
  if (!std::isnan(soc_value) && !std::isfinite(soc_value))
    return "SdpSettings.soc_value: not finite";
  if (!(soc_quadratic >= 0.0) || !std::isfinite(soc_quadratic)) {
    e << "SdpSettings.soc_quadratic: expected a finite value >= 0, got " << soc_quadratic;
    return e.str();
  }
  if (!(infeasible_cost > 0.0) || !std::isfinite(infeasible_cost)) {
    e << "SdpSettings.infeasible_cost: expected a finite positive cost, got " << infeasible_cost;
    return e.str();
  }
  if (memory_limit_bytes < 0)
    return "SdpSettings.memory_limit_bytes: expected 0 or a positive count";
  return "";
}

double SdpProblem::TerminalValue(double soc) const {
  const double d = soc - settings.soc_target;
  return -settings.soc_value * d + settings.soc_quadratic * d * d;
}

int64_t EstimateMdpBytes(int64_t num_states, int64_t num_inputs) {
  // Per action: cost, label, next offset and two interpolation entries; per state: an offset.
  const int64_t per_action = 8 + 4 + 8 + 2 * (4 + 8);
  return num_states * (8 + num_inputs * per_action);
}

SdpProblem BuildSdpProblem(dp::Problem stages, DriverModel driver, const SdpSettings& settings,
                           double default_soc_value, double default_soc_target) {
  const auto start = std::chrono::steady_clock::now();
  std::string bad = settings.Validate();
  if (bad.empty()) bad = stages.Validate();
  if (!bad.empty()) throw std::invalid_argument(bad);
  if (stages.grid.dims() != 1) {
    throw std::invalid_argument(
        "BuildSdpProblem: the problem must have one state (the SOC), it has " +
        std::to_string(stages.grid.dims()));
  }
  if (stages.num_stages != driver.num_states()) {
    throw std::invalid_argument("BuildSdpProblem: " + std::to_string(stages.num_stages) +
                                " stages for " + std::to_string(driver.num_states()) +
                                " driver states");
  }
  SdpProblem sp;
  sp.settings = settings;
  if (std::isnan(sp.settings.soc_value)) sp.settings.soc_value = default_soc_value;
  if (std::isnan(sp.settings.soc_target)) sp.settings.soc_target = default_soc_target;
  if (!std::isfinite(sp.settings.soc_value) || !std::isfinite(sp.settings.soc_target)) {
    throw std::invalid_argument(
        "BuildSdpProblem: the default soc_value and soc_target must be finite");
  }
  sp.stages = std::move(stages);
  sp.driver = std::move(driver);

  const dp::Axis& axis = sp.stages.grid.axis(0);
  const int n_nodes = axis.size();
  const int n_driver = sp.driver.num_states();
  const int64_t n_inputs = sp.stages.inputs.num_combinations();
  const int64_t n_states = static_cast<int64_t>(n_nodes) * n_driver;
  const int64_t estimate = EstimateMdpBytes(n_states, n_inputs);
  const int64_t limit = dp::MemoryLimitBytes(settings.memory_limit_bytes);
  if (estimate > limit) {
    std::ostringstream e;
    e << "the SDP of " << n_nodes << " SOC points x " << n_driver << " driver states x " << n_inputs
      << " inputs would need up to " << static_cast<double>(estimate) / 1e6
      << " MB, above the limit of " << static_cast<double>(limit) / 1e6 << " MB";
    throw std::length_error(e.str());
  }

  FactoredMdp& mdp = sp.mdp;
  mdp.criterion = sp.settings.criterion;
  mdp.discount = sp.settings.discount;
  mdp.num_nodes = n_nodes;
  mdp.chain = sp.driver.chain().transition();
  mdp.Reserve(n_states, n_states * n_inputs / 2, n_states * n_inputs);
  const bool discounted = mdp.criterion == Criterion::kDiscounted;
  const double end_weight = discounted ? 1.0 - mdp.discount : 0.0;

  dp::StageEvaluator evaluator(sp.stages);
  int32_t nodes[2];
  double weights[2];
  for (int s = 0; s < n_driver; ++s) {
    bool any = false;
    for (int i = 0; i < n_nodes; ++i) {
      const double x[] = {axis[i]};
      const dp::StageEvaluation& e = evaluator.EvaluateGrid(s, x);
      const int64_t first = mdp.num_actions();
      for (int64_t c = 0; c < e.size; ++c) {
        if (!e.feasible[static_cast<std::size_t>(c)]) continue;
        const double next = e.x_next[0][static_cast<std::size_t>(c)];
        int cell;
        double t;
        if (!axis.Locate(next, &cell, &t)) {
          // The evaluator's bound tolerance admitted it: it lies on an end node.
          cell = next <= axis.lo() ? 0 : std::max(0, n_nodes - 2);
          t = next <= axis.lo() || n_nodes == 1 ? 0.0 : 1.0;
        }
        int count = 0;
        if (t < 1.0) {
          nodes[count] = cell;
          weights[count++] = 1.0 - t;
        }
        if (t > 0.0) {
          nodes[count] = cell + 1;
          weights[count++] = t;
        }
        const double cost =
            e.cost[static_cast<std::size_t>(c)] + end_weight * sp.TerminalValue(next);
        // Inputs that do exactly the same (every split at standstill) are one action.
        const int64_t last = mdp.num_actions() - 1;
        if (last >= first && mdp.action_cost[static_cast<std::size_t>(last)] == cost) {
          const int64_t b = mdp.next_begin[static_cast<std::size_t>(last)];
          const int64_t len = mdp.next_begin[static_cast<std::size_t>(last) + 1] - b;
          bool same = len == count;
          for (int j = 0; same && j < count; ++j) {
            same = mdp.next_node[static_cast<std::size_t>(b + j)] == nodes[j] &&
                   mdp.next_weight[static_cast<std::size_t>(b + j)] == weights[j];
          }
          if (same) continue;
        }
        mdp.AddAction(cost, static_cast<int32_t>(c), std::span<const int32_t>(nodes, count),
                      std::span<const double>(weights, count));
      }
      if (mdp.num_actions() == first) {
        const int32_t stay[] = {i};
        const double one[] = {1.0};
        mdp.AddAction(sp.settings.infeasible_cost + end_weight * sp.TerminalValue(axis[i]), -1,
                      stay, one);
        ++sp.stalled_states;
      } else {
        any = true;
      }
      mdp.EndState();
    }
    if (!any) ++sp.infeasible_driver_states;
  }
  sp.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return sp;
}

SdpProblem BuildSdpProblem(const problems::ParallelHevProblem& problem, DriverModel driver,
                           const SdpSettings& settings) {
  dp::Problem stages =
      problem.BuildStages(driver.Speeds(), driver.Accelerations(), driver.Grades(), settings.grids);
  const problems::EnergyAccounting a = problem.Accounting();
  const double value =
      a.battery_energy_per_soc / (a.soc_correction_efficiency * a.fuel_lower_heating_value);
  const double target = problem.params().soc.initial;
  return BuildSdpProblem(std::move(stages), std::move(driver), settings, value, target);
}

}  // namespace dpem::sdp
