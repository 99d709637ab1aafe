// The controllers by name, so that a comparison (the command line's `dpem compare`) runs any set
// of them uniformly: each entry states what it needs of a problem (capabilities.hpp), owns the
// parameter tables it reads (settings.hpp), and prepares its controller for a problem on a cycle
// (DP solves its backward sweep, ECMS and PMP shoot their factor, the rules only read their
// thresholds); the comparison then runs every prepared controller through the same dp::Simulate.
// A controller is added by its own files and one registration line: BuiltinControllers() here,
// or ControllerRegistry::Add from another library (stochastic DP: `sdp`) or a user's program.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dpem/controllers/capabilities.hpp"
#include "dpem/controllers/plant.hpp"
#include "dpem/controllers/settings.hpp"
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
  // MakePlant(problem, dp_problem) when the problem has a battery SOC; else soc_state = -1 (the
  // controllers that need one do not apply).
  Plant plant;
  // What the problem offers (ProblemCapabilities::Of(*problem, *dp_problem)).
  ProblemCapabilities capabilities;
  dp::Options dp_options;  // for DP and DP-based controllers (the problem's defaults)
  // The controllers' parameter tables (ControllerRegistry::DefaultSettings, then a user's file).
  ControllerSettings settings;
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
  // What it needs of a problem. Several entries may share a name with different needs (the
  // "rule" of a parallel HEV and of a series one): the first that applies is used.
  ControllerNeeds needs;
  // The parameter tables it reads, with their defaults.
  std::vector<std::shared_ptr<const ParameterSection>> sections;
  // Prepares the controller; throws std::invalid_argument for bad parameters.
  std::function<PreparedController(const ControllerContext&)> prepare;

  // "" when it applies, else why not.
  std::string Missing(const ProblemCapabilities& problem) const { return needs.Missing(problem); }
  bool AppliesTo(const ProblemCapabilities& problem) const { return Missing(problem).empty(); }
};

class ControllerRegistry {
 public:
  // Adds an entry, replacing one of the same name and the same needs. Throws
  // std::invalid_argument for an empty or malformed name or a missing prepare function.
  void Add(ControllerEntry entry);
  // The first entry of that name that applies to the problem; null when none does.
  const ControllerEntry* Find(const std::string& name, const ProblemCapabilities& problem) const;
  // The first entry of that name, whatever it needs; null for an unknown name.
  const ControllerEntry* Find(const std::string& name) const;
  // The distinct names, in registration order.
  std::vector<std::string> Names() const;
  // The names of the entries that apply to a problem, in registration order.
  std::vector<std::string> NamesFor(const ProblemCapabilities& problem) const;
  const std::vector<ControllerEntry>& entries() const { return entries_; }
  // "" when every name is known and unique; else a message naming the first bad one.
  std::string CheckNames(const std::vector<std::string>& names) const;
  // CheckNames, and that each applies to the problem; else a message naming the first bad one,
  // what it needs, and those that apply.
  std::string Check(const std::vector<std::string>& names,
                    const ProblemCapabilities& problem) const;
  // Every entry's tables with their defaults, in registration order.
  ControllerSettings DefaultSettings() const;

 private:
  std::vector<ControllerEntry> entries_;
};

// dp, ecms, aecms, pmp, rule (parallel: electric launch and load-point shifting; series: the power
// follower), thermostat (series), filter (battery and supercapacitor), hysteresis (an engine
// on/off by its energy store: the flywheel hybrid), cruise (constant speed over a route).
ControllerRegistry BuiltinControllers();

// Splits "dp,ecms, pmp" into names (empty pieces dropped).
std::vector<std::string> SplitNames(const std::string& list);

}  // namespace dpem::controllers
