#include "dpem/study/compare_run.hpp"

#include <stdexcept>

#include "dpem/controllers/capabilities.hpp"
#include "dpem/study/run_error.hpp"

namespace dpem::study {

namespace ctl = controllers;

std::vector<std::string> ComparedControllers(const ctl::ControllerRegistry& registry,
                                             const problems::PowertrainProblem& problem,
                                             const dp::Problem& dp_problem,
                                             const std::vector<std::string>& requested,
                                             const FrontEndTerms& terms) {
  // Which controllers apply is known once the problem is built (its states and signals).
  const ctl::ProblemCapabilities offered = ctl::ProblemCapabilities::Of(problem, dp_problem);
  if (requested.empty()) {
    std::vector<std::string> names = registry.NamesFor(offered);
    if (names.size() < 2) {
      throw RunError("no causal controller applies to problem '" + problem.name() + "' (" +
                     terms.list_controllers + " lists what each needs); " + terms.solve +
                     " gives its DP optimum and figures");
    }
    return names;
  }
  if (const std::string bad = registry.Check(requested, offered); !bad.empty()) {
    throw RunError(terms.controllers_key + ": " + bad);
  }
  return requested;
}

ctl::Comparison CompareBuiltin(const problems::PowertrainProblem& problem,
                               const models::Cycle& cycle, const dp::Problem& dp_problem,
                               const dp::Options& options, const ctl::ControllerSettings& settings,
                               const std::vector<std::string>& names,
                               const ctl::ControllerRegistry& registry,
                               ctl::SocValuation soc_valuation,
                               const std::function<void()>& check_interrupt) {
  try {
    ctl::ControllerContext context =
        ctl::MakeContext(problem, cycle, dp_problem, options, settings);
    context.check_interrupt = check_interrupt;
    ctl::CompareOptions compare_options;
    compare_options.soc_valuation = soc_valuation;
    return ctl::Compare(context, names, registry, compare_options);
  } catch (const std::invalid_argument& e) {
    throw RunError(e.what());
  }
}

}  // namespace dpem::study
