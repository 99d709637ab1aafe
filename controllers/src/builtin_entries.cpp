#include "detail/builtin_entries.hpp"

#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "dpem/controllers/adaptive_ecms.hpp"
#include "dpem/controllers/ecms.hpp"
#include "dpem/controllers/parallel_rules.hpp"
#include "dpem/controllers/pmp.hpp"
#include "dpem/controllers/series_rules.hpp"
#include "dpem/controllers/shooting.hpp"
#include "dpem/controllers/soc_value.hpp"
#include "dpem/dp/solver.hpp"

namespace dpem::controllers::detail {

namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::string Format(const char* format, double a, double b = 0.0) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json ShootingJson(const ShootingResult& r) {
  nlohmann::json iterations = nlohmann::json::array();
  for (const ShootingIteration& it : r.iterations) {
    iterations.push_back({{"factor", it.factor},
                          {"completed", it.completed},
                          {"final_soc", Number(it.final_soc)},
                          {"cost", Number(it.cost)}});
  }
  return {{"converged", r.converged},
          {"factor", r.factor},
          {"runs", r.num_iterations()},
          {"message", r.message},
          {"iterations", iterations}};
}

// The shot factor (or the given one) with its note and details.
struct Factor {
  double value = 0.0;
  std::string note;
};

Factor ShootOrTake(const ControllerContext& c, bool shoot, double given,
                   const FactorController& make, PreparedController& p) {
  if (!shoot) return {given, Format("s = %.4f (given, not shot)", given)};
  const auto start = std::chrono::steady_clock::now();
  ShootingOptions options = c.parameters.shooting;
  options.before_run = c.check_interrupt;
  const ShootingResult r = ShootFinalSoc(*c.dp_problem, c.plant, make, options);
  p.setup_seconds = Seconds(start);
  p.setup_pairs_evaluated = r.pairs_evaluated;
  p.details["shooting"] = ShootingJson(r);
  std::string note = Format("s = %.4f, shot in %.0f runs", r.factor, r.num_iterations());
  if (r.outcome == ShootingResult::Outcome::kJumped) {
    note += "; the final SOC jumps across the window: the smallest s above the target";
  } else if (!r.converged) {
    note += " (" + r.message + ")";
  }
  return {r.factor, note};
}

}  // namespace

void AppendSignal(dp::Trajectory& t, const std::string& name, const std::vector<double>& values) {
  const Eigen::Index n = t.signals.rows();
  t.signals.conservativeResize(n, t.signals.cols() + 1);
  for (Eigen::Index k = 0; k < n; ++k) {
    t.signals(k, t.signals.cols() - 1) = k < static_cast<Eigen::Index>(values.size())
                                             ? values[static_cast<std::size_t>(k)]
                                             : std::numeric_limits<double>::quiet_NaN();
  }
  t.signal_names.push_back(name);
}

PreparedController PrepareDp(const ControllerContext& c) {
  PreparedController p;
  // The cost-to-go of stage 0 gives the marginal value of SOC; keep the tables.
  dp::Options options = c.dp_options;
  options.store_cost_to_go = true;
  auto solution = std::make_shared<dp::Solution>(dp::Solve(*c.dp_problem, options));
  const dp::Statistics& st = solution->statistics;
  p.setup_seconds = st.backward_seconds;
  p.setup_pairs_evaluated = st.pairs_evaluated;
  p.peak_bytes = st.peak_bytes();
  const dp::Options& o = solution->options;
  p.details = {{"boundary", dp::ToString(o.boundary)},
               {"interpolation", dp::ToString(o.interpolation)},
               {"forward", dp::ToString(o.forward)},
               {"threads", st.num_threads},
               {"backward_time_s", st.backward_seconds},
               {"cost_to_go_initial", Number(solution->cost_to_go_initial)}};
  if (!solution->ok()) {
    p.status = solution->status;
    p.message = solution->message;
    return p;
  }
  p.controller = dp::MakeOptimalController(*c.dp_problem, *solution);
  p.soc_value = MarginalSocValue(*c.dp_problem, *solution, c.plant.soc_state);
  const double s = p.soc_value * c.plant.fuel_lower_heating_value / c.plant.battery_energy_per_soc;
  p.details["soc_value_kg_per_soc"] = Number(p.soc_value);
  p.details["marginal_equivalence_factor"] = Number(s);
  p.note = Format("backward sweep %.2f s, %.3g (x, u) pairs", st.backward_seconds,
                  static_cast<double>(st.pairs_evaluated)) +
           Format("; marginal value of SOC: s = %.4f", s);
  p.keep_alive = solution;
  return p;
}

