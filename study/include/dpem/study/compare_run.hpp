// A comparison of controllers on a built-in problem as every front end runs it (the command line,
// Python, a sweep's point): which controllers run, and controllers::Compare on the built problem.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dpem/controllers/compare.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::study {

// How a front end names the things a message about the controllers points to.
struct FrontEndTerms {
  std::string controllers_key = "--controllers";        // prefixes a bad name's message
  std::string list_controllers = "`dpem controllers`";  // lists what each controller needs
  std::string solve = "`dpem solve`";                   // gives the DP optimum alone
};

// The controllers a comparison runs: `requested` where given (each must exist and apply to the
// problem), else every one that applies, which must be more than DP alone. RunError otherwise.
std::vector<std::string> ComparedControllers(const controllers::ControllerRegistry& registry,
                                             const problems::PowertrainProblem& problem,
                                             const dp::Problem& dp_problem,
                                             const std::vector<std::string>& requested,
                                             const FrontEndTerms& terms = {});

// controllers::Compare of `names` on the built problem, with the run's DP options and the
// controllers' settings; `check_interrupt` runs between a shooting controller's steps. A bad
// controller parameter becomes RunError; every other outcome is a controller's status, for the
// caller to report.
controllers::Comparison CompareBuiltin(const problems::PowertrainProblem& problem,
                                       const models::Cycle& cycle, const dp::Problem& dp_problem,
                                       const dp::Options& options,
                                       const controllers::ControllerSettings& settings,
                                       const std::vector<std::string>& names,
                                       const controllers::ControllerRegistry& registry,
                                       controllers::SocValuation soc_valuation,
                                       const std::function<void()>& check_interrupt = {});

}  // namespace dpem::study
