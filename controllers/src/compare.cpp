#include "dpem/controllers/compare.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dpem/base/json_number.hpp"
#include "dpem/version.hpp"

namespace dpem::controllers {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Cell(const char* format, double v, int width) {
  char buffer[64];
  if (std::isfinite(v)) {
    std::snprintf(buffer, sizeof buffer, format, v);
  } else {
    std::snprintf(buffer, sizeof buffer, "-");
  }
  std::string s = buffer;
  if (static_cast<int>(s.size()) < width)
    s.insert(0, static_cast<std::size_t>(width) - s.size(), ' ');
  return s;
}

problems::Summary FailedSummary(const ControllerContext& c, const std::string& name,
                                dp::Status status, const std::string& message) {
  problems::Summary s;
  s.controller = name;
  s.problem = c.problem->name();
  s.cycle = c.cycle->name();
  s.distance_km = c.cycle->Distance() / 1000.0;
  s.status = status;
  s.message = message;
  s.fuel_kg = s.fuel_l_per_100km = s.initial_soc = s.final_soc = kNaN;
  s.soc_corrected_fuel_kg = s.soc_corrected_fuel_l_per_100km = s.electric_energy_kj = kNaN;
  s.cost = s.corrected_cost = kNaN;
  return s;
}

// The figure the gap is taken on: the SOC-corrected fuel with a battery SOC, else the fuel or
// the cost with the store's deviation valued.
double CorrectedFigure(const problems::Summary& s, const problems::EnergyAccounting& a, bool soc) {
  if (soc) return s.soc_corrected_fuel_kg;
  return a.has_fuel() ? s.fuel_kg + (s.corrected_cost - s.cost) : s.corrected_cost;
}

double FinalValue(const problems::Summary& s, const std::string& state) {
  for (const auto& [name, value] : s.final_state) {
    if (name == state) return value;
  }
  return kNaN;
}

std::string Pad(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

}  // namespace

nlohmann::json ComparedController::ToJson() const {
  nlohmann::json j = summary.ToJson();
  j["name"] = name;
  j["description"] = description;
  j["gap_to_dp_percent"] = base::JsonNumber(gap_to_dp_percent);
  j["setup_time_s"] = setup_seconds;
  j["run_time_s"] = run_seconds;
  j["note"] = note;
  j["details"] = details;
  return j;
}

const ComparedController* Comparison::Find(const std::string& name) const {
  for (const ComparedController& c : controllers) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

bool Comparison::AllCompleted() const {
  for (const ComparedController& c : controllers) {
    if (!c.completed()) return false;
  }
  return true;
}

nlohmann::json Comparison::ToJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const ComparedController& c : controllers) list.push_back(c.ToJson());
  return {{"schema_version", problems::kSummarySchemaVersion},
          {"dpem_version", kVersion},
          {"problem", problem},
          {"cycle", cycle},
          {"distance_km", distance_km},
          {"soc_valuation", soc_valuation},
          {"soc_value_kg_per_soc", base::JsonNumber(soc_value_kg_per_soc)},
          {"soc_correction_efficiency", base::JsonNumber(soc_correction_efficiency)},
          {"store", store.empty() ? nlohmann::json() : nlohmann::json(store)},
          {"store_value_per_unit", base::JsonNumber(store_value_per_unit)},
          {"controllers", list}};
}

