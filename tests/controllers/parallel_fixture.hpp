// The parallel HEV on a built-in cycle, ready for the controllers (one thread: tests share the
// machine with builds).
#pragma once

#include <string>

#include "dpem/controllers/compare.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/problems/parallel_hev.hpp"

namespace dpem::controllers::testing {

struct ParallelCase {
  problems::ParallelHevProblem problem;
  models::Cycle cycle;
  dp::Problem dp_problem;
  Plant plant;
  dp::Options options;

  // (The parameters by reference, never defaulted: GCC 12 warns falsely about a defaulted
  // parameter struct.)
  ParallelCase(const std::string& cycle_name, problems::GridSettings grids,
               const problems::ParallelHevParams& params)
      : problem(params), cycle(models::BuiltinCycle(cycle_name)) {
    dp_problem = problem.Build(cycle, grids);
    plant = MakePlant(problem, dp_problem);
    options = problem.DefaultOptions();
    options.num_threads = 1;
  }

  explicit ParallelCase(const std::string& cycle_name, problems::GridSettings grids = {})
      : ParallelCase(cycle_name, grids, Defaults()) {}

  static const problems::ParallelHevParams& Defaults() {
    static const problems::ParallelHevParams defaults;
    return defaults;
  }

  // The built-in controllers' default settings, or the given ones.
  ControllerContext Context() const {
    return MakeContext(problem, cycle, dp_problem, options, BuiltinControllers().DefaultSettings());
  }
  ControllerContext Context(const ControllerSettings& settings) const {
    return MakeContext(problem, cycle, dp_problem, options, settings);
  }
  ProblemCapabilities Capabilities() const { return ProblemCapabilities::Of(problem, dp_problem); }
};

}  // namespace dpem::controllers::testing
