#include <cstdio>
#include <filesystem>
#include <optional>
#include <system_error>

#include "checkpoint_flags.hpp"
#include "commands.hpp"
#include "dpem/dp/auto_grid.hpp"
#include "dpem/dp/solver.hpp"
#include "dpem/problems/output.hpp"
#include "dpem/problems/summary.hpp"
#include "interrupt.hpp"
#include "memory_budget.hpp"
#include "output_files.hpp"
#include "report.hpp"
#include "result_folder.hpp"
#include "run_file.hpp"

namespace dpem::cli {

int RunSolve(const SolveFlags& flags) {
  CheckOutput(flags.out, true);
  CheckCheckpointFlags(flags);
  std::unique_ptr<problems::PowertrainProblem> problem = LoadProblem(flags);
  const models::Cycle cycle = LoadCycle(problem->CycleFor(flags.cycle), flags.cycle_vars);
  dp::Options options = MakeOptions(*problem, flags);
  MemoryBudget budget(flags.max_memory);
  budget.CheckBeforeBuild(*problem, cycle, flags, options);
  std::optional<ResultFolder> out;
  if (!flags.out.empty() && !IsMatOutput(flags.out)) out.emplace(flags.out, "solve");
  problems::GridSettings grids{flags.state_points, flags.input_points};
  dp::Problem dp_problem = BuildOrThrow(*problem, cycle, grids);
  ThrowIfInterrupted("building the problem");
  options.memory_limit_bytes = budget.limit();
  {
    const std::string bad = options.Validate();
    if (!bad.empty()) throw UsageError(bad);
  }
  budget.CheckRun(dp_problem, options, 1);

  dp::Solution solution;
  std::string refinement_report;
  if (flags.auto_grid > 0.0) {
    dp::RefinementOptions r;
    r.tolerance = flags.auto_grid;
    r.initial_state_points = flags.state_points > 0 ? flags.state_points : 26;
    r.initial_input_points = flags.input_points > 0 ? flags.input_points : 11;
    r.solver = options;
    r.solver.progress = CheckSweep;
    dp::RefinementResult result = dp::RefineGrid(
        [&](int state_points, int input_points) {
          return BuildOrThrow(*problem, cycle, {state_points, input_points});
        },
        r);
    if (result.status == dp::Status::kInvalidInput) throw UsageError(result.message);
    refinement_report = result.Report();
    if (!result.levels.empty()) {
      for (auto it = result.levels.rbegin(); it != result.levels.rend(); ++it) {
        if (it->status == dp::Status::kOptimal) {
          grids = {it->state_points, it->input_points};
          break;
        }
      }
    }
    dp_problem = BuildOrThrow(*problem, cycle, grids);
    solution = std::move(result.solution);
    if (solution.status == dp::Status::kInvalidInput && !result.levels.empty()) {
      solution.status = result.levels.back().status;
      solution.message = result.levels.back().message;
    }
    if (!flags.quiet) std::printf("automatic grid refinement\n%s\n", refinement_report.c_str());
  } else {
    Progress progress(!flags.quiet);
    options.progress = [&progress](int done, int total) {
      progress.Update(done, total);
      CheckSweep(done, total);
    };
    SetCheckpoint(flags, *problem, dp_problem, options);
    try {
      solution = dp::Solve(dp_problem, options);
    } catch (const dp::CheckpointError& e) {
      throw UsageError(std::string("--checkpoint: ") + e.what());
    } catch (const Interrupted&) {
      progress.Finish();
      if (!flags.checkpoint.empty()) {
        std::fprintf(stderr, "dpem: the sweep is saved in %s; --resume continues it\n",
                     CheckpointFile(flags).c_str());
      }
      throw;
    }
    progress.Finish();
    if (!flags.quiet && solution.statistics.resumed_stage >= 0) {
      std::printf("resumed the backward sweep from its checkpoint after stage %d\n",
                  solution.statistics.resumed_stage);
    }
  }

  if (solution.status == dp::Status::kTooLarge) throw OutOfMemory(solution.message);
  if (solution.status == dp::Status::kInvalidInput) throw UsageError(solution.message);
  ThrowIfInterrupted("the forward run");
  const problems::Summary summary =
      problems::SummarizeSolution(*problem, cycle, dp_problem, solution, grids);
  if (!flags.quiet) std::fputs(FormatSummary(summary).c_str(), stdout);
  nlohmann::json j = summary.ToJson();
  if (!refinement_report.empty()) j["options"]["auto_grid_tolerance"] = flags.auto_grid;
  if (!flags.checkpoint.empty()) {
    const int resumed = solution.statistics.resumed_stage;
    j["checkpoint"] = {{"file", CheckpointFile(flags)},
                       {"every_stages", options.checkpoint.every_stages},
                       {"resumed_after_stage", resumed >= 0 ? nlohmann::json(resumed) : nullptr},
                       {"written", solution.statistics.checkpoints_written}};
  }
  if (!flags.out.empty() && !out) {
    ThrowIfInterrupted("writing the results");
    WriteSolveMat(flags.out, j, cycle, solution, ParseMatVersion(flags.mat_version));
    if (!flags.quiet) std::printf("wrote %s\n", flags.out.c_str());
  }
  if (out) {
    out->Write("summary.json", j.dump(2) + "\n");
    const bool trajectory = dp::HasTrajectory(solution.status);
    if (trajectory) {
      out->Write("trajectory.csv", problems::TrajectoryCsv(cycle, solution.trajectory));
    }
    RunValues run;
    run.command = "solve";
    run.state_points = grids.state_points;
    run.input_points = grids.input_points;
    out->Write("run.toml",
               ResolvedRunToml(run, *problem, problem->CycleFor(flags.cycle), options, nullptr));
    ThrowIfInterrupted("writing the results");
    out->Commit();
    if (!flags.quiet) {
      std::printf("wrote %s%s\n", (out->out() / "summary.json").c_str(),
                  trajectory ? " and trajectory.csv" : " (no trajectory: the run is infeasible)");
    }
  }
  // The sweep is complete and its results written: its checkpoint has served.
  if (!flags.checkpoint.empty()) {
    std::error_code ec;
    std::filesystem::remove(CheckpointFile(flags), ec);
  }
  if (solution.status == dp::Status::kInfeasible) {
    std::fprintf(stderr, "dpem: infeasible: %s\n", solution.message.c_str());
    return kInfeasible;
  }
  if (solution.status == dp::Status::kFinalConstraintViolated) {
    std::fprintf(stderr, "dpem: final constraint violated: %s\n", solution.message.c_str());
    return kInfeasible;
  }
  return kOptimal;
}

}  // namespace dpem::cli