std::string Comparison::Table() const {
  char line[320];
  std::snprintf(line, sizeof line, "%s on %s (%.3f km)\n", problem.c_str(), cycle.c_str(),
                distance_km);
  std::string out = line;
  const problems::EnergyAccounting& a = accounting;
  if (a.has_fuel()) {
    const bool liquid = a.liquid_fuel;
    std::snprintf(line, sizeof line, "%-11s %8s %8s %9s %9s %9s %8s %7s %8s\n", "controller",
                  "fuel kg", liquid ? "l/100km" : "kg/100km", soc ? "final SOC" : "store end",
                  "corr. kg", liquid ? "corr. l" : "c.kg/100", "gap DP", "starts", "time s");
    out += line;
    for (const ComparedController& c : controllers) {
      const problems::Summary& s = c.summary;
      const double per_distance = liquid ? s.fuel_l_per_100km : s.fuel_kg / s.distance_km * 100.0;
      const double corrected = CorrectedFigure(s, a, soc);
      const double corrected_per_distance =
          soc && liquid ? s.soc_corrected_fuel_l_per_100km
                        : corrected / (liquid ? a.fuel_density : 1.0) / s.distance_km * 100.0;
      const double end = soc                               ? s.final_soc
                         : c.completed() && !store.empty() ? FinalValue(c.summary, store)
                                                           : kNaN;
      std::string row = Pad(c.name, 11) + " " + Cell("%.4f", s.fuel_kg, 8) + " " +
                        Cell("%.3f", per_distance, 8) + " " + Cell("%.4f", end, 9) + " " +
                        Cell("%.4f", corrected, 9) + " " + Cell("%.3f", corrected_per_distance, 9) +
                        " " + Cell("%+.2f%%", c.gap_to_dp_percent, 8) + " " +
                        Cell("%.0f", c.completed() ? s.engine_starts : kNaN, 7) + " " +
                        Cell("%.3f", s.solve_time_s, 8);
      if (c.completed() && !s.final_state_in_box) {
        row += soc ? "  (final SOC outside the box)" : "  (final state outside the box)";
      }
      out += row + "\n";
    }
  } else {
    const std::string unit = a.cost_unit.empty() ? "" : " " + a.cost_unit;
    std::snprintf(line, sizeof line, "%-11s %11s %12s %11s %8s %8s\n", "controller",
                  ("cost" + unit).c_str(), store.empty() ? "" : "store end",
                  ("corr." + unit).c_str(), "gap DP", "time s");
    out += line;
    for (const ComparedController& c : controllers) {
      const problems::Summary& s = c.summary;
      const double size = a.cost_unit_size;
      const double end = c.completed() && !store.empty() ? FinalValue(c.summary, store) : kNaN;
      std::string row = Pad(c.name, 11) + " " + Cell("%.3f", s.cost / size, 11) + " " +
                        (store.empty() ? std::string(12, ' ') : Cell("%.4f", end, 12)) + " " +
                        Cell("%.3f", s.corrected_cost / size, 11) + " " +
                        Cell("%+.2f%%", c.gap_to_dp_percent, 8) + " " +
                        Cell("%.3f", s.solve_time_s, 8);
      if (c.completed() && !s.final_state_in_box) row += "  (final state outside the box)";
      out += row + "\n";
    }
    out += "cost: " + a.cost_name + unit + "\n";
  }
  if (soc && soc_valuation == "dp") {
    std::snprintf(line, sizeof line,
                  "corr.: fuel + (SOC_0 - SOC_N) x %.4f kg, DP's marginal value of SOC "
                  "(efficiency %.3f); gap: of corr. to DP's\n",
                  soc_value_kg_per_soc, soc_correction_efficiency);
    out += line;
  } else if (soc) {
    std::snprintf(line, sizeof line,
                  "corr.: the SOC deviation valued at the fixed efficiency %.3f; gap: of corr. to "
                  "DP's\n",
                  soc_correction_efficiency);
    out += line;
  } else if (!store.empty() && soc_valuation == "dp") {
    std::snprintf(line, sizeof line,
                  "corr.: cost + (x_0 - x_N) x %.6g per unit of %s, DP's marginal value of the "
                  "store; gap: of corr. to DP's\n",
                  store_value_per_unit, store.c_str());
    out += line;
  } else {
    out += "corr.: the cost itself (no store valued); gap: of corr. to DP's\n";
  }
  for (const ComparedController& c : controllers) {
    out += "  " + c.name + ": " + (c.completed() ? c.note : c.summary.message) + "\n";
  }
  return out;
}

ControllerContext MakeContext(const problems::PowertrainProblem& problem,
                              const models::Cycle& cycle, const dp::Problem& dp_problem,
                              const dp::Options& dp_options, ControllerSettings settings) {
  ControllerContext c;
  c.problem = &problem;
  c.cycle = &cycle;
  c.dp_problem = &dp_problem;
  c.capabilities = ProblemCapabilities::Of(problem, dp_problem);
  if (c.capabilities.soc_state >= 0) {
    c.plant = MakePlant(problem, dp_problem);
  } else {
    c.plant.soc_state = -1;  // Plant::Validate refuses it: the SOC controllers do not apply
  }
  c.dp_options = dp_options;
  c.settings = std::move(settings);
  return c;
}

