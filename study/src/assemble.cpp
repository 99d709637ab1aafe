#include "dpem/study/assemble.hpp"

#include <utility>
#include <vector>

#include "dpem/models/cycle_registry.hpp"
#include "dpem/models/data_error.hpp"
#include "dpem/study/run_error.hpp"

#ifdef DPEM_HAVE_SDP
#include "dpem/sdp/compare_entry.hpp"
#endif

namespace dpem::study {

models::Cycle LoadCycle(const std::string& spec, const std::string& mat_vars) {
  try {
    const models::MatCycleVariables vars =
        mat_vars.empty() ? models::MatCycleVariables{}
                         : models::ParseMatCycleVariables(mat_vars, "--cycle-vars: ");
    return models::LoadCycle(spec, vars);
  } catch (const models::DataError& e) {
    throw RunError(e.what());
  }
}

dp::Problem BuildOrThrow(const problems::PowertrainProblem& problem, const models::Cycle& cycle,
                         const problems::GridSettings& grids) {
  try {
    return problem.Build(cycle, grids);
  } catch (const base::ConfigError& e) {
    throw RunError(e.what());
  } catch (const models::DataError& e) {
    throw RunError(e.what());
  }
}

controllers::ControllerRegistry CompareRegistry(const std::string& train_cycles) {
  std::vector<models::Cycle> training;
  for (const std::string& name : controllers::SplitNames(train_cycles)) {
    training.push_back(LoadCycle(name));
  }
  return CompareRegistry(std::move(training), train_cycles, "--train-cycles");
}

controllers::ControllerRegistry CompareRegistry(std::vector<models::Cycle> training,
                                                const std::string& names,
                                                const std::string& option) {
#ifdef DPEM_HAVE_SDP
  (void)option;
  return sdp::ControllersWithSdp(std::move(training), names);
#else
  (void)names;
  if (!training.empty()) {
    throw RunError(option +
                   ": this dpem was built without SuiteSparse, so without the stochastic DP "
                   "(sdp)");
  }
  return controllers::BuiltinControllers();
#endif
}

controllers::ControllerRegistry RunFileRegistry() {
#ifdef DPEM_HAVE_SDP
  return sdp::ControllersWithSdp();
#else
  return controllers::BuiltinControllers();
#endif
}

}  // namespace dpem::study
