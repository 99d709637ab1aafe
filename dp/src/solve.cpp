#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "detail/backward.hpp"
#include "detail/interpolator.hpp"
#include "detail/line_stage.hpp"
#include "detail/minimization_form.hpp"
#include "detail/optimal_controllers.hpp"
#include "detail/stage_tables.hpp"
#include "detail/sweep_checkpoint.hpp"
#include "dpem/dp/available_memory.hpp"
#include "dpem/dp/distribution.hpp"
#include "dpem/dp/solver.hpp"

namespace dpem::dp {

namespace {

int ThreadCount(const Problem& problem, const Options& options) {
  if (options.implementation == Implementation::kScalar) return 1;
  int threads = options.num_threads > 0 ? options.num_threads : omp_get_max_threads();
  if (options.min_pairs_per_thread > 0) {
    const int64_t pairs = problem.grid.num_nodes() * problem.inputs.num_combinations();
    threads =
        static_cast<int>(std::clamp<int64_t>(pairs / options.min_pairs_per_thread, 1, threads));
  }
  return threads;
}

bool StoresTables(const Options& options) {
  return options.store_cost_to_go || options.forward == ForwardMode::kReoptimize;
}

std::string GiB(int64_t bytes) {
  std::ostringstream s;
  s.precision(3);
  s << static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return s.str();
}

// Where the feasible nodes of stage 0 lie, for the message when x0 is outside them: those of
// finite J_0, or for the level set those with V_0 <= 0.
std::string FeasibleSpan(const Problem& problem, const detail::BackwardResult& back,
                         double infeasible) {
  if (back.lines) {
    std::ostringstream s;
    s << problem.grid.name(0) << " in [" << back.lines->lower[0] << ", " << back.lines->upper[0]
      << "] (the boundary lines)";
    return s.str();
  }
  const int n = problem.grid.dims();
  std::vector<double> lo(static_cast<std::size_t>(n), INFINITY),
      hi(static_cast<std::size_t>(n), -INFINITY);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int64_t node = 0; node < problem.grid.num_nodes(); ++node) {
    const auto ns = static_cast<std::size_t>(node);
    const bool feasible = back.initial_level.empty() ? back.initial_table[ns] < infeasible
                                                     : back.initial_level[ns] <= 0.0;
    if (!feasible) continue;
    problem.grid.NodeValues(node, x.data());
    for (int i = 0; i < n; ++i) {
      lo[static_cast<std::size_t>(i)] =
          std::min(lo[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)]);
      hi[static_cast<std::size_t>(i)] =
          std::max(hi[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)]);
    }
  }
  std::ostringstream s;
  if (!(lo[0] <= hi[0])) return "none";
  for (int i = 0; i < n; ++i) {
    s << (i ? ", " : "") << problem.grid.name(i) << " in [" << lo[static_cast<std::size_t>(i)]
      << ", " << hi[static_cast<std::size_t>(i)] << "]";
  }
  return s.str();
}

// Which state misses the final box and by how much (the largest violation beyond the bound
// tolerance, in the state's own unit), for the message of kFinalConstraintViolated.
std::string FinalBoxViolation(const Problem& problem, const Eigen::VectorXd& x) {
  std::ostringstream s;
  s.precision(10);
  s << "the forward run ends outside the final box: ";
  double worst = -1.0;
  int worst_state = 0;
  for (int i = 0; i < problem.grid.dims(); ++i) {
    const double d = std::max(problem.FinalLower(i) - x(i), x(i) - problem.FinalUpper(i));
    if (d > worst) {
      worst = d;
      worst_state = i;
    }
  }
  const int i = worst_state;
  s << problem.grid.name(i) << "_N = " << x(i) << " lies " << worst
    << (x(i) < problem.FinalLower(i) ? " below " : " above ") << "[" << problem.FinalLower(i)
    << ", " << problem.FinalUpper(i) << "] (bound tolerance " << problem.bound_tolerance << ")";
  return s.str();
}

