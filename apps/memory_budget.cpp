#include "memory_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "dpem/dp/available_memory.hpp"
#include "dpem/dp/policy_table.hpp"
#include "dpem/dp/solver.hpp"

namespace dpem::cli {

namespace {

std::string g_last_estimate;  // NOLINT: one run per process

// Doubles of one trajectory row beyond states, inputs and signals: time, speed, stage cost.
constexpr int64_t kExtraColumns = 3;
// Bytes of one CSV cell of 12 significant digits with its comma.
constexpr int64_t kCsvCellBytes = 20;

int64_t Saturated(double bytes) { return bytes >= 9e18 ? INT64_MAX : static_cast<int64_t>(bytes); }

}  // namespace

int64_t ParseMemorySize(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  double scale = 1.0;
  const std::string suffix(end);
  if (suffix == "K" || suffix == "k") scale = 1024.0;
  if (suffix == "M" || suffix == "m") scale = 1024.0 * 1024.0;
  if (suffix == "G" || suffix == "g") scale = 1024.0 * 1024.0 * 1024.0;
  if (suffix == "T" || suffix == "t") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  const bool known = suffix.empty() || scale > 1.0;
  const double bytes = value * scale;
  if (end == begin || !known || !std::isfinite(bytes) || bytes < 1024.0 * 1024.0 || bytes > 9e18) {
    throw UsageError(
        "--max-memory: expected a size of at least 1M such as 512M, 4G or 1.5G, got '" + text +
        "'");
  }
  return static_cast<int64_t>(bytes);
}

std::string FormatBytes(int64_t bytes) {
  char s[32];
  const double b = static_cast<double>(bytes);
  if (b >= 1024.0 * 1024.0 * 1024.0) {
    std::snprintf(s, sizeof s, "%.3g GiB", b / (1024.0 * 1024.0 * 1024.0));
  } else {
    std::snprintf(s, sizeof s, "%.3g MiB", b / (1024.0 * 1024.0));
  }
  return s;
}

MemoryBudget::MemoryBudget(const std::string& max_memory)
    : limit_(max_memory.empty() ? dp::AvailableMemoryBytes() : ParseMemorySize(max_memory)) {}

void MemoryBudget::Check(int64_t bytes, const std::string& what) {
  g_last_estimate =
      what + " were estimated at " + FormatBytes(bytes) + ", the limit is " + FormatBytes(limit_);
  if (bytes <= limit_) return;
  throw OutOfMemory(what + " need " + FormatBytes(bytes) + ", more than the limit of " +
                    FormatBytes(limit_) +
                    " (the memory available, or --max-memory); use coarser grids, a shorter cycle, "
                    "or --forward interpolate, which stores no cost-to-go");
}

void MemoryBudget::CheckBeforeBuild(problems::PowertrainProblem& problem,
                                    const models::Cycle& cycle, const SolveFlags& flags,
                                    const dp::Options& options) {
  double step = problem.Parameters().NumberValue("control.step");
  if (!(step > 0.0)) step = 1.0;
  // Stages at the problem's step; no more than the resampling allows (it refuses beyond).
  const double stages =
      std::min(std::floor(cycle.Duration() / step) + 1.0, models::kMaxCycleSamples);
  const double nodes = std::max(flags.state_points, 1);
  const double inputs = std::max(flags.input_points, 1);
  const bool store = options.store_cost_to_go || options.forward == dp::ForwardMode::kReoptimize;
  const double policy = stages * nodes * (inputs > 65535.0 ? 4.0 : inputs > 255.0 ? 2.0 : 1.0);
  const double cost_to_go = (store ? stages + 1.0 : 3.0) * nodes * 8.0;
  // A block of at least one state over every input: state, next state, cost and flag per pair.
  const double workspace = inputs * 25.0 * std::max(options.num_threads, 1);
  const double axes = (nodes + inputs) * 8.0 * 4.0;
  const double resampled = stages * 8.0 * 8.0;  // the cycle and its stage data
  auto points = [](int flag, const char* what) {
    return flag > 0 ? std::to_string(flag) + " " + what + " points"
                    : std::string("the default ") + what + " grid";
  };
  const std::string what = "the grids of " + points(flags.state_points, "state") + " x " +
                           points(flags.input_points, "input") + " over " +
                           std::to_string(static_cast<int64_t>(stages)) + " stages";
  Check(Saturated(policy + cost_to_go + workspace + axes + resampled), what);
}

void MemoryBudget::CheckRun(const dp::Problem& problem, const dp::Options& options,
                            int forward_runs) {
  const int64_t solve = dp::EstimateSolveBytes(problem, options);
  const int64_t rows = problem.num_stages + 1;
  const int64_t columns = problem.grid.dims() + static_cast<int64_t>(problem.inputs.dims()) +
                          static_cast<int64_t>(problem.model->signal_names().size()) +
                          kExtraColumns;
  // The trajectory's arrays, its CSV text, and the forward run's candidates (every input).
  const double forward =
      static_cast<double>(rows) * static_cast<double>(columns) * (8.0 + kCsvCellBytes) +
      static_cast<double>(problem.inputs.num_combinations()) * 8.0 *
          (3.0 * problem.grid.dims() + 2.0) * 4.0;
  const std::string what = "the tables and workspace of " +
                           std::to_string(problem.grid.num_nodes()) + " nodes x " +
                           std::to_string(problem.inputs.num_combinations()) + " inputs x " +
                           std::to_string(problem.num_stages) + " stages and " +
                           std::to_string(forward_runs) + " forward run(s)";
  Check(Saturated(static_cast<double>(solve) + forward_runs * forward), what);
}

std::string MemoryBudget::LastEstimate() {
  return g_last_estimate.empty() ? "no estimate had been made yet" : g_last_estimate;
}

}  // namespace dpem::cli