Comparison Compare(const ControllerContext& context, const std::vector<std::string>& names,
                   const ControllerRegistry& registry, const CompareOptions& compare_options) {
  if (context.problem == nullptr || context.cycle == nullptr || context.dp_problem == nullptr) {
    throw std::invalid_argument("Compare: the context needs its problem, cycle and dp_problem");
  }
  const ProblemCapabilities& offered = context.capabilities;
  const std::string bad = registry.Check(names, offered);
  if (!bad.empty()) throw std::invalid_argument(bad);
  // Every named controller's tables must be there (a context made with another registry's
  // settings lacks them): add the defaults of those missing.
  ControllerContext c = context;
  for (const std::string& name : names) {
    for (const auto& section : registry.Find(name, offered)->sections) c.settings.Add(*section);
  }
  const std::string bad_parameters = c.settings.Validate();
  if (!bad_parameters.empty()) throw std::invalid_argument(bad_parameters);

  // The grids every controller shares (DP's own options are in its details).
  const dp::Problem& q = *c.dp_problem;
  nlohmann::json state_grid = nlohmann::json::array(), input_grid = nlohmann::json::array();
  for (int i = 0; i < q.grid.dims(); ++i) state_grid.push_back(q.grid.axis(i).size());
  for (int j = 0; j < q.inputs.dims(); ++j) input_grid.push_back(q.inputs.input(j).values.size());
  const nlohmann::json options = {{"state_grid", state_grid}, {"input_grid", input_grid},
                                  {"states", q.grid.names()}, {"inputs", q.inputs.names()},
                                  {"stages", q.num_stages},   {"step_s", q.h}};

  double dp_store_value = kNaN;
  Comparison result;
  result.problem = c.problem->name();
  result.cycle = c.cycle->name();
  result.distance_km = c.cycle->Distance() / 1000.0;
  result.accounting = c.problem->Accounting();
  result.soc = offered.soc_state >= 0 && offered.store_state == offered.soc_state;
  if (offered.store_state >= 0) {
    result.store = q.grid.names()[static_cast<std::size_t>(offered.store_state)];
  }
  for (const std::string& name : names) {
    const ControllerEntry& entry = *registry.Find(name, offered);
    ComparedController out;
    out.name = name;
    out.description = entry.description;
    PreparedController prepared = entry.prepare(c);
    if (name == "dp") dp_store_value = prepared.soc_value;
    out.setup_seconds = prepared.setup_seconds;
    out.note = prepared.note;
    out.details = prepared.details;
    const auto finish = [&](ComparedController& cc) { cc.summary.options = options; };
    if (prepared.status != dp::Status::kOptimal || prepared.controller == nullptr) {
      const dp::Status status =
          prepared.status == dp::Status::kOptimal ? dp::Status::kInfeasible : prepared.status;
      out.summary = FailedSummary(c, name, status, prepared.message);
      out.summary.solve_time_s = prepared.setup_seconds;
      out.summary.backward_time_s = prepared.details.value("backward_time_s", 0.0);
      finish(out);
      result.controllers.push_back(std::move(out));
      continue;
    }
    dp::SimulationResult run = dp::Simulate(*c.dp_problem, *prepared.controller);
    if (run.status == dp::Status::kInvalidInput) throw std::invalid_argument(run.message);
    out.run_seconds = run.seconds;
    out.summary = problems::SummarizeSimulation(*c.problem, *c.cycle, *c.dp_problem, run, name);
    out.summary.solve_time_s = prepared.setup_seconds + run.seconds;
    out.summary.backward_time_s = prepared.details.value("backward_time_s", 0.0);
    out.summary.pairs_evaluated = prepared.setup_pairs_evaluated + run.pairs_evaluated;
    out.summary.peak_bytes = prepared.peak_bytes;
    if (run.status == dp::Status::kOptimal) {
      out.trajectory = std::move(run.trajectory);
      if (prepared.annotate) prepared.annotate(out.trajectory);
    }
    finish(out);
    result.controllers.push_back(std::move(out));
  }
  const problems::EnergyAccounting& accounting = result.accounting;
  result.soc_correction_efficiency = accounting.soc_correction_efficiency;
  const ComparedController* dp = result.Find("dp");
  const bool valued = compare_options.soc_valuation == SocValuation::kDp && dp != nullptr &&
                      dp->completed() && std::isfinite(dp_store_value);
  if (valued && result.soc && dp_store_value > 0.0 && accounting.battery_energy_per_soc > 0.0) {
    // Revalue every SOC deviation at DP's marginal value: the efficiency it implies replaces the
    // fixed one in each summary.
    result.soc_valuation = "dp";
    result.soc_value_kg_per_soc = dp_store_value;
    result.store_value_per_unit = dp_store_value;
    result.soc_correction_efficiency =
        accounting.battery_energy_per_soc / (dp_store_value * accounting.fuel_lower_heating_value);
    for (ComparedController& cc : result.controllers) {
      problems::Summary& s = cc.summary;
      s.soc_correction_efficiency = result.soc_correction_efficiency;
      if (!cc.completed()) continue;
      s.soc_corrected_fuel_kg = s.fuel_kg + (s.initial_soc - s.final_soc) * dp_store_value;
      s.soc_corrected_fuel_l_per_100km =
          s.soc_corrected_fuel_kg / accounting.fuel_density / s.distance_km * 100.0;
      s.corrected_cost = s.cost + (s.initial_soc - s.final_soc) * dp_store_value;
    }
  } else if (valued && !result.soc && !result.store.empty()) {
    // Another store: its deviation at DP's value, in the cost's unit per unit of the state.
    result.soc_valuation = "dp";
    result.store_value_per_unit = dp_store_value;
    const int i = offered.store_state;
    for (ComparedController& cc : result.controllers) {
      if (!cc.completed()) continue;
      const dp::Trajectory& t = cc.trajectory;
      const double deviation = t.states(0, i) - t.states(t.num_stages(), i);
      cc.summary.corrected_cost = cc.summary.cost + deviation * dp_store_value;
    }
  }
  if (dp != nullptr && dp->completed()) {
    const double reference = CorrectedFigure(dp->summary, accounting, result.soc);
    for (ComparedController& cc : result.controllers) {
      if (cc.completed()) {
        cc.gap_to_dp_percent =
            100.0 * (CorrectedFigure(cc.summary, accounting, result.soc) - reference) / reference;
      }
    }
  }
  return result;
}

}  // namespace dpem::controllers
