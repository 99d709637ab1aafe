// What a solve from Python keeps: the problem (which owns the model), the solution, and for the
// built-in problems the powertrain, its cycle and the summary, so that the result can later give
// cost-to-go tables, summary.json, trajectory.csv or a simulation of its policy.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dpem/dp/problem.hpp"
#include "dpem/dp/solution.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::python {

struct SolveRecord {
  std::shared_ptr<const dp::Problem> problem;
  dp::Solution solution;
  // The terminal cost G_N(x_N) of the trajectory (a Python terminal function is folded into the
  // last stage's cost during the solve and taken back out of stage_cost here).
  double terminal_cost = 0.0;
  // With a folded Python terminal function: G_N at the points of the stage-N tables, which hold
  // 0 there in place of it (see results.cpp). Empty otherwise.
  std::vector<double> terminal_points;

  // Built-in problems only.
  std::shared_ptr<const problems::PowertrainProblem> powertrain;
  std::optional<models::Cycle> cycle;
  nlohmann::json summary;         // null for Python models
  std::string refinement_report;  // with automatic grid refinement: every level
};

// A dp::Options progress function that takes the GIL after each stage, turns a pending
// KeyboardInterrupt into an exception (which ends the solve and reaches Python unchanged) and
// calls `callback(done, total)` unless it is None. The handle is borrowed: copies of the options
// are made without the GIL, where a reference count must not change; it must outlive the solve.
std::function<void(int, int)> PythonProgress(pybind11::handle callback);

// Takes the GIL and turns a pending KeyboardInterrupt into an exception; for the shooting loops of
// ECMS and PMP (ControllerContext::check_interrupt), which run without the GIL.
void CheckPythonSignals();

// Raises what Python users get for a solve that could not run: ValueError for bad input,
// MemoryError for a problem too large, `message` as the text; returns for every other status.
void RaiseForStatus(dp::Status status, const std::string& message);

// Runs dp::Solve with the GIL released (the model takes it back per call), turns
// KeyboardInterrupt into an abort between stages, and raises for bad input (ValueError) or a
// problem too large (MemoryError). A Python exception raised inside the model propagates as it
// was raised.
dp::Solution SolveReleasingGil(const dp::Problem& problem, dp::Options options,
                               pybind11::object progress);

}  // namespace dpem::python