// J_0 at x0 (and for the level set V_0(x0)), interpolated as the sweep interpolates.
double InitialCostToGo(const Problem& problem, const Options& options,
                       const detail::BackwardResult& back, double* level) {
  const double infeasible = options.infeasible_cost;
  *level = Solution::kNaN;
  if (back.lines) {
    const detail::LineStage line = detail::LineStage::At(*back.lines, 0);
    return detail::LineValue(problem.grid.axis(0), line, back.initial_table.data(),
                             options.interpolation, problem.bound_tolerance, infeasible,
                             problem.initial_state(0));
  }
  detail::Interpolator j0(problem.grid, options.interpolation, infeasible);
  j0.set_table(back.initial_table.data());
  if (!back.initial_level.empty()) {
    detail::Interpolator v0(problem.grid, options.interpolation, INFINITY);
    v0.set_table(back.initial_level.data());
    *level = v0(problem.initial_state.data());
  }
  return j0(problem.initial_state.data());
}

std::shared_ptr<detail::StageRows> Rows(const Problem& problem, const Solution& solution,
                                        std::shared_ptr<const PolicyTable> policy,
                                        std::shared_ptr<const CostToGoTables> cost_to_go,
                                        std::shared_ptr<const CostToGoTables> level_set) {
  return std::make_shared<detail::StageRows>(
      problem.num_stages, problem.grid.num_nodes(), problem.inputs.num_combinations(),
      std::move(policy), std::move(cost_to_go), std::move(level_set),
      solution.node_slabs.empty() ? nullptr : solution.options.distribution, solution.node_slabs);
}

// The DP controller, on the problem's minimization form (null where the problem is its own).
// Of a distributed solve every process must make it and run it alike (the rows are gathered).
std::unique_ptr<Controller> OptimalController(const Problem& problem,
                                              std::shared_ptr<const Problem> minimized,
                                              const Solution& solution) {
  if (!solution.policy)
    throw std::invalid_argument("MakeOptimalController: the solution has no policy");
  const Options& options = solution.options;
  if (options.forward == ForwardMode::kReoptimize) {
    if (!solution.cost_to_go) {
      throw std::invalid_argument("MakeOptimalController: kReoptimize needs the stored cost-to-go");
    }
    if (options.boundary == Boundary::kLevelSet && !solution.level_set) {
      throw std::invalid_argument("MakeOptimalController: the level set needs its stored tables");
    }
    return std::make_unique<detail::ReoptimizingController>(
        problem, std::move(minimized), options,
        Rows(problem, solution, nullptr, solution.cost_to_go, solution.level_set),
        solution.boundary_lines);
  }
  return std::make_unique<detail::PolicyController>(
      problem, Rows(problem, solution, solution.policy, nullptr, nullptr), options,
      solution.boundary_lines);
}

}  // namespace

int64_t EstimateSolveBytes(const Problem& problem, const Options& options) {
  const auto f = detail::EstimateFootprint(problem, options, ThreadCount(problem, options),
                                           StoresTables(options));
  return f.table_bytes + f.workspace_bytes;
}

