#include "dpem/study/run_file.hpp"

#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>

#include "dpem/base/parameter_set.hpp"
#include "dpem/study/run_error.hpp"

namespace dpem::study {

namespace {

template <class E>
std::string Spelled(E value) {
  return dp::ToString(value);
}

template <class E>
E Parsed(const std::string& text, E fallback) {
  const auto v = dp::FromString<E>(text);
  return v ? *v : fallback;
}

void DeclareSolver(base::ParameterSet& s, SolverValues& v) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  s.Section("solver", "The DP solver's options (dp::Options) that change a result.");
  s.Choice("solver.boundary", &v.boundary, dp::SpellingNames<dp::Boundary>(),
           "Final-state constraint method: none, the boundary line or the level set");
  s.Choice("solver.interpolation", &v.interpolation, dp::SpellingNames<dp::Interpolation>(),
           "Cost-to-go between grid nodes: multilinear or the nearest node");
  s.Choice("solver.forward", &v.forward, dp::SpellingNames<dp::ForwardMode>(),
           "Forward run: re-optimize at the exact state, or interpolate the policy");
  s.Choice("solver.implementation", &v.implementation, dp::SpellingNames<dp::Implementation>(),
           "The vectorized set implementation, or the scalar reference");
  s.Choice("solver.final_constraint", &v.final_constraint, dp::SpellingNames<dp::FinalConstraint>(),
           "The final box as a continuous constraint, or on grid nodes only");
  s.Number("solver.infeasible_cost", &v.infeasible_cost, 0.0, kInf, "cost",
           "Cost of an infeasible node (inf: never chosen)");
  s.Integer("solver.threads", &v.threads, 0, 4096, "Threads of the backward sweep (0: all cores)");
  s.Flag("solver.fast_paths", &v.fast_paths,
         "The specialized kernels where they apply (false: the general code; same results)");
  s.Number("solver.line_tolerance", &v.line_tolerance, 1e-300, 1.0, "-",
           "Boundary line: tolerance of its bisection");
  s.Integer("solver.line_max_iterations", &v.line_max_iterations, 1, 10000,
            "Boundary line: most bisection steps");
  s.Flag("solver.respace_between_lines", &v.respace_between_lines,
         "Boundary line: re-space the grid between the lines at each stage");
  s.Flag("solver.maximize", &v.maximize, "Maximize the cost instead of minimizing it");
  s.Integer("solver.exact_final_stages", &v.exact_final_stages, 0, 1000000,
            "Last stages solved at the exact final box before the grid takes over");
}

// The [sdp] table; its grids are [grid]'s and its cycle the problem's `cycle`.
void DeclareSdp(base::ParameterSet& s, SdpRequest& r, bool* evaluate) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  s.Section("sdp", "The stochastic DP (dpem sdp): its training, its solver and its controller.");
  s.Text("sdp.train_cycles", &r.train_cycles,
         "The cycles the driver model is estimated from, comma-separated (names, data: paths, "
         "CSV or MAT files)");
  s.Flag("sdp.evaluate", evaluate, "Run the policy on `cycle` and summarize the run");
  s.Choice("sdp.method", &r.method, kSdpMethods, "Policy iteration or value iteration");
  s.Choice("sdp.criterion", &r.criterion, kSdpCriteria,
           "Discounted (a trip of random length) or average cost");
  s.Number("sdp.discount", &r.discount, 1e-6, 1.0 - 1e-12, "-",
           "Probability that the trip goes on for another step");
  s.Choice("sdp.linear_solver", &r.linear_solver, kSdpLinearSolvers, "Policy evaluation");
  s.Choice("sdp.backend", &r.backend, kSdpBackends,
           "Value iteration on hand-written loops or GraphBLAS");
  s.Number("sdp.tolerance", &r.tolerance, 1e-15, 1.0, "kg",
           "Value iteration's bound on the error of the values");
  s.Number("sdp.soc_value", &r.soc_value, -1.0, kInf, "kg",
           "Fuel worth of a unit of SOC at the end of a trip (-1: the problem's SOC correction)");
  s.Flag("sdp.soc_value_from_dp", &r.soc_value_from_dp,
         "Value charge at DP's marginal value on the training cycles instead of the SOC "
         "correction");
  s.Number("sdp.soc_quadratic", &r.soc_quadratic, 0.0, kInf, "kg",
           "Pull towards the initial SOC at the end of a trip, per unit SOC squared");
  s.Choice("sdp.feature", &r.feature, kSdpFeatures,
           "Driver state: speed and acceleration, or speed and wheel power");
  s.Number("sdp.speed_step", &r.speed_step, 1e-300, kInf, "m/s", "Width of the speed bins");
  s.Number("sdp.acceleration_step", &r.acceleration_step, 1e-300, kInf, "m/s^2",
           "Width of the acceleration bins");
  s.Number("sdp.power_step", &r.power_step, 1e-300, kInf, "W", "Width of the wheel-power bins");
  s.Choice("sdp.mode", &r.mode, kSdpModes,
           "Controller: one-step lookahead on the values, or the table");
  s.Integer("sdp.threads", &r.threads, 0, 1024, "Threads (0: all cores)");
}

}  // namespace

