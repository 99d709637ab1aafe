#include "sdp_command.hpp"

#include <cstdio>
#include <optional>

#include "cli.hpp"
#include "commands.hpp"
#include "dpem/problems/powertrain_problem.hpp"

#ifdef DPEM_HAVE_SDP
#include <stdexcept>

#include "dpem/problems/output.hpp"
#include "dpem/sdp/output.hpp"
#include "dpem/study/run_file.hpp"
#include "dpem/study/sdp_run.hpp"
#include "interrupt.hpp"
#include "memory_budget.hpp"
#include "output_files.hpp"
#include "report.hpp"
#include "result_folder.hpp"
#endif

namespace dpem::cli {

void AddSdpFlags(CLI::App* cmd, SdpFlags& f) {
  study::SdpRequest& r = f.request;
  cmd->add_option("problem", f.problem, "the problem (stochastic DP supports: parallel)")
      ->required()
      ->check(CLI::IsMember(dpem::problems::ProblemNames()));
  cmd->add_option("--train-cycles", r.train_cycles,
                  "comma-separated cycles the driver model is estimated from (names, data: paths, "
                  "CSV or MAT files)")
      ->capture_default_str();
  cmd->add_option("--cycle", r.cycle, "run the policy on this cycle and summarize the run");
  cmd->add_option("--config", f.config, "a TOML file with the problem's parameters");
  cmd->add_option("--state-points", r.grids.state_points, "SOC grid points of the SDP")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  cmd->add_option("--input-points", r.grids.input_points, "torque-split points (0: the problem's)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--method", r.method, "policy iteration or value iteration")
      ->check(CLI::IsMember(study::kSdpMethods))
      ->capture_default_str();
  cmd->add_option("--criterion", r.criterion,
                  "discounted (a trip of random length) or average cost")
      ->check(CLI::IsMember(study::kSdpCriteria))
      ->capture_default_str();
  cmd->add_option("--discount", r.discount, "probability that the trip goes on for another step")
      ->check(CLI::Range(1e-6, 1.0 - 1e-12))
      ->capture_default_str();
  cmd->add_option("--linear-solver", r.linear_solver, "policy evaluation")
      ->check(CLI::IsMember(study::kSdpLinearSolvers))
      ->capture_default_str();
  cmd->add_option("--backend", r.backend, "value iteration on hand-written loops or GraphBLAS")
      ->check(CLI::IsMember(study::kSdpBackends))
      ->capture_default_str();
  cmd->add_option("--tolerance", r.tolerance,
                  "value iteration's bound on the error of the values (kg)")
      ->check(CLI::Range(1e-15, 1.0))
      ->capture_default_str();
  cmd->add_option("--soc-value", r.soc_value,
                  "fuel worth of a unit of SOC at the end of a trip (kg); default: the problem's "
                  "SOC correction")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--soc-value-from-dp", r.soc_value_from_dp,
                "value charge at DP's marginal value on the training cycles (-dJ0/dSOC) instead of "
                "the SOC correction: the policy then ends near its initial SOC like DP");
  cmd->add_option("--soc-quadratic", r.soc_quadratic,
                  "pull towards the initial SOC at the end of a trip (kg per unit SOC squared)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--feature", r.feature,
                  "driver state: speed and acceleration, or speed and wheel power")
      ->check(CLI::IsMember(study::kSdpFeatures))
      ->capture_default_str();
  cmd->add_option("--speed-step", r.speed_step, "width of the speed bins (m/s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--acceleration-step", r.acceleration_step,
                  "width of the acceleration bins (m/s^2)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--power-step", r.power_step, "width of the wheel-power bins (W)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--mode", r.mode, "controller: one-step lookahead on the values, or the table")
      ->check(CLI::IsMember(study::kSdpModes))
      ->capture_default_str();
  cmd->add_option("--threads", r.threads, "threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--out", f.out,
                  "write policy.csv, driver_states.csv, transitions.csv, statistics.json, run.toml "
                  "(and with --cycle summary.json, trajectory.csv) to this folder");
  cmd->add_flag("--quiet,-q", f.quiet, "print nothing but errors");
}

#ifndef DPEM_HAVE_SDP

int RunSdp(const SdpFlags&) {
  throw UsageError(
      "this dpem was built without stochastic DP (it needs SuiteSparse and GraphBLAS: "
      "Debian's libsuitesparse-dev and libgraphblas-dev)");
}

#else

int RunSdp(const SdpFlags& f) {
  CheckOutput(f.out, false);
  SolveFlags solve_flags;
  solve_flags.problem = f.problem;
  solve_flags.config = f.config;
  solve_flags.run_file = f.run_file;
  std::unique_ptr<problems::PowertrainProblem> problem = LoadProblem(solve_flags);
  std::optional<ResultFolder> out;
  if (!f.out.empty()) out.emplace(f.out, "sdp");
  // Value iteration prints every 100th sweep, policy iteration every iteration; each checks for
  // a signal.
  const bool quiet = f.quiet;
  auto on_iteration = [quiet](const sdp::IterationRecord& r) {
    if (PendingSignal() != 0) {
      ThrowIfInterrupted("the stochastic DP's iteration " + std::to_string(r.iteration));
    }
    if (quiet) return;
    if (r.linear_iterations > 0) {
      std::fprintf(
          stderr,
          "  policy iteration %3d: %7lld actions changed, |dJ| %.3e, residual %.1e, %.2f s\n",
          r.iteration, static_cast<long long>(r.policy_changes), r.change, r.linear_residual,
          r.seconds);
    } else if (r.iteration % 100 == 0) {
      std::fprintf(stderr, "  value iteration %6d: bound width %.3e, %.2f s\n", r.iteration,
                   r.upper - r.lower, r.seconds);
    }
  };
  study::SdpRun run;
  try {
    run = study::SdpBuiltin(*problem, f.request, on_iteration);
  } catch (const std::length_error& e) {
    throw OutOfMemory(e.what());
  }
  const sdp::SdpResult& result = run.result;
  if (result.solution.status == sdp::Status::kTooLarge) throw OutOfMemory(result.solution.message);
  if (!f.quiet) std::printf("%s\n", result.BriefReport().c_str());

  int code = result.ok() ? kOptimal : kFailure;
  if (run.evaluated) {
    if (!f.quiet) std::fputs(FormatSummary(run.summary).c_str(), stdout);
    if (out) {
      out->Write("summary.json", run.summary_json.dump(2) + "\n");
      if (run.run.status == dp::Status::kOptimal) {
        out->Write("trajectory.csv", problems::TrajectoryCsv(run.cycle, run.run.trajectory));
      }
    }
    if (run.run.status != dp::Status::kOptimal) {
      std::fprintf(stderr, "dpem: the SDP controller failed on %s: %s\n", run.cycle.name().c_str(),
                   run.run.message.c_str());
      code = kInfeasible;
    }
  }
  if (out && result.policy) {
    out->Write("run.toml", study::ResolvedSdpRunToml(f.request, *problem));
    try {
      sdp::WriteSdpFiles(out->staging(), result, run.statistics_extra);
    } catch (const std::exception& e) {
      throw UsageError("--out " + f.out + ": " + e.what() + "; the previous result is kept");
    }
    ThrowIfInterrupted("writing the results");
    out->Commit();
    if (!f.quiet) std::printf("wrote the policy and its statistics to %s\n", f.out.c_str());
  }
  if (!result.ok()) std::fprintf(stderr, "dpem: sdp: %s\n", result.solution.BriefReport().c_str());
  return code;
}

#endif

}  // namespace dpem::cli
