#include "dpem/controllers/series_rules.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "detail/candidates.hpp"
#include "detail/rule_signals.hpp"

namespace dpem::controllers {

namespace {

using detail::Signal;

// The cheapest feasible candidate with the engine off, -1 if there is none.
int64_t EngineOff(const dp::StageEvaluation& e, int engine_on) {
  return detail::CheapestWithEngine(e, engine_on, false);
}

// The battery power with the engine off (the demand at the bus), read from the first engine-off
// candidate feasible or not; NaN when no candidate has the engine off.
double DemandAtBus(const dp::StageEvaluation& e, int engine_on, int battery_power) {
  for (int64_t i = 0; i < e.size; ++i) {
    if (Signal(e, engine_on, i) < 0.5) return Signal(e, battery_power, i);
  }
  return NAN;
}

}  // namespace

std::string ThermostatOptions::Validate() const {
  if (!std::isfinite(soc_on_offset)) return "ThermostatOptions.soc_on_offset must be finite";
  if (!(soc_off_offset > soc_on_offset)) {
    return "ThermostatOptions.soc_off_offset must exceed soc_on_offset";
  }
  if (!(on_power >= 0.0)) return "ThermostatOptions.on_power must be >= 0";
  return "";
}

ThermostatController::ThermostatController(const Plant& plant, ThermostatOptions options)
    : plant_(plant), options_(options) {
  for (const std::string& bad : {plant_.Validate(), options_.Validate()}) {
    if (!bad.empty()) throw std::invalid_argument(bad);
  }
}

void ThermostatController::Reset(const dp::Problem& problem) {
  problem_ = &problem;
  const detail::RuleSignals s = detail::RuleSignals::Resolve(problem, "thermostat");
  engine_on_ = s.engine_on;
  engine_power_ = s.engine_power;
  fuel_rate_ = s.fuel_rate;
  battery_power_ = s.battery_power;
  on_ = false;
}

bool ThermostatController::Decide(const dp::Stage& stage, std::span<const double> x,
                                  dp::StageEvaluator& evaluator, std::span<double> u) {
  const double soc = x[static_cast<std::size_t>(plant_.soc_state)];
  if (soc < plant_.soc_target + options_.soc_on_offset) on_ = true;
  if (soc > plant_.soc_target + options_.soc_off_offset) on_ = false;
  const dp::StageEvaluation& e = evaluator.EvaluateGrid(stage.k, x);
  int64_t c = on_ ? -1 : EngineOff(e, engine_on_);
  if (c < 0) {
    // On (or off is infeasible: the battery cannot cover the demand alone).
    auto running = [&](int64_t i) {
      return Signal(e, engine_on_, i) > 0.5 && Signal(e, engine_power_, i) > 0.0;
    };
    if (options_.on_power > 0.0) {
      c = detail::ClosestToTarget(e, engine_power_, options_.on_power, running);
    } else {
      // The genset's best point: most electric power gained per unit of fuel power.
      const double demand = DemandAtBus(e, engine_on_, battery_power_);
      double best = -INFINITY;
      for (int64_t i = 0; i < e.size; ++i) {
        if (!e.feasible[static_cast<std::size_t>(i)] || !running(i)) continue;
        const double fuel_power = Signal(e, fuel_rate_, i) * plant_.fuel_lower_heating_value;
        const double efficiency = (demand - Signal(e, battery_power_, i)) / fuel_power;
        if (fuel_power > 0.0 && efficiency > best) {
          best = efficiency;
          c = i;
        }
      }
    }
    if (c < 0) c = EngineOff(e, engine_on_);
  }
  if (c < 0) return false;
  detail::SetGridInput(*problem_, c, u.data());
  return true;
}

std::string PowerFollowerOptions::Validate() const {
  if (!(shift_power >= 0.0) || !std::isfinite(shift_power)) {
    return "PowerFollowerOptions.shift_power must be finite and >= 0";
  }
  if (!(soc_band > 0.0)) return "PowerFollowerOptions.soc_band must be > 0";
  if (!(on_power >= 0.0)) return "PowerFollowerOptions.on_power must be >= 0";
  return "";
}

PowerFollowerController::PowerFollowerController(const Plant& plant, PowerFollowerOptions options)
    : plant_(plant), options_(options) {
  for (const std::string& bad : {plant_.Validate(), options_.Validate()}) {
    if (!bad.empty()) throw std::invalid_argument(bad);
  }
}

void PowerFollowerController::Reset(const dp::Problem& problem) {
  problem_ = &problem;
  const detail::RuleSignals s = detail::RuleSignals::Resolve(problem, "follower");
  engine_on_ = s.engine_on;
  battery_power_ = s.battery_power;
}

bool PowerFollowerController::Decide(const dp::Stage& stage, std::span<const double> x,
                                     dp::StageEvaluator& evaluator, std::span<double> u) {
  const double soc = x[static_cast<std::size_t>(plant_.soc_state)];
  const dp::StageEvaluation& e = evaluator.EvaluateGrid(stage.k, x);
  const double demand = DemandAtBus(e, engine_on_, battery_power_);
  const bool run = !(demand <= options_.on_power) || soc < plant_.soc_target - options_.soc_band;
  int64_t c = run ? -1 : EngineOff(e, engine_on_);
  if (c < 0) {
    const double error = std::clamp((plant_.soc_target - soc) / options_.soc_band, -1.0, 1.0);
    const double target_power = -options_.shift_power * error;
    auto running = [&](int64_t i) { return Signal(e, engine_on_, i) > 0.5; };
    c = detail::ClosestToTarget(e, battery_power_, target_power, running);
    if (c < 0) c = EngineOff(e, engine_on_);
  }
  if (c < 0) return false;
  detail::SetGridInput(*problem_, c, u.data());
  return true;
}

}  // namespace dpem::controllers
