#include "dpem/problems/summary.hpp"

#include <cmath>
#include <limits>

#include "dpem/base/json_number.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/version.hpp"

namespace dpem::problems {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// JSON has no NaN: missing figures are written as null.
double SumTimesStep(const dp::Trajectory& t, const char* signal, double h) {
  const int s = t.SignalIndex(signal);
  if (s < 0) return 0.0;
  double total = 0.0;
  for (int k = 0; k < t.num_stages(); ++k) {
    const double v = t.signals(k, s);
    if (std::isfinite(v)) total += v * h;
  }
  return total;
}

int CountStarts(const dp::Trajectory& t) {
  const int start = t.SignalIndex(signals::kEngineStart);
  int starts = 0;
  if (start >= 0) {
    for (int k = 0; k < t.num_stages(); ++k) starts += t.signals(k, start) > 0.5 ? 1 : 0;
    return starts;
  }
  const int on = t.SignalIndex(signals::kEngineOn);
  if (on < 0) return 0;
  for (int k = 1; k < t.num_stages(); ++k) {
    starts += (t.signals(k - 1, on) < 0.5 && t.signals(k, on) > 0.5) ? 1 : 0;
  }
  return starts;
}

}  // namespace

Summary Summarize(const PowertrainProblem& problem, const models::Cycle& cycle,
                  const dp::Problem& dp_problem, const dp::Trajectory& trajectory) {
  Summary s;
  s.problem = problem.name();
  s.cycle = cycle.name();
  const EnergyAccounting acc = problem.Accounting();
  const double h = dp_problem.h;
  s.distance_km = cycle.Distance() / 1000.0;
  s.fuel_kg = SumTimesStep(trajectory, signals::kFuelRate, h);
  const double liters = s.fuel_kg / acc.fuel_density;
  s.fuel_l_per_100km = s.distance_km > 0 ? liters / s.distance_km * 100.0 : kNaN;
  s.electric_energy_kj = SumTimesStep(trajectory, signals::kBatteryPower, h) / 1000.0;
  s.engine_starts = CountStarts(trajectory);
  s.cost = trajectory.stage_cost.sum();

  const int n = trajectory.num_stages();
  for (std::size_t i = 0; i < trajectory.state_names.size(); ++i) {
    s.final_state.emplace_back(trajectory.state_names[i],
                               trajectory.states(n, static_cast<Eigen::Index>(i)));
  }
  s.soc_correction_efficiency = acc.soc_correction_efficiency;
  if (acc.soc_state >= 0) {
    s.initial_soc = trajectory.states(0, acc.soc_state);
    s.final_soc = trajectory.states(n, acc.soc_state);
    // A deficit of stored energy is charged at the stated efficiency; a surplus is credited.
    const double deficit = (s.initial_soc - s.final_soc) * acc.battery_energy_per_soc;
    s.soc_corrected_fuel_kg =
        s.fuel_kg + deficit / (acc.soc_correction_efficiency * acc.fuel_lower_heating_value);
  } else {
    s.initial_soc = s.final_soc = kNaN;
    s.soc_corrected_fuel_kg = s.fuel_kg;
  }
  s.corrected_cost = s.cost + (s.soc_corrected_fuel_kg - s.fuel_kg);
  s.soc_corrected_fuel_l_per_100km =
      s.distance_km > 0 ? s.soc_corrected_fuel_kg / acc.fuel_density / s.distance_km * 100.0 : kNaN;
  bool in_box = true;
  for (int i = 0; i < dp_problem.grid.dims(); ++i) {
    const double x = trajectory.states(n, i);
    in_box = in_box && x >= dp_problem.FinalLower(i) - dp_problem.bound_tolerance &&
             x <= dp_problem.FinalUpper(i) + dp_problem.bound_tolerance;
  }
  s.final_state_in_box = in_box;
  s.figures = problem.Figures(cycle, dp_problem, trajectory);
  return s;
}

