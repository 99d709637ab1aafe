// The figures every solved problem and every controller run reports: fuel, final state,
// electric energy, SOC-corrected fuel, engine starts, time, and the options used.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "dpem/dp/simulate.hpp"
#include "dpem/dp/solution.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

// The layout of summary.json: raised when a key changes meaning or goes (new keys leave it), so
// that readers of stored results can tell what they hold. Every summary.json carries it and the
// dpem version that wrote it (`schema_version`, `dpem_version`).
inline constexpr int kSummarySchemaVersion = 1;

struct Summary {
  std::string controller = "dp";
  std::string problem;
  std::string cycle;
  dp::Status status = dp::Status::kOptimal;
  std::string message;

  double distance_km = 0.0;
  double fuel_kg = 0.0;
  double fuel_l_per_100km = 0.0;
  double initial_soc = 0.0;                                 // NaN without a battery
  double final_soc = 0.0;                                   // NaN without a battery
  std::vector<std::pair<std::string, double>> final_state;  // every state by name
  bool final_state_in_box = false;
  double soc_corrected_fuel_kg = 0.0;
  double soc_corrected_fuel_l_per_100km = 0.0;
  double soc_correction_efficiency = 0.0;
  double electric_energy_kj = 0.0;  // net energy out of the battery terminals, sum P_b h
  int engine_starts = 0;
  // The sum of the stage costs, the DP's objective without the terminal cost, in the model's cost
  // unit (kg of fuel, J of battery losses, ...: EnergyAccounting::cost_name); and the same with
  // the energy store's final deviation valued (for a battery SOC as the SOC-corrected fuel is;
  // a comparison values any store at DP's marginal value).
  double cost = 0.0;
  double corrected_cost = 0.0;
  std::vector<Figure> figures;  // PowertrainProblem::Figures: the problem's own

  double solve_time_s = 0.0;  // backward + forward (a controller: its run time)
  double backward_time_s = 0.0;
  double forward_time_s = 0.0;
  int64_t pairs_evaluated = 0;
  int64_t peak_bytes = 0;
  nlohmann::json options = nlohmann::json::object();

  // The keys of summary.json (see the README).
  nlohmann::json ToJson() const;
  // The status as summary.json and the reports spell it: a causal controller's run that went
  // through the whole cycle is "completed", not "optimal" (only DP's result, with its constraints
  // kept, is an optimum); otherwise dp::ToString.
  std::string StatusName() const;
};

// The fuel and energy figures of a trajectory (status, times and options are left to the caller).
Summary Summarize(const PowertrainProblem& problem, const models::Cycle& cycle,
                  const dp::Problem& dp_problem, const dp::Trajectory& trajectory);

// A DP solution's summary, times, statistics and options included.
Summary SummarizeSolution(const PowertrainProblem& problem, const models::Cycle& cycle,
                          const dp::Problem& dp_problem, const dp::Solution& solution,
                          const GridSettings& grids);

// A controller run's summary.
Summary SummarizeSimulation(const PowertrainProblem& problem, const models::Cycle& cycle,
                            const dp::Problem& dp_problem, const dp::SimulationResult& result,
                            const std::string& controller);

}  // namespace dpem::problems
