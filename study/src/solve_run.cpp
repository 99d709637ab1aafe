#include "dpem/study/solve_run.hpp"

#include <utility>

#include "dpem/dp/auto_grid.hpp"
#include "dpem/dp/solver.hpp"
#include "dpem/study/assemble.hpp"
#include "dpem/study/run_error.hpp"

namespace dpem::study {

namespace {

// Where the refinement starts when the grids are the problem's defaults.
constexpr int kRefinementStatePoints = 26, kRefinementInputPoints = 11;

void RunLong(const SolveRequest& request, const std::function<void()>& call) {
  if (request.run_long) {
    request.run_long(call);
  } else {
    call();
  }
}

}  // namespace

SolveRun SolveBuiltin(const problems::PowertrainProblem& problem, const models::Cycle& cycle,
                      const SolveRequest& request) {
  SolveRun run;
  run.grids = request.grids;
  if (request.auto_grid > 0.0) {
    dp::RefinementOptions r;
    r.tolerance = request.auto_grid;
    r.initial_state_points =
        request.grids.state_points > 0 ? request.grids.state_points : kRefinementStatePoints;
    r.initial_input_points =
        request.grids.input_points > 0 ? request.grids.input_points : kRefinementInputPoints;
    r.solver = request.options;
    dp::RefinementResult result;
    RunLong(request, [&] {
      result = dp::RefineGrid(
          [&](int state_points, int input_points) {
            return BuildOrThrow(problem, cycle, {state_points, input_points});
          },
          r);
    });
    if (result.status == dp::Status::kInvalidInput) throw RunError(result.message);
    run.refinement_report = result.Report();
    for (auto it = result.levels.rbegin(); it != result.levels.rend(); ++it) {
      if (it->status == dp::Status::kOptimal) {
        run.grids = {it->state_points, it->input_points};
        break;
      }
    }
    run.problem = std::make_shared<const dp::Problem>(BuildOrThrow(problem, cycle, run.grids));
    run.solution = std::move(result.solution);
    if (run.solution.status == dp::Status::kInvalidInput && !result.levels.empty()) {
      run.solution.status = result.levels.back().status;
      run.solution.message = result.levels.back().message;
    }
  } else {
    run.problem =
        request.built != nullptr
            ? request.built
            : std::make_shared<const dp::Problem>(BuildOrThrow(problem, cycle, run.grids));
    RunLong(request, [&] { run.solution = dp::Solve(*run.problem, request.options); });
  }
  run.summary = problems::SummarizeSolution(problem, cycle, *run.problem, run.solution, run.grids);
  run.summary_json = run.summary.ToJson();
  if (request.auto_grid > 0.0)
    run.summary_json["options"]["auto_grid_tolerance"] = request.auto_grid;
  return run;
}

}  // namespace dpem::study
