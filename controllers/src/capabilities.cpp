#include "dpem/controllers/capabilities.hpp"

#include <algorithm>

namespace dpem::controllers {

namespace {

bool Contains(const std::vector<std::string>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

std::string Join(const std::vector<std::string>& list) {
  std::string s;
  for (const std::string& n : list) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

ProblemCapabilities ProblemCapabilities::Of(const problems::PowertrainProblem& problem,
                                            const dp::Problem& dp_problem) {
  ProblemCapabilities c;
  c.problem = problem.name();
  c.traits = problem.Traits();
  c.states = dp_problem.grid.names();
  c.inputs = dp_problem.inputs.names();
  if (dp_problem.model) c.signals = dp_problem.model->signal_names();
  const problems::EnergyAccounting a = problem.Accounting();
  c.soc_state = a.soc_state;
  c.store_state = a.StoreState();
  c.fuel = a.has_fuel() && a.fuel_lower_heating_value > 0.0 && Contains(c.signals, "fuel_rate");
  return c;
}

bool ProblemCapabilities::HasState(const std::string& name) const { return Contains(states, name); }
bool ProblemCapabilities::HasInput(const std::string& name) const { return Contains(inputs, name); }
bool ProblemCapabilities::HasSignal(const std::string& name) const {
  return Contains(signals, name);
}
bool ProblemCapabilities::HasTrait(const std::string& name) const { return Contains(traits, name); }

std::string ControllerNeeds::Missing(const ProblemCapabilities& offered) const {
  if (soc && offered.soc_state < 0) return "needs a battery SOC among the states";
  if (fuel && !offered.fuel) return "needs a fuel cost (a fuel_rate signal and a heating value)";
  if (store && offered.store_state < 0) return "needs an energy store among the states";
  for (const std::string& t : traits) {
    if (!offered.HasTrait(t)) return "needs the architecture '" + t + "'";
  }
  for (const std::string& s : states) {
    if (!offered.HasState(s)) return "needs the state '" + s + "'";
  }
  if (num_inputs > 0 && static_cast<int>(offered.inputs.size()) != num_inputs) {
    return "needs exactly " + std::to_string(num_inputs) + " input(s), the problem has " +
           std::to_string(offered.inputs.size());
  }
  for (const std::string& u : inputs) {
    if (!offered.HasInput(u)) return "needs the input '" + u + "'";
  }
  for (const std::string& s : signals) {
    if (!offered.HasSignal(s)) return "needs the signal '" + s + "'";
  }
  return "";
}

std::string ControllerNeeds::Describe() const {
  std::vector<std::string> parts;
  if (soc) parts.push_back("battery SOC");
  if (fuel) parts.push_back("fuel");
  if (store) parts.push_back("energy store");
  if (!traits.empty()) parts.push_back("architecture " + Join(traits));
  if (!states.empty()) parts.push_back("states " + Join(states));
  if (num_inputs > 0) parts.push_back(std::to_string(num_inputs) + " input(s)");
  if (!inputs.empty()) parts.push_back("inputs " + Join(inputs));
  if (!signals.empty()) parts.push_back("signals " + Join(signals));
  return parts.empty() ? "any problem" : Join(parts);
}

}  // namespace dpem::controllers
