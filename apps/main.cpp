// dpem: optimal energy management of vehicle propulsion systems by dynamic programming.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/startup/openmp_wait.hpp"
#include "dpem/version.hpp"
#include "interrupt.hpp"
#include "memory_budget.hpp"
#include "result_folder.hpp"
#include "run_file.hpp"
#include "sdp_command.hpp"
#include "solve_mpi.hpp"

namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The problem positional of solve, compare, info: its list from the registry.
void AddProblemArgument(CLI::App* cmd, std::string& problem) {
  cmd->add_option("problem", problem, "the problem: " + Join(dpem::problems::ProblemNames()))
      ->required()
      ->check(CLI::IsMember(dpem::problems::ProblemNames()));
}

// The flags of every command that builds a problem on a cycle and solves it.
void AddProblemFlags(CLI::App* cmd, dpem::cli::SolveFlags& f) {
  AddProblemArgument(cmd, f.problem);
  cmd->add_option("--cycle", f.cycle,
                  "a cycle name (see `dpem cycles`), data:cycles/NAME.csv, a CSV or a MAT file; "
                  "default: the config's `cycle`, else nedc");
  cmd->add_option("--cycle-vars", f.cycle_vars,
                  "a MAT cycle's variables, e.g. speed=V_z,time=T_z,gear=G_z (also struct=, "
                  "grade=, unit=km/h, step=1); default: by convention");
  cmd->add_option("--config", f.config, "a TOML file with parameters (see `dpem info PROBLEM`)");
  cmd->add_option("--state-points", f.state_points, "grid points of the main state (SOC)")
      ->check(CLI::Range(2, 100000000));
  cmd->add_option("--input-points", f.input_points, "grid points of the main continuous input")
      ->check(CLI::Range(2, 100000000));
  cmd->add_option("--boundary", f.boundary, "final-state constraint method")
      ->check(CLI::IsMember(dpem::dp::SpellingNames<dpem::dp::Boundary>()));
  cmd->add_option("--interp", f.interpolation, "cost-to-go between grid points")
      ->check(CLI::IsMember(dpem::dp::SpellingNames<dpem::dp::Interpolation>()));
  cmd->add_option("--forward", f.forward,
                  "forward simulation: re-optimize (the default) or interpolate the policy")
      ->check(CLI::IsMember(dpem::dp::SpellingNames<dpem::dp::ForwardMode>()));
  cmd->add_option("--exact-final-stages", f.exact_final_stages,
                  "forward run: the last N stages (0-3, default 2) chosen by exact enumeration, so "
                  "that the run lands in the final box whenever some input sequence does")
      ->check(CLI::Range(0, 3));
  cmd->add_option("--threads", f.threads, "threads (0: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--max-memory", f.max_memory,
                  "refuse a run estimated to need more (512M, 4G; default: the memory available)");
  cmd->add_flag("--quiet,-q", f.quiet, "print nothing but errors");
}

void AddMatVersionFlag(CLI::App* cmd, dpem::cli::SolveFlags& f) {
  cmd->add_option("--mat-version", f.mat_version,
                  "with --out FILE.mat: 5 (compressed; MATLAB, Octave, scipy.io) or 7.3 (HDF5)")
      ->check(CLI::IsMember({"5", "7.3"}))
      ->capture_default_str();
}

void AddSolveFlags(CLI::App* cmd, dpem::cli::SolveFlags& f) {
  AddProblemFlags(cmd, f);
  cmd->add_option("--out", f.out,
                  "write summary.json and trajectory.csv to this folder, or FILE.mat: both as "
                  "structs in one MAT-file");
  AddMatVersionFlag(cmd, f);
  cmd->add_option("--auto-grid", f.auto_grid,
                  "refine the grids until the relative change of the cost is below TOL")
      ->check(CLI::Range(1e-12, 1.0));
  cmd->add_option("--checkpoint", f.checkpoint,
                  "save the backward sweep to DIR/backward.ckpt every few stages (and when "
                  "interrupted)");
  cmd->add_option("--checkpoint-every", f.checkpoint_every,
                  "stages between checkpoints (default: a twentieth of the stages)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_flag("--resume", f.resume,
                "continue the sweep from the checkpoint in --checkpoint DIR (refused if it is of "
                "another problem)");
}