SolverValues SolverValues::From(const dp::Options& o) {
  SolverValues v;
  v.boundary = Spelled(o.boundary);
  v.interpolation = Spelled(o.interpolation);
  v.forward = Spelled(o.forward);
  v.implementation = Spelled(o.implementation);
  v.final_constraint = Spelled(o.final_constraint);
  v.infeasible_cost = o.infeasible_cost;
  v.line_tolerance = o.line_tolerance;
  v.threads = o.num_threads;
  v.line_max_iterations = o.line_max_iterations;
  v.exact_final_stages = o.exact_final_stages;
  v.fast_paths = o.fast_paths;
  v.respace_between_lines = o.respace_between_lines;
  v.maximize = o.maximize;
  return v;
}

dp::Options SolverValues::ApplyTo(dp::Options o) const {
  o.boundary = Parsed(boundary, o.boundary);
  o.interpolation = Parsed(interpolation, o.interpolation);
  o.forward = Parsed(forward, o.forward);
  o.implementation = Parsed(implementation, o.implementation);
  o.final_constraint = Parsed(final_constraint, o.final_constraint);
  o.infeasible_cost = infeasible_cost;
  o.line_tolerance = line_tolerance;
  o.num_threads = threads;
  o.line_max_iterations = line_max_iterations;
  o.exact_final_stages = exact_final_stages;
  o.fast_paths = fast_paths;
  o.respace_between_lines = respace_between_lines;
  o.maximize = maximize;
  return o;
}

base::ParameterSet RunParameters(RunValues& v, problems::PowertrainProblem& problem,
                                 controllers::ControllerSettings* settings) {
  base::ParameterSet s = problem.Config();
  s.Section("run", "What to run: `dpem run FILE` runs it (flags given there override).");
  s.Choice("run.command", &v.command, {"solve", "compare", "sdp"},
           "solve, compare the controllers, or train the stochastic DP");
  s.Choice("run.problem", &v.problem, problems::ProblemNames(),
           "The problem whose tables this file holds");
  s.Text("run.controllers", &v.controllers,
         "compare: the controllers, comma-separated (\"\": every one that applies)");
  s.Choice("run.soc_correction", &v.soc_correction, {"dp", "fixed"},
           "compare: SOC deviations valued at DP's marginal value, or at the fixed efficiency");
  s.Text("run.train_cycles", &v.train_cycles,
         "compare: the stochastic DP's training cycles (\"\": the compared cycle)");
  s.Section("grid", "Grid sizes (0: the problem's default).");
  s.Integer("grid.state_points", &v.state_points, 0, 10000000, "Points of the main state");
  s.Integer("grid.input_points", &v.input_points, 0, 10000000,
            "Points of the main continuous input");
  if (v.command == "sdp") {
    DeclareSdp(s, v.sdp, &v.sdp_evaluate);
  } else {
    DeclareSolver(s, v.solver);
  }
  if (settings != nullptr) settings->Declare(s);
  return s;
}

