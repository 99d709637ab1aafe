// The controllers by name, so that a comparison (the command line's `dpem compare`) runs any set
// of them uniformly: each entry prepares its controller for a problem on a cycle (DP solves its
// backward sweep, ECMS and PMP shoot their factor, the rules only read their thresholds), and the
// comparison then runs every prepared controller through the same dp::Simulate. Other libraries
// add their own (stochastic DP: `sdp`) with ControllerRegistry::Add.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dpem/controllers/controller_parameters.hpp"
#include "dpem/controllers/plant.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/dp/simulate.hpp"
#include "dpem/dp/status.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::controllers {

// What an entry may prepare its controller from. Every pointer outlives the preparation and the
// run.
struct ControllerContext {
  const problems::PowertrainProblem* problem = nullptr;  // the ready-made problem
  const models::Cycle* cycle = nullptr;                  // the cycle it was built on
  const dp::Problem* dp_problem = nullptr;               // the problem on that cycle
  Plant plant;                                           // MakePlant(problem, dp_problem)
  dp::Options dp_options;           // for DP and DP-based controllers (the problem's defaults)
  ControllerParameters parameters;  // every built-in controller's parameters
  // Called between the runs of a preparation (the shooting of ECMS and PMP); may throw to stop
  // it, as the command line does for SIGINT and Python for Ctrl-C. Empty: not called.
  std::function<void()> check_interrupt;
};

// A controller ready to run, and what preparing it cost and found.
struct PreparedController {
  // kOptimal when the controller is ready; otherwise (DP found the problem infeasible, ...) the
  // reason, and `controller` is null.
  dp::Status status = dp::Status::kOptimal;
  std::string message;
  std::unique_ptr<dp::Controller> controller;
  // Time spent before the run (backward sweep, shooting) and what it evaluated.
  double setup_seconds = 0.0;
  int64_t setup_pairs_evaluated = 0;
  int64_t peak_bytes = 0;
  // The fuel worth of a unit of SOC that the preparation found (kg), NaN when it found none: DP's
  // -dJ_0/dSOC (soc_value.hpp), by which the comparison values SOC deviations.
  double soc_value = std::numeric_limits<double>::quiet_NaN();
  // One line for the comparison's notes ("s = 2.49, shot in 14 runs").
  std::string note;
  // Parameters as used and what the preparation found (shooting iterations), for summary.json.
  nlohmann::json details = nlohmann::json::object();
  // Called after the run with its trajectory, to add per-stage columns (the equivalence factor).
  std::function<void(dp::Trajectory&)> annotate;
  // Whatever the controller refers to and must outlive it (a DP solution's tables).
  std::shared_ptr<const void> keep_alive;
};

struct ControllerEntry {
  std::string name;         // as on the command line: lower case, no commas
  std::string description;  // one line
  // Names of the problems it applies to; empty: every problem with a battery.
  std::vector<std::string> problems;
  // Prepares the controller; throws std::invalid_argument for bad parameters.
  std::function<PreparedController(const ControllerContext&)> prepare;

  bool AppliesTo(const std::string& problem) const;
};

class ControllerRegistry {
 public:
  // Adds an entry, replacing one of the same name. Throws std::invalid_argument for an empty or
  // malformed name or a missing prepare function.
  void Add(ControllerEntry entry);
  // The entry of that name, or null.
  const ControllerEntry* Find(const std::string& name) const;
  std::vector<std::string> Names() const;
  // The names of the entries that apply to a problem, in registration order.
  std::vector<std::string> NamesFor(const std::string& problem) const;
  const std::vector<ControllerEntry>& entries() const { return entries_; }
  // "" when every name is known, unique and applies to the problem; else a message naming the
  // first bad one and listing those that apply.
  std::string Check(const std::vector<std::string>& names, const std::string& problem) const;

 private:
  std::vector<ControllerEntry> entries_;
};

// dp, ecms, aecms, pmp, rule (parallel: electric launch and load-point shifting; series: the power
// follower), thermostat (series).
ControllerRegistry BuiltinControllers();

// Splits "dp,ecms, pmp" into names (empty pieces dropped).
std::vector<std::string> SplitNames(const std::string& list);

}  // namespace dpem::controllers