void AddCompareFlags(CLI::App* cmd, dpem::cli::CompareFlags& f) {
  AddProblemFlags(cmd, f.solve);
  cmd->add_option("--controllers", f.controllers,
                  "comma-separated controllers (default: all that apply; see `dpem controllers`)");
  cmd->add_option("--controller-config", f.controller_config,
                  "a TOML file with controller parameters (see `dpem controllers`)");
  cmd->add_option("--out", f.solve.out,
                  "write summary.json, a trajectory CSV per controller and the plots to this "
                  "folder, or FILE.mat: the summary and every trajectory as structs");
  AddMatVersionFlag(cmd, f.solve);
  cmd->add_option("--soc-correction", f.soc_correction,
                  "value the final SOC deviation at DP's marginal value of SOC or at the "
                  "problem's fixed efficiency")
      ->check(CLI::IsMember({"dp", "fixed"}))
      ->capture_default_str();
  cmd->add_option("--train-cycles", f.train_cycles,
                  "comma-separated cycles (names, data: paths, CSV or MAT files) the stochastic "
                  "DP (sdp) is trained on; default: the compared cycle");
  cmd->add_flag("--no-plots", f.no_plots, "write no plots");
}

// The flags of `dpem run FILE`: those that override the file's values.
void AddRunFlags(CLI::App* cmd, dpem::cli::RunFlags& f) {
  cmd->add_option("file", f.file,
                  "the run file (TOML: [run], [grid], [solver] and the problem's "
                  "and controllers' tables; a result folder's run.toml)")
      ->required();
  cmd->add_option("--out", f.out, "write the results to this folder (or FILE.mat)");
  cmd->add_option("--cycle", f.cycle, "the cycle, over the file's `cycle`");
  cmd->add_option("--state-points", f.state_points, "over [grid] state_points")
      ->check(CLI::Range(0, 10000000));
  cmd->add_option("--input-points", f.input_points, "over [grid] input_points")
      ->check(CLI::Range(0, 10000000));
  cmd->add_option("--boundary", f.boundary, "over [solver] boundary")
      ->check(CLI::IsMember(dpem::dp::SpellingNames<dpem::dp::Boundary>()));
  cmd->add_option("--interpolation", f.interpolation, "over [solver] interpolation")
      ->check(CLI::IsMember(dpem::dp::SpellingNames<dpem::dp::Interpolation>()));
  cmd->add_option("--forward", f.forward, "over [solver] forward")
      ->check(CLI::IsMember(dpem::dp::SpellingNames<dpem::dp::ForwardMode>()));
  cmd->add_option("--threads", f.threads, "over [solver] threads (0: all cores)")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--controllers", f.controllers, "compare: over [run] controllers");
  cmd->add_flag("-q,--quiet", f.quiet, "print nothing but errors");
  cmd->add_flag("--no-plots", f.no_plots, "compare: write no plots");
}

// The flags of `dpem sweep FILE`.
void AddSweepFlags(CLI::App* cmd, dpem::cli::SweepFlags& f) {
  cmd->add_option("file", f.file,
                  "the sweep file: a run file (dpem info PROBLEM --run-file) with a [sweep] table "
                  "of lists, ranges {from, to, step}, cycles = [...] or points = [{...}, ...]")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", f.out,
                  "the sweep's folder: table.csv, table.json, stats.json, and the journal that "
                  "--resume continues (without it: the table on stdout)");
  cmd->add_option("--jobs", f.jobs, "points solved at once (default: the cores; 1 per MPI rank)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--threads", f.threads, "threads of each point's solve (default 1)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--resume", f.resume, "continue the sweep of --out: solve the points it lacks");
  cmd->add_flag("--yes", f.yes, "run a sweep of more than a million points");
  cmd->add_flag("--point-folders", f.point_folders,
                "also write each point's summary.json, trajectory.csv and run.toml to "
                "OUT/points/<point>/");
  cmd->add_flag("-q,--quiet", f.quiet, "print nothing but errors");
}

constexpr const char* kFooter = R"(Exit codes:
  0  optimal (solve), every controller completed (compare), converged (sdp), every point
     has its row (sweep: a point that failed is a row with its status)
  1  internal error; sdp: the solve did not converge
  2  bad input: a flag, a file or a parameter (the message names it)
  3  infeasible, or the final state constraint violated, or a controller stopped

