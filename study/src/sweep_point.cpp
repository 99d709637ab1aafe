#include "dpem/study/sweep_point.hpp"

#include <toml++/toml.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "dpem/base/atomic_file.hpp"
#include "dpem/base/json_number.hpp"
#include "dpem/controllers/compare.hpp"
#include "dpem/dp/solver.hpp"
#include "dpem/problems/output.hpp"
#include "dpem/problems/summary.hpp"
#include "dpem/study/assemble.hpp"
#include "dpem/study/compare_run.hpp"
#include "dpem/study/run_error.hpp"
#include "dpem/study/run_file.hpp"
#include "dpem/study/solve_run.hpp"

namespace dpem::study {

namespace {

nlohmann::json JsonOfLiteral(const std::string& literal) {
  if (literal.empty()) return nullptr;  // an explicit point that leaves the key at the file's
  const toml::table t = toml::parse("v = " + literal);
  const toml::node& v = *t.get("v");
  if (auto i = v.value_exact<int64_t>()) return *i;
  if (auto d = v.value_exact<double>()) return base::JsonNumber(*d);
  if (auto b = v.value_exact<bool>()) return *b;
  if (auto s = v.value_exact<std::string>()) return *s;
  return literal;
}

double Elapsed(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A summary's figures in the row: status, message, fuel, final state, cost.
void SetFigures(const problems::Summary& s, nlohmann::json* row) {
  nlohmann::json& r = *row;
  r["status"] = s.StatusName();
  r["message"] = s.message;
  r["fuel_kg"] = base::JsonNumber(s.fuel_kg);
  r["fuel_l_per_100km"] = base::JsonNumber(s.fuel_l_per_100km);
  r["soc_corrected_fuel_kg"] = base::JsonNumber(s.soc_corrected_fuel_kg);
  r["soc_corrected_fuel_l_per_100km"] = base::JsonNumber(s.soc_corrected_fuel_l_per_100km);
  nlohmann::json final_state = nlohmann::json::object();
  for (const auto& [name, value] : s.final_state) final_state[name] = base::JsonNumber(value);
  r["final_state"] = final_state;
  r["cost"] = base::JsonNumber(s.cost);
}

// [run] command = "compare": DP's figures as a solve's, and each controller's under
// "controllers" (status, SOC-corrected fuel, gap to DP), as `dpem compare` computes them.
void Compared(RunFile& run, const models::Cycle& cycle, const dp::Problem& dp_problem,
              const dp::Options& options, const std::function<void()>& stop_check,
              nlohmann::json* row) {
  namespace ctl = controllers;
  const ctl::ControllerRegistry registry = CompareRegistry(run.values.train_cycles);
  const std::vector<std::string> names =
      ComparedControllers(registry, *run.problem, dp_problem,
                          ctl::SplitNames(run.values.controllers), {"[run] controllers"});
  const ctl::Comparison comparison = CompareBuiltin(
      *run.problem, cycle, dp_problem, options, run.settings, names, registry,
      run.values.soc_correction == "fixed" ? ctl::SocValuation::kFixed : ctl::SocValuation::kDp,
      stop_check);
  nlohmann::json controllers = nlohmann::json::object();
  for (const ctl::ComparedController& c : comparison.controllers) {
    if (c.name == "dp") {
      SetFigures(c.summary, row);
      continue;
    }
    controllers[c.name] = {
        {"status", c.summary.StatusName()},
        {"soc_corrected_fuel_kg", base::JsonNumber(c.summary.soc_corrected_fuel_kg)},
        {"soc_corrected_fuel_l_per_100km",
         base::JsonNumber(c.summary.soc_corrected_fuel_l_per_100km)},
        {"corrected_cost", base::JsonNumber(c.summary.corrected_cost)},
        {"gap_to_dp_percent", base::JsonNumber(c.gap_to_dp_percent)}};
  }
  (*row)["controllers"] = controllers;
}

}  // namespace

nlohmann::json SolvePoint(const SweepPlan& plan, int64_t i, int threads,
                          const std::filesystem::path& folder,
                          const std::function<void()>& stop_check) {
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json row = nlohmann::json::object();
  row["point"] = i;
  for (std::size_t k = 0; k < plan.keys().size(); ++k) {
    row[plan.keys()[k]] = JsonOfLiteral(plan.values(i)[k]);
  }
  try {
    const std::string text = plan.PointToml(i);
    const std::string source = plan.file().string() + " (point " + std::to_string(i) + ")";
    RunFile run =
        LoadRunText(text, plan.problem(), source, plan.file().parent_path(), RunFileRegistry());
    const std::string cycle_spec = run.problem->CycleFor("");
    const models::Cycle cycle = LoadCycle(cycle_spec);
    dp::Options options = run.values.solver.ApplyTo(run.problem->DefaultOptions());
    options.num_threads = threads;
    if (stop_check) options.progress = [&stop_check](int, int) { stop_check(); };
    if (const std::string bad = options.Validate(); !bad.empty()) throw RunError(bad);
    const problems::GridSettings grids{run.values.state_points, run.values.input_points};
    auto dp_problem = std::make_shared<const dp::Problem>(BuildOrThrow(*run.problem, cycle, grids));
    if (run.values.command == "compare") {
      Compared(run, cycle, *dp_problem, options, stop_check, &row);
      row[kSweepTimingKey] = Elapsed(start);
      return row;
    }
    SolveRequest request;
    request.grids = grids;
    request.options = options;
    request.built = dp_problem;
    const SolveRun solved = SolveBuiltin(*run.problem, cycle, request);
    SetFigures(solved.summary, &row);
    if (!folder.empty()) {
      base::WriteFileAtomically(folder / "summary.json", solved.summary_json.dump(2) + "\n");
      if (dp::HasTrajectory(solved.solution.status)) {
        base::WriteFileAtomically(folder / "trajectory.csv",
                                  problems::TrajectoryCsv(cycle, solved.solution.trajectory));
      }
      base::WriteFileAtomically(folder / "run.toml", ResolvedRunToml(run.values, *run.problem,
                                                                     cycle_spec, options, nullptr));
    }
  } catch (const RunStopped&) {
    throw;  // the sweep's, not the point's
  } catch (const std::exception& e) {
    // A bad value, an unreadable map, an internal fault: this point's, the sweep goes on.
    row["status"] = "error";
    row["message"] = e.what();
    for (const char* key : {"fuel_kg", "fuel_l_per_100km", "soc_corrected_fuel_kg",
                            "soc_corrected_fuel_l_per_100km", "cost"}) {
      row[key] = nullptr;
    }
    row["final_state"] = nlohmann::json::object();
  }
  row[kSweepTimingKey] = Elapsed(start);
  return row;
}

}  // namespace dpem::study
