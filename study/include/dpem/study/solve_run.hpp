// A solve of a built-in problem as every front end runs it (the command line, Python, a sweep's
// point): on the grids asked for, or on those an automatic grid refinement chose, with the
// summary that summary.json holds. One place for the refinement's defaults (26 x 11), its choice
// of grids and the status it reports, which the front ends had each written out.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/dp/solution.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/problems/summary.hpp"

namespace dpem::study {

struct SolveRequest {
  problems::GridSettings grids;  // 0: the problem's defaults (and 26 x 11 to start a refinement)
  dp::Options options;           // as the run resolved them
  double auto_grid = 0.0;        // > 0: refine the grids to this relative tolerance first
  // The problem already built on `grids` (the caller's, for its memory and checkpoint checks);
  // null to build it here.
  std::shared_ptr<const dp::Problem> built;
  // Runs the long calls (the solve, the refinement): `call()` by default; Python releases its
  // lock around it, the command line turns the solver's exceptions into its own.
  std::function<void(const std::function<void()>& call)> run_long;
};

struct SolveRun {
  problems::GridSettings grids;                // the grids of the solution
  std::shared_ptr<const dp::Problem> problem;  // built on them
  dp::Solution solution;
  std::string refinement_report;  // the refinement's table of levels; empty without one
  problems::Summary summary;
  // summary.ToJson(), with the refinement's tolerance under options.auto_grid_tolerance.
  nlohmann::json summary_json;
};

// The solve of `request` on `cycle`. With a refinement, the grids are those of the finest level
// that was optimal (the starting ones if none was), and the solution's status and message are
// the last level's where the refinement gave none. RunError where the refinement ends in
// invalid input (its options, or a level's problem: its message); every other outcome is the
// solution's status, for the caller to report.
SolveRun SolveBuiltin(const problems::PowertrainProblem& problem, const models::Cycle& cycle,
                      const SolveRequest& request);

}  // namespace dpem::study