namespace {

// The problem's run file read by `load` (a file or a text) into its parameters.
// `command` decides which tables the file may hold ([sdp] or [solver]).
RunFile LoadRun(const std::string& problem, const std::string& command, const std::string& source,
                const controllers::ControllerRegistry& registry,
                const std::function<void(base::ParameterSet&)>& load) {
  RunFile r;
  try {
    r.values.problem = problem;
    if (!command.empty()) r.values.command = command;
    if (r.values.problem.empty()) {
      throw base::ConfigError(source + ": no [run] problem: the run file names its problem");
    }
    r.problem = problems::MakeProblem(r.values.problem);
    r.values.solver = SolverValues::From(r.problem->DefaultOptions());
    r.settings = registry.DefaultSettings();
    base::ParameterSet s = RunParameters(r.values, *r.problem, &r.settings);
    load(s);
  } catch (const base::ConfigError& e) {
    throw RunError(e.what());
  }
  if (const std::string bad = r.settings.Validate(); !bad.empty()) {
    throw RunError(source + ": " + bad);
  }
  return r;
}

std::string AbsoluteIfFile(const std::string& spec) {
  std::error_code ec;
  return std::filesystem::exists(spec, ec) ? std::filesystem::absolute(spec, ec).string() : spec;
}

}  // namespace

RunFile LoadRunFile(const std::string& file, const controllers::ControllerRegistry& registry) {
  std::string problem, command;
  try {
    problem = base::ParameterSet::PeekText(file, "run.problem");
    command = base::ParameterSet::PeekText(file, "run.command");
  } catch (const base::ConfigError& e) {
    throw RunError(e.what());
  }
  return LoadRun(problem, command, file, registry,
                 [&](base::ParameterSet& s) { s.LoadFile(file); });
}

RunFile LoadRunText(const std::string& text, const std::string& problem, const std::string& source,
                    const std::filesystem::path& base_dir,
                    const controllers::ControllerRegistry& registry) {
  return LoadRun(problem, "", source, registry,
                 [&](base::ParameterSet& s) { s.LoadString(text, source, base_dir); });
}

std::string ResolvedRunToml(RunValues values, problems::PowertrainProblem& problem,
                            const std::string& cycle, const dp::Options& options,
                            controllers::ControllerSettings* settings) {
  values.problem = problem.name();
  values.solver = SolverValues::From(options);
  // The cycles used, by name or as absolute paths (the file may be read from elsewhere).
  std::string spec = AbsoluteIfFile(cycle);
  if (values.command == "sdp") {
    std::string training;
    for (const std::string& name : controllers::SplitNames(values.sdp.train_cycles)) {
      training += (training.empty() ? "" : ",") + AbsoluteIfFile(name);
    }
    values.sdp.train_cycles = training;
  }
  base::ParameterSet cycle_key;
  cycle_key.CycleName("cycle", &spec, "");
  problem.Config().LoadString(cycle_key.ToToml(), "the resolved run");
  base::ParameterSet s = RunParameters(values, problem, settings);
  return "# The resolved run: `dpem run THIS_FILE` reproduces it.\n" + s.ToToml();
}

SdpRequest SdpRequestOf(const RunFile& file) {
  const RunValues& v = file.values;
  SdpRequest r = v.sdp;
  r.cycle = v.sdp_evaluate ? file.problem->CycleFor("") : "";
  r.grids = {v.state_points, v.input_points};
  return r;
}

std::string ResolvedSdpRunToml(const SdpRequest& request, problems::PowertrainProblem& problem) {
  RunValues values;
  values.command = "sdp";
  values.state_points = request.grids.state_points;
  values.input_points = request.grids.input_points;
  values.sdp = request;
  values.sdp_evaluate = !request.cycle.empty();
  const std::string cycle = values.sdp_evaluate ? request.cycle : problem.CycleFor("");
  return ResolvedRunToml(values, problem, cycle, problem.DefaultOptions(), nullptr);
}

}  // namespace dpem::study
