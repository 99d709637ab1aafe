// The run file: one TOML that describes a whole run and reproduces it. Its tables are the
// problem's own ([vehicle], [battery], ... and the top-level `cycle`), [run] (the command, the
// problem, the controllers of a comparison and how it values SOC), [grid] (the grid sizes),
// [solver] (every dp::Options field that changes a result, with its range), for a comparison
// the controllers' tables ([ecms], [rule], ...), and for a stochastic DP [sdp] instead of [solver]
// (its grids in [grid], the cycle its policy runs on the problem's `cycle`). `dpem run FILE` runs
// it; every result folder holds the fully resolved `run.toml` of its run, which `dpem run`
// reproduces bit for bit.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "dpem/base/parameter_set.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/study/assemble.hpp"
#include "dpem/study/sdp_request.hpp"

namespace dpem::study {

// The [solver] table: dp::Options' result-changing fields, enums by their spellings.
struct SolverValues {
  std::string boundary, interpolation, forward, implementation, final_constraint;
  double infeasible_cost = 0.0, line_tolerance = 0.0;
  int threads = 0, line_max_iterations = 0, exact_final_stages = 0;
  bool fast_paths = true, respace_between_lines = false, maximize = false;

  static SolverValues From(const dp::Options& options);
  // `base` with these values.
  dp::Options ApplyTo(dp::Options base) const;
};

// [run] and [grid].
struct RunValues {
  std::string command = "solve";  // "solve", "compare" or "sdp"
  std::string problem;
  std::string controllers;                 // compare: comma-separated; "" = all that apply
  std::string soc_correction = "dp";       // compare: "dp" or "fixed"
  std::string train_cycles;                // compare: the stochastic DP's; "" = the compared cycle
  int state_points = 0, input_points = 0;  // 0 = the problem's default
  SolverValues solver;
  // sdp: [sdp], but its grids and cycle, which [grid] and `cycle` hold.
  SdpRequest sdp;
  bool sdp_evaluate = false;  // sdp: run the policy on `cycle`
};

// The whole file's parameters bound to the values, the problem and (for compare) the settings.
base::ParameterSet RunParameters(RunValues& values, problems::PowertrainProblem& problem,
                                 controllers::ControllerSettings* settings);

// A run file read: the problem with its parameters, the values, the controllers' settings.
struct RunFile {
  RunValues values;
  std::unique_ptr<problems::PowertrainProblem> problem;
  controllers::ControllerSettings settings;
};
// Reads FILE; RunError naming the file, line and key for anything wrong.
RunFile LoadRunFile(const std::string& file, const controllers::ControllerRegistry& registry);
// The same from a text of `problem`'s parameters (a sweep's point), `source` naming it in errors
// and relative paths taken from base_dir.
RunFile LoadRunText(const std::string& text, const std::string& problem, const std::string& source,
                    const std::filesystem::path& base_dir,
                    const controllers::ControllerRegistry& registry);

// The resolved run file of a run: the problem as configured (its `cycle` set to the cycle used),
// the command, controllers, grids and options as used.
std::string ResolvedRunToml(RunValues values, problems::PowertrainProblem& problem,
                            const std::string& cycle, const dp::Options& options,
                            controllers::ControllerSettings* settings);

// An sdp run file's request: [sdp], [grid]'s grids, and `cycle` when [sdp] evaluate.
SdpRequest SdpRequestOf(const RunFile& file);
// The resolved run file of a stochastic DP: the request's grids in [grid], the rest in [sdp], the
// cycle its policy ran on (if any) as `cycle`.
std::string ResolvedSdpRunToml(const SdpRequest& request, problems::PowertrainProblem& problem);

}  // namespace dpem::study
