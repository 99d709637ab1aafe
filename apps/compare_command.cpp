// `dpem compare`: DP and the causal controllers on one problem and cycle, side by side.
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "dpem/controllers/compare.hpp"
#include "dpem/problems/output.hpp"
#include "dpem/study/compare_run.hpp"
#include "interrupt.hpp"
#include "memory_budget.hpp"
#include "output_files.hpp"
#include "plots.hpp"
#include "result_folder.hpp"
#include "run_file.hpp"
#include "solve_mpi.hpp"

namespace dpem::cli {

namespace {

namespace ctl = controllers;

// The registry's tables with their defaults, then the file's values.
ctl::ControllerSettings LoadControllerSettings(const ctl::ControllerRegistry& registry,
                                               const std::string& file,
                                               const std::string& run_file) {
  if (!run_file.empty()) {
    if (!file.empty())
      throw UsageError("--controller-config: the run file holds the controllers' tables");
    ctl::ControllerSettings settings = LoadRunFile(run_file, RunFileRegistry()).settings;
    for (const ctl::ControllerEntry& e : registry.entries()) {
      for (const auto& section : e.sections) settings.Add(*section);
    }
    return settings;
  }
  ctl::ControllerSettings settings = registry.DefaultSettings();
  if (file.empty()) return settings;
  try {
    settings.LoadFile(file);
  } catch (const base::ConfigError& e) {
    throw UsageError(e.what());
  }
  const std::string bad = settings.Validate();
  if (!bad.empty()) throw UsageError(file + ": " + bad);
  return settings;
}

void WriteComparison(ResultFolder& out, const ctl::Comparison& c,
                     const problems::PowertrainProblem& problem, const models::Cycle& cycle,
                     const std::string& run_toml, bool plots, bool quiet) {
  out.Write("summary.json", c.ToJson().dump(2) + "\n");
  int trajectories = 0;
  for (const ctl::ComparedController& cc : c.controllers) {
    if (!cc.completed()) continue;
    out.Write("trajectory_" + cc.name + ".csv", problems::TrajectoryCsv(cycle, cc.trajectory));
    ++trajectories;
  }
  const problems::EngineEfficiencyMap map = problem.EngineMap();
  if (!map.empty()) out.Write("engine_map.csv", map.ToCsv());
  out.Write("run.toml", run_toml);
  std::string plot_line;
  if (plots) {
    ThrowIfInterrupted("writing the results");
    plot_line = RunPlotScript(out.staging());
  }
  ThrowIfInterrupted("writing the results");
  out.Commit();
  if (!quiet) {
    std::printf("wrote %s, %d trajectory CSVs%s\n", (out.out() / "summary.json").c_str(),
                trajectories, map.empty() ? "" : " and engine_map.csv");
  }
  if (!plots) return;
  // The script was given the staging folder; name the folder the plots ended up in.
  const std::string staged = out.staging().string();
  const std::size_t at = plot_line.find(staged);
  if (at != std::string::npos) plot_line.replace(at, staged.size(), out.out().string());
  if (!quiet || plot_line.rfind("wrote", 0) != 0)
    std::fprintf(quiet ? stderr : stdout, "%s\n", plot_line.c_str());
}

}  // namespace

int RunCompare(const CompareFlags& flags) {
  RefuseSeveralRanks("compare");
  const SolveFlags& f = flags.solve;
  CheckOutput(f.out, true);
  const ctl::ControllerRegistry registry = CompareRegistry(flags.train_cycles);
  std::unique_ptr<problems::PowertrainProblem> problem = LoadProblem(f);
  const models::Cycle cycle = LoadCycle(problem->CycleFor(f.cycle), f.cycle_vars);
  std::vector<std::string> names = ctl::SplitNames(flags.controllers);
  if (!flags.controllers.empty()) {
    const std::string bad = registry.CheckNames(names);
    if (!bad.empty()) throw UsageError("--controllers: " + bad);
  }
  ctl::ControllerSettings settings =
      LoadControllerSettings(registry, flags.controller_config, f.run_file);
  dp::Options options = MakeOptions(*problem, f);
  MemoryBudget budget(f.max_memory);
  budget.CheckBeforeBuild(*problem, cycle, f, options);
  std::optional<ResultFolder> out;
  if (!f.out.empty() && !IsMatOutput(f.out)) out.emplace(f.out, "compare");
  const problems::GridSettings grids{f.state_points, f.input_points};
  const dp::Problem dp_problem = BuildOrThrow(*problem, cycle, grids);
  ThrowIfInterrupted("building the problem");
  names = study::ComparedControllers(registry, *problem, dp_problem, names);
  options.memory_limit_bytes = budget.limit();
  {
    const std::string bad = options.Validate();
    if (!bad.empty()) throw UsageError(bad);
  }
  budget.CheckRun(dp_problem, options, static_cast<int>(names.size()));
  Progress progress(!f.quiet);
  options.progress = [&progress](int done, int total) {
    progress.Update(done, total);
    CheckSweep(done, total);
  };

  const ctl::Comparison comparison = study::CompareBuiltin(
      *problem, cycle, dp_problem, options, settings, names, registry,
      flags.soc_correction == "fixed" ? ctl::SocValuation::kFixed : ctl::SocValuation::kDp,
      [] { ThrowIfInterrupted("the shooting of a controller's factor"); });
  progress.Finish();
  for (const ctl::ComparedController& c : comparison.controllers) {
    if (c.summary.status == dp::Status::kTooLarge) {
      throw OutOfMemory(c.name + ": " + c.summary.message);
    }
    if (c.summary.status == dp::Status::kInvalidInput) {
      throw UsageError(c.name + ": " + c.summary.message);
    }
  }
  if (!f.quiet) std::fputs(comparison.Table().c_str(), stdout);
  ThrowIfInterrupted("the comparison");
  if (out) {
    RunValues run;
    run.command = "compare";
    for (const std::string& n : names) run.controllers += (run.controllers.empty() ? "" : ",") + n;
    run.soc_correction = flags.soc_correction;
    run.train_cycles = flags.train_cycles;
    run.state_points = grids.state_points;
    run.input_points = grids.input_points;
    const std::string run_toml =
        ResolvedRunToml(run, *problem, problem->CycleFor(f.cycle), options, &settings);
    WriteComparison(*out, comparison, *problem, cycle, run_toml, !flags.no_plots, f.quiet);
  } else if (IsMatOutput(f.out)) {
    WriteCompareMat(f.out, comparison, cycle, ParseMatVersion(f.mat_version));
    if (!f.quiet) std::printf("wrote %s\n", f.out.c_str());
  }
  if (!comparison.AllCompleted()) {
    std::fflush(stdout);
    for (const ctl::ComparedController& c : comparison.controllers) {
      if (!c.completed()) {
        std::fprintf(stderr, "dpem: %s did not complete the cycle: %s\n", c.name.c_str(),
                     c.summary.message.c_str());
      }
    }
    return kInfeasible;
  }
  return kOptimal;
}

int RunControllers() {
  const controllers::ControllerRegistry registry = CompareRegistry("");
  // Comments, so that the whole output is a TOML file to edit.
  std::printf("# Controllers of `dpem compare` (--controllers NAME,NAME,...):\n");
  for (const controllers::ControllerEntry& e : registry.entries()) {
    std::printf("#   %-11s %s\n#   %-11s   needs: %s\n", e.name.c_str(), e.description.c_str(), "",
                e.needs.Describe().c_str());
  }
  controllers::ControllerSettings settings = registry.DefaultSettings();
  std::printf(
      "\n# Controller parameters: edit and pass with dpem compare --controller-config "
      "FILE.toml\n\n%s",
      settings.ToToml().c_str());
  return kOptimal;
}

}  // namespace dpem::cli
