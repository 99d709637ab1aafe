// Shared pieces of the dpem command line: exit codes, the error for bad input, and loading the
// problem, the cycle and the solver options from the flags.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "dpem/dp/options.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/study/assemble.hpp"
#include "dpem/study/run_error.hpp"

namespace dpem::cli {

// 128 + the signal when SIGINT (130) or SIGTERM (143) stopped the run (interrupt.hpp).
enum ExitCode {
  kOptimal = 0,
  kFailure = 1,
  kBadInput = 2,
  kInfeasible = 3,
  kOutOfMemory = 4,  // the estimate is above the memory limit, or an allocation failed
  kOutBusy = 5,      // another dpem run is writing the same --out folder
};

// Bad input on the command line or in a file it names: exit code 2 with the message.
class UsageError : public study::RunError {
 public:
  using study::RunError::RunError;
};

// The flags every command that solves shares.
struct SolveFlags {
  std::string problem;
  std::string cycle;       // "" = the config's `cycle`, else nedc
  std::string cycle_vars;  // MAT variables of a .mat cycle ("speed=V_z,time=T_z")
  std::string config;
  int state_points = 0;
  int input_points = 0;
  std::string boundary;         // "" = the problem's default
  std::string interpolation;    // "" = the problem's default
  std::string forward;          // "" = the problem's default
  int exact_final_stages = -1;  // -1 = the default
  int threads = 0;
  std::string out;
  std::string max_memory;         // "" = the memory available when the run starts
  std::string mat_version = "5";  // --out FILE.mat: "5" or "7.3"
  double auto_grid = 0.0;         // > 0: refine the grids until the cost changes by less than this
  std::string checkpoint;         // --checkpoint DIR: the backward sweep's checkpoints
  int checkpoint_every = 0;       // stages between checkpoints; 0 = a twentieth of the stages
  bool resume = false;            // continue from the checkpoint in DIR
  bool quiet = false;
  // A run file (run_file.hpp) that holds the problem's parameters, the solver options and the
  // controllers' tables; the flags above override its values where given.
  std::string run_file;
};

// The flags of `dpem compare`: those of solve (but --auto-grid) and its own.
struct CompareFlags {
  SolveFlags solve;
  std::string controllers;            // comma-separated; "" = every controller that applies
  std::string controller_config;      // TOML with controller parameters
  std::string soc_correction = "dp";  // "dp": at DP's marginal value of SOC; "fixed"
  std::string train_cycles;           // the SDP's training cycles; "" = the compared cycle
  bool no_plots = false;
};

// The flags of `dpem sweep FILE`.
struct SweepFlags {
  std::string file;
  std::string out;             // "" = the table on stdout, no journal
  int jobs = 0;                // points at once per process; 0 = the cores (1 per rank over MPI)
  int threads = 0;             // each point's threads; 0 = 1
  bool resume = false;         // continue the sweep whose journal --out holds
  bool yes = false;            // run more than kSweepPointsWithoutYes points
  bool point_folders = false;  // OUT/points/<i>/ with each point's summary, trajectory, run.toml
  bool quiet = false;
};

// Cycles and the problem on one (study::RunError for bad input).
using study::BuildOrThrow;
using study::LoadCycle;
// The problem with the config applied; UsageError for an unknown name or a bad config.
std::unique_ptr<problems::PowertrainProblem> LoadProblem(const SolveFlags& flags);
// The problem's default options with the flags applied.
dp::Options MakeOptions(const problems::PowertrainProblem& problem, const SolveFlags& flags);

// A progress bar on stderr when it is a terminal and the run lasts more than about a second.
class Progress {
 public:
  explicit Progress(bool enabled);
  ~Progress() { Finish(); }
  void Update(int done, int total);
  // Clears the bar.
  void Finish();

 private:
  bool enabled_;
  bool shown_ = false;
  double start_;
};

}  // namespace dpem::cli