Summary SummarizeSolution(const PowertrainProblem& problem, const models::Cycle& cycle,
                          const dp::Problem& dp_problem, const dp::Solution& solution,
                          const GridSettings& grids) {
  Summary s;
  if (dp::HasTrajectory(solution.status)) {
    s = Summarize(problem, cycle, dp_problem, solution.trajectory);
  } else {
    s.problem = problem.name();
    s.cycle = cycle.name();
    s.distance_km = cycle.Distance() / 1000.0;
    s.fuel_kg = s.fuel_l_per_100km = s.initial_soc = s.final_soc = kNaN;
    s.soc_corrected_fuel_kg = s.soc_corrected_fuel_l_per_100km = s.electric_energy_kj = kNaN;
    s.cost = s.corrected_cost = kNaN;
  }
  s.controller = "dp";
  s.status = solution.status;
  s.message = solution.message;
  const dp::Statistics& st = solution.statistics;
  s.solve_time_s = st.total_seconds();
  s.backward_time_s = st.backward_seconds;
  s.forward_time_s = st.forward_seconds;
  s.pairs_evaluated = st.pairs_evaluated;
  s.peak_bytes = st.peak_bytes();
  const dp::Options& o = solution.options;
  nlohmann::json state_points = nlohmann::json::array();
  for (int i = 0; i < dp_problem.grid.dims(); ++i)
    state_points.push_back(dp_problem.grid.axis(i).size());
  nlohmann::json input_points = nlohmann::json::array();
  for (int j = 0; j < dp_problem.inputs.dims(); ++j) {
    input_points.push_back(dp_problem.inputs.input(j).values.size());
  }
  // The grid actually used: the main state's points, and the main (first continuous) input's.
  int main_input_points = 0;
  for (int j = 0; j < dp_problem.inputs.dims(); ++j) {
    if (!dp_problem.inputs.input(j).discrete) {
      main_input_points = static_cast<int>(dp_problem.inputs.input(j).values.size());
      break;
    }
  }
  s.options = {{"state_points", dp_problem.grid.dims() > 0 ? dp_problem.grid.axis(0).size() : 0},
               {"input_points", main_input_points},
               {"requested_state_points", grids.state_points},
               {"requested_input_points", grids.input_points},
               {"state_grid", state_points},
               {"input_grid", input_points},
               {"states", dp_problem.grid.names()},
               {"inputs", dp_problem.inputs.names()},
               {"boundary", dp::ToString(o.boundary)},
               {"interpolation", dp::ToString(o.interpolation)},
               {"forward", dp::ToString(o.forward)},
               {"infeasible_cost", base::JsonNumber(o.infeasible_cost)},
               {"threads", st.num_threads},
               {"stages", dp_problem.num_stages},
               {"step_s", dp_problem.h}};
  return s;
}

Summary SummarizeSimulation(const PowertrainProblem& problem, const models::Cycle& cycle,
                            const dp::Problem& dp_problem, const dp::SimulationResult& result,
                            const std::string& controller) {
  Summary s = Summarize(problem, cycle, dp_problem, result.trajectory);
  s.controller = controller;
  s.status = result.status;
  s.message = result.message;
  if (result.status != dp::Status::kOptimal) {
    s.fuel_kg = s.fuel_l_per_100km = s.final_soc = kNaN;
    s.soc_corrected_fuel_kg = s.soc_corrected_fuel_l_per_100km = kNaN;
    s.cost = s.corrected_cost = kNaN;
  }
  s.solve_time_s = result.seconds;
  s.forward_time_s = result.seconds;
  s.pairs_evaluated = result.pairs_evaluated;
  return s;
}

std::string Summary::StatusName() const {
  if (status == dp::Status::kOptimal && controller != "dp") return "completed";
  return dp::ToString(status);
}

nlohmann::json Summary::ToJson() const {
  nlohmann::json j;
  j["schema_version"] = kSummarySchemaVersion;
  j["dpem_version"] = kVersion;
  j["status"] = StatusName();
  j["message"] = message;
  j["problem"] = problem;
  j["cycle"] = cycle;
  j["controller"] = controller;
  j["distance_km"] = base::JsonNumber(distance_km);
  j["fuel_kg"] = base::JsonNumber(fuel_kg);
  j["fuel_l_per_100km"] = base::JsonNumber(fuel_l_per_100km);
  j["initial_soc"] = base::JsonNumber(initial_soc);
  j["final_soc"] = base::JsonNumber(final_soc);
  nlohmann::json state = nlohmann::json::object();
  for (const auto& [name, value] : final_state) state[name] = base::JsonNumber(value);
  j["final_state"] = state;
  j["final_state_in_box"] = final_state_in_box;
  j["soc_corrected_fuel_kg"] = base::JsonNumber(soc_corrected_fuel_kg);
  j["soc_corrected_fuel_l_per_100km"] = base::JsonNumber(soc_corrected_fuel_l_per_100km);
  j["soc_correction_efficiency"] = soc_correction_efficiency;
  j["electric_energy_kj"] = base::JsonNumber(electric_energy_kj);
  j["engine_starts"] = engine_starts;
  j["cost"] = base::JsonNumber(cost);
  j["corrected_cost"] = base::JsonNumber(corrected_cost);
  if (!figures.empty()) {
    nlohmann::json f = nlohmann::json::object();
    for (const Figure& figure : figures) f[figure.name] = base::JsonNumber(figure.value);
    j["figures"] = f;
  }
  j["solve_time_s"] = solve_time_s;
  j["backward_time_s"] = backward_time_s;
  j["forward_time_s"] = forward_time_s;
  j["pairs_evaluated"] = pairs_evaluated;
  j["peak_bytes"] = peak_bytes;
  j["options"] = options;
  return j;
}

}  // namespace dpem::problems
