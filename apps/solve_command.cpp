#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <system_error>

#include "checkpoint_flags.hpp"
#include "commands.hpp"
#include "dpem/dp/distribution.hpp"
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
#include "solve_mpi.hpp"

namespace dpem::cli {

namespace {

// A distributed solve's record: every process's memory and exchanges (the processes' counters
// gathered by a sum of one slot each).
nlohmann::json DistributedRecord(const dp::Solution& solution, dp::Distribution& distribution) {
  const int ranks = distribution.size();
  const auto r = static_cast<std::size_t>(distribution.rank());
  std::vector<int64_t> peak(static_cast<std::size_t>(ranks)), received(peak.size()),
      exchange_ns(peak.size());
  peak[r] = solution.statistics.peak_bytes();
  received[r] = solution.statistics.exchange_bytes;
  exchange_ns[r] = static_cast<int64_t>(solution.statistics.exchange_seconds * 1e9);
  distribution.Sum(peak.data(), ranks);
  distribution.Sum(received.data(), ranks);
  distribution.Sum(exchange_ns.data(), ranks);
  std::vector<double> exchange_s;
  for (int64_t ns : exchange_ns) exchange_s.push_back(static_cast<double>(ns) * 1e-9);
  // The time in the exchanges includes the wait for the slowest process.
  return {{"processes", ranks},
          {"node_slabs", solution.node_slabs},
          {"peak_bytes_per_process", peak},
          {"exchange_bytes_per_process", received},
          {"exchange_time_s_per_process", exchange_s}};
}

std::string MiB(int64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

// The solve, on one process or as one rank of a distributed solve (`distribution` not null):
// every rank checks and solves alike, rank 0 alone prints and writes.
int SolveOnRanks(const SolveFlags& flags, const std::shared_ptr<dp::Distribution>& distribution) {
  const bool writes = distribution == nullptr || distribution->rank() == 0;
  CheckOutput(flags.out, true);
  CheckCheckpointFlags(flags);
  std::unique_ptr<problems::PowertrainProblem> problem = LoadProblem(flags);
  const models::Cycle cycle = LoadCycle(problem->CycleFor(flags.cycle), flags.cycle_vars);
  dp::Options options = MakeOptions(*problem, flags);
  MemoryBudget budget(flags.max_memory);
  budget.CheckBeforeBuild(*problem, cycle, flags, options);
  options.distribution = distribution;
  std::optional<ResultFolder> out;
  if (writes && !flags.out.empty() && !IsMatOutput(flags.out)) out.emplace(flags.out, "solve");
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
  if (distribution && solution.status != dp::Status::kInvalidInput) {
    j["distributed"] = DistributedRecord(solution, *distribution);
    if (!flags.quiet) {
      const auto& peak = j["distributed"]["peak_bytes_per_process"];
      const auto& received = j["distributed"]["exchange_bytes_per_process"];
      std::printf(
          "distributed over %d processes: peak memory %s (process 0) to %s, received %s "
          "(process 0) of the others' tables\n",
          distribution->size(), MiB(peak[0].get<int64_t>()).c_str(),
          MiB(*std::max_element(peak.begin(), peak.end())).c_str(),
          MiB(received[0].get<int64_t>()).c_str());
    }
  }
  if (!flags.checkpoint.empty()) {
    const int resumed = solution.statistics.resumed_stage;
    j["checkpoint"] = {{"file", CheckpointFile(flags)},
                       {"every_stages", options.checkpoint.every_stages},
                       {"resumed_after_stage", resumed >= 0 ? nlohmann::json(resumed) : nullptr},
                       {"written", solution.statistics.checkpoints_written}};
  }
  if (writes && !flags.out.empty() && !out) {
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

}  // namespace

int RunSolve(const SolveFlags& flags) {
  SolveRanks ranks;
  if (ranks.size() == 1) return SolveOnRanks(flags, nullptr);
  SolveFlags quiet = flags;
  quiet.quiet = ranks.rank() != 0 || flags.quiet;
  try {
    return SolveOnRanks(quiet, ranks.distribution());
  } catch (const UsageError&) {
    if (ranks.rank() == 0) throw;
    return kBadInput;  // every rank found the same fault in the input: rank 0 names it
  } catch (const std::exception& e) {
    if (ranks.rank() == 0) throw;  // main prints it, with its exit code
    std::fprintf(stderr, "dpem: process %d: %s\n", ranks.rank(), e.what());
    return kFailure;
  }
}

}  // namespace dpem::cli