Environment:
  DPEM_DATA_DIR     the reference data directory (driving cycles, component maps; default:
                    beside the binary, else the folder the build was configured with)
  DPEM_PYTHON       the Python that draws the plots of compare (needs matplotlib)
  DPEM_PLOT_SCRIPT  the plot module of compare (default: ../share/dpem/compare_plots.py
                    beside the binary, else the dpem package on the Python path)
  OMP_NUM_THREADS, OMP_WAIT_POLICY   OpenMP threads; passive keeps idle threads from spinning)";

// "A subcommand is required" would not name the word: an unknown first word is told as such.
bool UnknownCommand(int argc, char** argv, const CLI::App& app) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  if (std::find(names.begin(), names.end(), word) != names.end()) return false;
  std::fprintf(stderr, "dpem: unknown command '%s' (commands: %s; see dpem --help)\n", word.c_str(),
               Join(names).c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dpem::cli;
  dpem::startup::PreferShortOpenMpSpinning(argv);
  CLI::App app{
      "dpem: optimal energy management of vehicle propulsion systems by dynamic "
      "programming (Guzzella & Sciarretta, Vehicle Propulsion Systems)"};
  app.require_subcommand(1);
  app.fallthrough(false);
  app.set_version_flag("--version", std::string("dpem ") + dpem::kVersion);
  app.footer(kFooter);

  SolveFlags solve_flags;
  CLI::App* solve = app.add_subcommand("solve", "solve a problem by DP and print its summary");
  AddSolveFlags(solve, solve_flags);

  CompareFlags compare_flags;
  CLI::App* compare = app.add_subcommand(
      "compare",
      "run DP and the causal controllers (ECMS, adaptive ECMS, PMP, rules) side by side");
  AddCompareFlags(compare, compare_flags);

  CLI::App* cycles = app.add_subcommand(
      "cycles", "list every cycle known by name, with its figures, source and licence");
  CLI::App* controllers = app.add_subcommand(
      "controllers", "list the controllers of `dpem compare` and their parameters as TOML");

  RunFlags run_flags;
  CLI::App* run = app.add_subcommand(
      "run",
      "run what a run file describes (solve, compare or sdp), reproducing a result's run.toml");
  AddRunFlags(run, run_flags);

  SweepFlags sweep_flags;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "solve every point of a design sweep (lists and ranges of parameters, cycles), "
      "in threads or over MPI ranks (mpirun -n R dpem sweep FILE), into one table");
  AddSweepFlags(sweep, sweep_flags);

  std::string info_problem;
  bool info_run_file = false;
  CLI::App* info = app.add_subcommand("info", "print a problem's reference parameters as TOML");
  AddProblemArgument(info, info_problem);
  info->add_flag("--run-file", info_run_file,
                 "print a whole run file: the problem's tables with [run], [grid], [solver] and "
                 "the controllers' tables, for dpem run");

  SdpFlags sdp_flags;
  CLI::App* sdp = app.add_subcommand(
      "sdp", "stochastic DP: a causal policy from Markov driver models of training cycles");
  AddSdpFlags(sdp, sdp_flags);

  if (UnknownCommand(argc, argv, app)) return kBadInput;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOptimal : kBadInput;
  }

  InstallInterruptHandlers();
  try {
    if (solve->parsed()) return RunSolve(solve_flags);
    if (compare->parsed()) return RunCompare(compare_flags);
    if (controllers->parsed()) return RunControllers();
    if (cycles->parsed()) return RunCycles();
    if (run->parsed()) return RunRunFile(run_flags);
    if (sweep->parsed()) return RunSweep(sweep_flags);
    if (info->parsed()) return RunInfo(info_problem, info_run_file);
    if (sdp->parsed()) {
      RefuseSeveralRanks("sdp");
      return RunSdp(sdp_flags);
    }
  } catch (const dpem::study::RunError& e) {  // UsageError among them
    std::fprintf(stderr, "dpem: error: %s\n", e.what());
    return kBadInput;
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "dpem: %s; nothing was written, earlier results are kept\n", e.what());
    return e.exit_code();
  } catch (const OutOfMemory& e) {
    std::fprintf(stderr, "dpem: out of memory: %s\n", e.what());
    return kOutOfMemory;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "dpem: out of memory: an allocation failed; %s\n",
                 MemoryBudget::LastEstimate().c_str());
    return kOutOfMemory;
  } catch (const OutFolderBusy& e) {
    std::fprintf(stderr, "dpem: error: %s\n", e.what());
    return kOutBusy;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dpem: internal error: %s\n", e.what());
    return kFailure;
  }
  return kBadInput;
}