PreparedController PrepareEcms(const ControllerContext& c) {
  PreparedController p;
  EcmsOptions o = c.parameters.ecms;
  const Factor f = ShootOrTake(
      c, c.parameters.ecms_shoot, o.equivalence_factor,
      [&](double s) {
        EcmsOptions shot = o;
        shot.equivalence_factor = s;
        return std::make_unique<EcmsController>(c.plant, shot);
      },
      p);
  o.equivalence_factor = f.value;
  p.controller = std::make_unique<EcmsController>(c.plant, o);
  p.note = f.note;
  p.details["equivalence_factor"] = o.equivalence_factor;
  p.details["battery_signal"] = o.battery_signal;
  const double s = o.equivalence_factor;
  p.annotate = [s](dp::Trajectory& t) {
    AppendSignal(t, "equivalence_factor",
                 std::vector<double>(static_cast<std::size_t>(t.num_stages()), s));
  };
  return p;
}

PreparedController PrepareAdaptiveEcms(const ControllerContext& c) {
  PreparedController p;
  const AdaptiveEcmsOptions& o = c.parameters.aecms;
  auto controller = std::make_unique<AdaptiveEcmsController>(c.plant, o);
  const AdaptiveEcmsController* raw = controller.get();
  p.controller = std::move(controller);
  p.note = Format("s0 = %.3f, Kp = %.3g", o.initial_equivalence_factor, o.proportional_gain) +
           Format(", Ki = %.3g per s", o.integral_gain);
  p.details = {{"initial_equivalence_factor", o.initial_equivalence_factor},
               {"proportional_gain", o.proportional_gain},
               {"integral_gain", o.integral_gain},
               {"min_equivalence_factor", o.min_equivalence_factor},
               {"max_equivalence_factor", o.max_equivalence_factor},
               {"battery_signal", o.battery_signal},
               {"soc_target", c.plant.soc_target}};
  p.annotate = [raw](dp::Trajectory& t) { AppendSignal(t, "equivalence_factor", raw->factors()); };
  return p;
}

PreparedController PreparePmp(const ControllerContext& c) {
  PreparedController p;
  PmpOptions o = c.parameters.pmp;
  const Factor f = ShootOrTake(
      c, c.parameters.pmp_shoot, o.initial_equivalence_factor,
      [&](double s) {
        PmpOptions shot = o;
        shot.initial_equivalence_factor = s;
        return std::make_unique<PmpController>(c.plant, shot);
      },
      p);
  o.initial_equivalence_factor = f.value;
  auto controller = std::make_unique<PmpController>(c.plant, o);
  const PmpController* raw = controller.get();
  p.controller = std::move(controller);
  p.note = f.note;
  p.details["initial_equivalence_factor"] = o.initial_equivalence_factor;
  p.details["initial_costate_kg_per_soc"] = raw->CostateOf(o.initial_equivalence_factor);
  p.details["soc_step"] = o.soc_step;
  p.annotate = [raw](dp::Trajectory& t) {
    AppendSignal(t, "costate", raw->costates());
    AppendSignal(t, "equivalence_factor", raw->EquivalenceFactors());
  };
  return p;
}

PreparedController PrepareRule(const ControllerContext& c) {
  PreparedController p;
  const std::string problem = c.problem != nullptr ? c.problem->name() : "";
  if (problem == "series") {
    const PowerFollowerOptions& o = c.parameters.follower;
    p.controller = std::make_unique<PowerFollowerController>(c.plant, o);
    p.note = Format("power follower: on above %.1f kW, shift %.1f kW", o.on_power / 1e3,
                    o.shift_power / 1e3);
    p.details = {{"strategy", "power follower"},
                 {"shift_power", o.shift_power},
                 {"soc_band", o.soc_band},
                 {"on_power", o.on_power}};
    return p;
  }
  const ParallelRuleOptions& o = c.parameters.parallel_rule;
  p.controller = std::make_unique<ParallelRuleController>(c.plant, o);
  p.note = Format("electric launch below %.0f km/h and %.1f kW", o.launch_speed * 3.6,
                  o.launch_power / 1e3) +
           Format(", electric below %.1f kW; load-point shift %.1f kW", o.electric_power / 1e3,
                  o.shift_power / 1e3) +
           Format(" over +-%.3f SOC, engine >= %.0f N m", o.soc_band, o.min_engine_torque);
  p.details = {{"strategy", "electric launch, load-point shifting by SOC, regenerative braking"},
               {"launch_speed", o.launch_speed},
               {"launch_power", o.launch_power},
               {"launch_soc_margin", o.launch_soc_margin},
               {"electric_power", o.electric_power},
               {"min_engine_torque", o.min_engine_torque},
               {"shift_power", o.shift_power},
               {"soc_band", o.soc_band},
               {"max_regen_power", Number(o.max_regen_power)}};
  return p;
}

PreparedController PrepareThermostat(const ControllerContext& c) {
  PreparedController p;
  const ThermostatOptions& o = c.parameters.thermostat;
  p.controller = std::make_unique<ThermostatController>(c.plant, o);
  p.note = Format("on below SOC %.3f, off above %.3f", c.plant.soc_target + o.soc_on_offset,
                  c.plant.soc_target + o.soc_off_offset);
  p.details = {{"soc_on", c.plant.soc_target + o.soc_on_offset},
               {"soc_off", c.plant.soc_target + o.soc_off_offset},
               {"on_power", o.on_power}};
  return p;
}

}  // namespace dpem::controllers::detail
