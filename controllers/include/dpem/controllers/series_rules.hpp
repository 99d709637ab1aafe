// Rule-based controllers for the series HEV (Guzzella & Sciarretta, sec. 7.2), whose input sets
// the engine-generator (genset) power:
//
//   thermostat      the genset runs at one fixed operating point, its most efficient one, or is
//                   off, switched by the SOC with hysteresis: on below target + soc_on_offset,
//                   off above target + soc_off_offset (the battery covers every transient);
//   power follower  the genset follows the electric demand at the bus, shifted by the SOC: it
//                   aims at the battery power P* = -shift_power * clamp((SOC* - SOC) / soc_band,
//                   -1, 1); it runs while the demand exceeds on_power or the SOC is below
//                   target - soc_band, and is off otherwise (a small demand is cheaper
//                   from the battery).
//
// Both choose among the feasible inputs of the problem's own grid by the candidates' signals
// (engine_on, engine_power, fuel_rate, battery_power), so any problem that records these works.
// Causal; the thermostat remembers its on/off state.
#pragma once

#include <span>
#include <string>

#include "dpem/controllers/plant.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::controllers {

struct ThermostatOptions {
  // The genset turns on when the SOC falls below target + soc_on_offset ...
  double soc_on_offset = -0.02;
  // ... and off when it rises above target + soc_off_offset (> soc_on_offset).
  double soc_off_offset = 0.02;
  // Engine power while on (W), >= 0; 0 takes the candidate at which the genset turns fuel into
  // electric power most efficiently.
  double on_power = 0.0;

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class ThermostatController final : public dp::Controller {
 public:
  // Throws std::invalid_argument for bad options.
  ThermostatController(const Plant& plant, ThermostatOptions options = {});

  std::string name() const override { return "thermostat"; }
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;

 private:
  Plant plant_;
  ThermostatOptions options_;
  const dp::Problem* problem_ = nullptr;
  int engine_on_ = -1, engine_power_ = -1, fuel_rate_ = -1, battery_power_ = -1;
  bool on_ = false;
};

struct PowerFollowerOptions {
  // Battery power aimed at at the edge of the SOC band (W), >= 0.
  double shift_power = 20e3;
  // Half width of the SOC band (-), > 0.
  double soc_band = 0.05;
  // The genset runs while the demand at the bus exceeds this (W), >= 0.
  double on_power = 15e3;

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class PowerFollowerController final : public dp::Controller {
 public:
  // Throws std::invalid_argument for bad options.
  PowerFollowerController(const Plant& plant, PowerFollowerOptions options = {});

  std::string name() const override { return "follower"; }
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;

 private:
  Plant plant_;
  PowerFollowerOptions options_;
  const dp::Problem* problem_ = nullptr;
  int engine_on_ = -1, battery_power_ = -1;
};

// "rule" for a genset (the power follower, its table [follower]) and "thermostat" (its table
// [thermostat]); both need a battery SOC, a fuel, the trait genset and the signals they read.
ControllerEntry PowerFollowerEntry();
ControllerEntry ThermostatEntry();

}  // namespace dpem::controllers
