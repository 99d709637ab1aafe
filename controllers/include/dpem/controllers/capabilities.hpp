// Which controllers apply to a problem is decided by what the problem offers, not by its name: a
// controller states what it needs (a battery SOC, a fuel, an energy store, named states, inputs
// and signals, an architecture trait) and the comparison checks that against what the problem
// on its cycle has. A new problem with the signals of a parallel HEV and its trait gets the
// parallel rules; a new controller names what it reads and applies wherever that is found.
#pragma once

#include <string>
#include <vector>

#include "dpem/dp/problem.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::controllers {

// What a problem on a cycle offers its controllers.
struct ProblemCapabilities {
  std::string problem;               // the name, for messages
  std::vector<std::string> traits;   // PowertrainProblem::Traits (problems/traits.hpp)
  std::vector<std::string> states;   // dp state names
  std::vector<std::string> inputs;   // dp input names
  std::vector<std::string> signals;  // the model's signal names
  int soc_state = -1;                // the battery SOC among the states (EnergyAccounting)
  int store_state = -1;  // the energy store among the states (EnergyAccounting::StoreState)
  bool fuel = false;     // the cost is a fuel's mass (EnergyAccounting::has_fuel)

  // From a ready-made problem and its dp::Problem on a cycle.
  static ProblemCapabilities Of(const problems::PowertrainProblem& problem,
                                const dp::Problem& dp_problem);
  bool HasState(const std::string& name) const;
  bool HasInput(const std::string& name) const;
  bool HasSignal(const std::string& name) const;
  bool HasTrait(const std::string& name) const;
};

// What a controller needs of a problem.
struct ControllerNeeds {
  bool soc = false;    // a battery SOC state
  bool fuel = false;   // a fuel cost (heating value) to weigh against the battery
  bool store = false;  // an energy store state
  std::vector<std::string> traits;
  std::vector<std::string> states;   // by name
  std::vector<std::string> inputs;   // by name
  std::vector<std::string> signals;  // by name
  int num_inputs = 0;                // exactly this many inputs; 0: any

  // "" when the problem offers everything; else what it lacks, first missing first ("needs a
  // battery SOC state", "needs the signal 'dcdc_power'").
  std::string Missing(const ProblemCapabilities& offered) const;
  // What it needs, for listings: "battery SOC, fuel, signals engine_on, battery_power"; "any
  // problem" when it needs nothing.
  std::string Describe() const;
};

}  // namespace dpem::controllers
