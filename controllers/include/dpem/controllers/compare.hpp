// The benchmark comparison (Guzzella & Sciarretta, ch. 7: DP as the yardstick of causal
// strategies): every named controller is prepared by its registry entry and run through the same
// dp::Simulate on the same dp::Problem, and each run is summarized like `dpem solve`'s, with the
// gap of its SOC-corrected fuel to DP's.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dpem/controllers/registry.hpp"
#include "dpem/problems/summary.hpp"

namespace dpem::controllers {

struct ComparedController {
  std::string name;
  std::string description;
  // The run's figures (solve_time_s: preparation and run together; backward_time_s: DP's
  // backward sweep, 0 for the others). A preparation that failed
  // (DP infeasible) or a run that stopped has the status kInfeasible and its message.
  problems::Summary summary;
  // 100 (F - F_dp) / F_dp with F the SOC-corrected fuel (without a battery SOC: the fuel or the
  // cost with the store's deviation valued); NaN without a completed DP run.
  double gap_to_dp_percent = std::numeric_limits<double>::quiet_NaN();
  double setup_seconds = 0.0;
  double run_seconds = 0.0;
  std::string note;
  nlohmann::json details = nlohmann::json::object();
  // The run's trajectory with the controller's own columns (equivalence factor, co-state);
  // empty when the run did not complete.
  dp::Trajectory trajectory;

  bool completed() const { return summary.status == dp::Status::kOptimal; }
  // summary.json's keys (see problems::Summary::ToJson) and name, gap_to_dp_percent,
  // setup_time_s, run_time_s, note, details.
  nlohmann::json ToJson() const;
};

// How the comparison values a controller's final SOC deviation (the SOC-corrected fuel).
enum class SocValuation {
  // At DP's own marginal value of SOC, -dJ_0/dSOC (soc_value.hpp), when DP is among the
  // controllers and gives one; otherwise as kFixed. A fixed efficiency that is lower than the
  // powertrain's marginal one over-credits a controller that ends high and could rank it above DP.
  kDp,
  // At the problem's fixed correction efficiency, as `dpem solve` does.
  kFixed,
};

struct CompareOptions {
  SocValuation soc_valuation = SocValuation::kDp;
};

struct Comparison {
  std::string problem;
  std::string cycle;
  double distance_km = 0.0;
  std::vector<ComparedController> controllers;
  // The SOC valuation used: "dp" (with the value and the efficiency it implies) or "fixed".
  std::string soc_valuation = "fixed";
  double soc_value_kg_per_soc = std::numeric_limits<double>::quiet_NaN();
  double soc_correction_efficiency = std::numeric_limits<double>::quiet_NaN();
  // The energy store's state name ("" without one) and the value DP's cost-to-go gives it, in
  // cost per unit of the state (for a battery SOC: soc_value_kg_per_soc); NaN when not valued.
  std::string store;
  double store_value_per_unit = std::numeric_limits<double>::quiet_NaN();
  // How reports name the cost: has_fuel, liquid_fuel, cost_name, cost_unit, cost_unit_size, as
  // the problem's EnergyAccounting; soc: the store is a battery SOC.
  problems::EnergyAccounting accounting;
  bool soc = false;

  // The controller of that name, or null.
  const ComparedController* Find(const std::string& name) const;
  bool AllCompleted() const;
  // {problem, cycle, distance_km, soc_valuation, soc_value_kg_per_soc,
  // soc_correction_efficiency, store, store_value_per_unit, controllers: [...]}.
  nlohmann::json ToJson() const;
  // The table the command line prints: fuel (kg, l/100 km; hydrogen kg/100 km), final SOC,
  // SOC-corrected fuel, gap to DP, engine starts, time; without a fuel, the cost in its unit, the
  // store's final state and the cost with its deviation valued; then one note per controller.
  std::string Table() const;
};

// Prepares and runs the named controllers in order (DP first is usual but not required). The
// context's dp_problem, cycle, problem and capabilities must be set (MakeContext). Throws
// std::invalid_argument when a name is unknown, does not apply (ControllerRegistry::Check) or its
// parameters are bad.
Comparison Compare(const ControllerContext& context, const std::vector<std::string>& names,
                   const ControllerRegistry& registry = BuiltinControllers(),
                   const CompareOptions& options = {});

// The context for a ready-made problem: its capabilities, the plant from it (when it has a
// battery SOC), the DP options and the controllers' settings (a registry's DefaultSettings(),
// perhaps loaded from a file). The pointers must outlive the comparison.
ControllerContext MakeContext(const problems::PowertrainProblem& problem,
                              const models::Cycle& cycle, const dp::Problem& dp_problem,
                              const dp::Options& dp_options, ControllerSettings settings);

}  // namespace dpem::controllers