Solution Solve(const Problem& problem, const Options& options) {
  Solution sol;
  sol.options = options;
  std::string invalid = options.Validate();
  if (invalid.empty()) invalid = problem.Validate();
  if (invalid.empty() && options.boundary == Boundary::kLine && problem.grid.dims() != 1) {
    std::ostringstream e;
    e << "Options.boundary: the boundary-line method (line) handles one state, this problem has "
      << problem.grid.dims() << "; use levelset for several states";
    invalid = e.str();
  }
  if (!invalid.empty()) {
    sol.status = Status::kInvalidInput;
    sol.message = invalid;
    return sol;
  }
  const int threads = ThreadCount(problem, options);
  const bool store = StoresTables(options);
  const int64_t needed = EstimateSolveBytes(problem, options);
  const int64_t limit = MemoryLimitBytes(options.memory_limit_bytes);
  int64_t too_large = needed > limit ? 1 : 0;
  // Every process refuses where any must, or the others would wait for it in the sweep.
  if (options.distribution) options.distribution->Sum(&too_large, 1);
  if (too_large > 0) {
    sol.status = Status::kTooLarge;
    sol.message =
        "the tables and workspace need " + GiB(needed) + " (" +
        std::to_string(problem.grid.num_nodes()) + " nodes x " +
        std::to_string(problem.num_stages) + " stages" +
        (store ? ", cost-to-go stored for every stage" : "") + "), more than the limit of " +
        GiB(limit) +
        "; use coarser grids, fewer stages, or forward = interpolate (which keeps only the "
        "policy)";
    return sol;
  }

  // Backward sweep, on the minimization form where the problem maximizes or bounds its inputs.
  const std::shared_ptr<const Problem> minimized = detail::MinimizationForm(problem, options);
  const Problem& solved = minimized ? *minimized : problem;
  const double sign = options.maximize ? -1.0 : 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  detail::BackwardResult back;
  try {
    back = options.implementation == Implementation::kSet
               ? detail::BackwardSet(solved, options, threads, store)
               : detail::BackwardScalar(solved, options, store);
  } catch (const detail::CheckpointRefused& e) {
    sol.status = Status::kInvalidInput;
    sol.message = std::string("Options.checkpoint: ") + e.what();
    return sol;
  }
  const auto t1 = std::chrono::steady_clock::now();
  Statistics& st = sol.statistics;
  st.backward_seconds = std::chrono::duration<double>(t1 - t0).count();
  st.pairs_evaluated = back.pairs_evaluated;
  st.workspace_bytes = back.workspace_bytes;
  st.num_threads = threads;
  st.line_evaluations = back.line_evaluations;
  st.resumed_stage = back.resumed_stage;
  st.checkpoints_written = back.checkpoints_written;
  st.num_processes = options.distribution ? options.distribution->size() : 1;
  st.exchange_bytes = back.exchange_bytes;
  st.exchange_seconds = back.exchange_seconds;
  const int64_t table_sets = back.initial_level.empty() ? 1 : 2;
  const int64_t rolling = !back.tables || options.distribution ? 2 * problem.grid.num_nodes() : 0;
  st.table_bytes =
      back.policy->bytes() +
      table_sets * (static_cast<int64_t>(back.initial_table.size()) * 8 + rolling * 8 +
                    (back.tables ? static_cast<int64_t>(back.tables->values.size()) * 8 : 0)) +
      detail::StageTables::ExchangeBytes(problem, options) +
      detail::StageRows::BytesFor(problem, options);
  if (options.distribution) {
    sol.node_slabs = dp::NodeSlabs(problem.grid.num_nodes(), options.distribution->size());
  }
  sol.policy = back.policy;
  sol.cost_to_go = back.tables;
  sol.level_set = back.level_tables;
  sol.boundary_lines = back.lines;

  if (back.infeasible_stage >= 0) {
    const int k = back.infeasible_stage;
    std::ostringstream s;
    s << "no " << (back.lines ? "" : "grid ") << "state at stage " << k << " (t = " << k * problem.h
      << " s) can reach the final set, so none can at any earlier stage";
    sol.status = Status::kInfeasible;
    sol.infeasible_stage = k;
    sol.message = s.str();
    return sol;
  }

  const double infeasible = options.infeasible_cost;
  sol.cost_to_go_initial = InitialCostToGo(solved, options, back, &sol.level_set_initial);
  const bool level_set = options.boundary == Boundary::kLevelSet;
  // For the level set V_0(x0) > 0 is not yet a verdict: where the set from which the box can be
  // reached is thinner than a cell, interpolated V is positive even inside it, while the
  // cost-to-go stays finite. The forward run, whose box check is exact, decides below.
  const bool unreachable = level_set && !(sol.level_set_initial <= 0.0);
  if (!(sol.cost_to_go_initial < infeasible)) {
    std::ostringstream s;
    s << "the initial state lies outside the feasible set of stage 0 (feasible "
      << (back.lines ? "" : "grid ") << "states: " << FeasibleSpan(problem, back, infeasible)
      << ")";
    sol.status = Status::kInfeasible;
    sol.infeasible_stage = -1;
    sol.message = s.str();
    sol.cost_to_go_initial = Solution::kNaN;
    return sol;
  }

  if (sol.cost_to_go_initial < infeasible) sol.cost_to_go_initial *= sign;
  // Forward simulation from the continuous x0.
  std::unique_ptr<Controller> controller = OptimalController(problem, minimized, sol);
  SimulationResult sim = Simulate(problem, *controller);
  st.forward_seconds = sim.seconds;
  st.pairs_evaluated += sim.pairs_evaluated;
  if (auto* pc = dynamic_cast<detail::PolicyController*>(controller.get())) {
    st.forward_fallbacks = pc->fallbacks();
    st.exchange_bytes += pc->rows().exchange_bytes();
    st.exchange_seconds += pc->rows().exchange_seconds();
  } else if (auto* rc = dynamic_cast<detail::ReoptimizingController*>(controller.get())) {
    st.forward_fallbacks = rc->fallbacks();
    st.exchange_bytes += rc->rows().exchange_bytes();
    st.exchange_seconds += rc->rows().exchange_seconds();
  }
  sol.trajectory = std::move(sim.trajectory);
  sol.final_state = sol.trajectory.states.row(problem.num_stages).transpose();
  if (sim.status != Status::kOptimal) {
    sol.status = Status::kInfeasible;
    sol.infeasible_stage = sim.failed_stage;
    sol.message =
        "the backward sweep found x0 feasible (J_0 = " + std::to_string(sol.cost_to_go_initial) +
        "), but the forward simulation failed: " + sim.message +
        (options.forward == ForwardMode::kReoptimize
             ? std::string("; a finer grid (or linear interpolation) helps")
             : std::string("; a finer grid or forward = reoptimize helps"));
    return sol;
  }
  sol.cost = sim.cost;
  sol.final_state_in_box = sim.final_state_in_box;
  const bool unresolved = unreachable || (level_set && back.unreachable_stage >= 0);
  if (unresolved && !sim.final_state_in_box) {
    std::ostringstream s;
    s << "the final box was not reached: the level set is positive ";
    if (unreachable) {
      s << "at x0 (V_0(x0) = " << sol.level_set_initial << ")";
    } else {
      s << "at every grid state of stage " << back.unreachable_stage;
    }
    s << " and the forward run, which then steers toward the box, ends outside it";
    sol.status = Status::kInfeasible;
    sol.infeasible_stage = unreachable ? -1 : back.unreachable_stage;
    sol.message = s.str();
    return sol;
  }
  if (!sim.final_state_in_box) {
    sol.status = Status::kFinalConstraintViolated;
    sol.message = FinalBoxViolation(problem, sol.final_state) +
                  (options.forward == ForwardMode::kReoptimize
                       ? std::string("; a finer state grid, or finer inputs near the end, helps")
                       : std::string("; forward = reoptimize (the default) or a finer grid helps"));
    return sol;
  }
  sol.status = Status::kOptimal;
  if (unresolved) {
    std::ostringstream s;
    s << "optimal; the level set is positive "
      << (unreachable ? "at x0"
                      : "at every grid state of stage " + std::to_string(back.unreachable_stage))
      << " (the reachable set is thinner than a cell there), but the forward run reached the box";
    sol.message = s.str();
  } else {
    sol.message = "optimal";
  }
  return sol;
}

std::unique_ptr<Controller> MakeOptimalController(const Problem& problem,
                                                  const Solution& solution) {
  return OptimalController(problem, detail::MinimizationForm(problem, solution.options), solution);
}

}  // namespace dpem::dp
