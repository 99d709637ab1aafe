// One estimate of what a run will allocate, checked against the memory limit before any large
// allocation: a lower bound from the cycle and the grid flags before the problem is built (its
// axes and stage data), then the solve's tables and workspace, the forward runs and their files.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "cli.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::cli {

// The run needs more memory than the limit, or an allocation failed (exit code kOutOfMemory).
class OutOfMemory : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bytes from "--max-memory": a count with an optional binary suffix K, M, G or T ("1.5G",
// "512M", "1000000"). UsageError naming the flag for anything else or a value below 1 MiB.
int64_t ParseMemorySize(const std::string& text);

// "1.23 GiB", "45.6 MiB".
std::string FormatBytes(int64_t bytes);

class MemoryBudget {
 public:
  // The limit: `max_memory` ("" = the memory available now, dp::AvailableMemoryBytes).
  explicit MemoryBudget(const std::string& max_memory);

  int64_t limit() const { return limit_; }

  // Before Build: what the grid flags alone imply on this cycle at the problem's time step (the
  // policy and cost-to-go of the main state's points, the input grid's buffers). OutOfMemory
  // when that is above the limit.
  void CheckBeforeBuild(problems::PowertrainProblem& problem, const models::Cycle& cycle,
                        const SolveFlags& flags, const dp::Options& options);
  // After Build: the solve's tables and workspace, and `forward_runs` trajectories with their CSV
  // text. OutOfMemory when that is above the limit.
  void CheckRun(const dp::Problem& problem, const dp::Options& options, int forward_runs);

  // What the last check estimated, against the limit, for the message when an allocation fails.
  static std::string LastEstimate();

 private:
  void Check(int64_t bytes, const std::string& what);
  int64_t limit_;
};

}  // namespace dpem::cli
