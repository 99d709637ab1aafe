#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <system_error>

#include "checkpoint_flags.hpp"
#include "commands.hpp"
#include "dpem/dp/solver.hpp"
#include "dpem/problems/output.hpp"
#include "dpem/problems/summary.hpp"
#include "dpem/study/solve_run.hpp"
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
  study::SolveRequest request;
  request.grids = {flags.state_points, flags.input_points};
  request.auto_grid = flags.auto_grid;
  request.built = std::make_shared<const dp::Problem>(BuildOrThrow(*problem, cycle, request.grids));
  ThrowIfInterrupted("building the problem");
  options.memory_limit_bytes = budget.limit();
  {
    const std::string bad = options.Validate();
    if (!bad.empty()) throw UsageError(bad);
  }
  budget.CheckRun(*request.built, options, 1);

  // A refinement's solves only check for an interrupt; a single solve shows its progress, may
  // keep a checkpoint, and says where the checkpoint is when interrupted.
  std::optional<Progress> progress;
  if (flags.auto_grid > 0.0) {
    options.progress = CheckSweep;
  } else {
    progress.emplace(!flags.quiet);
    options.progress = [&progress](int done, int total) {
      progress->Update(done, total);
      CheckSweep(done, total);
    };
    SetCheckpoint(flags, *problem, *request.built, options);
    request.run_long = [&](const std::function<void()>& call) {
      try {
        call();
      } catch (const dp::CheckpointError& e) {
        throw UsageError(std::string("--checkpoint: ") + e.what());
      } catch (const Interrupted&) {
        progress->Finish();
        if (!flags.checkpoint.empty()) {
          std::fprintf(stderr, "dpem: the sweep is saved in %s; --resume continues it\n",
                       CheckpointFile(flags).c_str());
        }
        throw;
      }
      progress->Finish();
    };
  }
  request.options = options;
  study::SolveRun solved = study::SolveBuiltin(*problem, cycle, request);
  const dp::Solution& solution = solved.solution;
  const problems::GridSettings& grids = solved.grids;
  if (!flags.quiet && !solved.refinement_report.empty()) {
    std::printf("automatic grid refinement\n%s\n", solved.refinement_report.c_str());
  }
  if (!flags.quiet && solution.statistics.resumed_stage >= 0) {
    std::printf("resumed the backward sweep from its checkpoint after stage %d\n",
                solution.statistics.resumed_stage);
  }

  if (solution.status == dp::Status::kTooLarge) throw OutOfMemory(solution.message);
  if (solution.status == dp::Status::kInvalidInput) throw UsageError(solution.message);
  ThrowIfInterrupted("the forward run");
  if (!flags.quiet) std::fputs(FormatSummary(solved.summary).c_str(), stdout);
  nlohmann::json& j = solved.summary_json;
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
