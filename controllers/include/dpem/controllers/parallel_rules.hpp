// A rule-based controller for the parallel HEV (Guzzella & Sciarretta, sec. 7.2: heuristic
// strategies with thresholds on power, speed and SOC; the "electric assist" strategy of ADVISOR):
//
//   braking (wheel power <= 0)  engine off; recover as much as the machine and the battery allow
//                               (or up to max_regen_power), the friction brakes take the rest;
//   electric launch             engine off while the vehicle is slower than launch_speed, the
//                               wheel power below launch_power and the SOC above
//                               target - launch_soc_margin;
//   electric drive              engine off at any speed while the wheel power is below
//                               electric_power and the SOC above the target;
//   otherwise                   engine on, its load point shifted by the SOC: the machine aims at
//                               the battery power P* = -shift_power * clamp((SOC* - SOC) /
//                               soc_band, -1, 1), charging below the target and assisting above,
//                               but never so much that the engine torque drops below
//                               min_engine_torque (a low load is where an engine is least
//                               efficient); where the engine cannot deliver, the machine fills in.
//
// The rules choose among the feasible inputs of the problem's own grid by the candidates'
// signals (engine_on, battery_power, wheel_power, vehicle_speed), so they follow the same limits
// as DP. Causal and memoryless.
#pragma once

#include <span>
#include <string>

#include "dpem/controllers/plant.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::controllers {

struct ParallelRuleOptions {
  // Electric launch below this vehicle speed (m/s), >= 0. 20 km/h.
  double launch_speed = 20.0 / 3.6;
  // ... and below this wheel power (W), >= 0.
  double launch_power = 8e3;
  // ... while the SOC is above target - this margin, >= 0.
  double launch_soc_margin = 0.03;
  // Electric drive at any speed below this wheel power (W) while the SOC is above the target, >= 0.
  double electric_power = 3e3;
  // The load-point shift keeps the engine torque at or above this (N m), >= 0: about a third of
  // the reference engine's full load.
  double min_engine_torque = 35.0;
  // Battery power of the load-point shift at the edge of the SOC band (W), >= 0.
  double shift_power = 8e3;
  // Half width of the SOC band over which the shift ramps from full charge to full assist, > 0.
  double soc_band = 0.05;
  // Most power recovered while braking (W at the battery), > 0; inf: as much as the limits allow.
  double max_regen_power = INFINITY;

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class ParallelRuleController final : public dp::Controller {
 public:
  // `plant` gives the SOC state and target. Throws std::invalid_argument for bad options.
  ParallelRuleController(const Plant& plant, ParallelRuleOptions options = {});

  std::string name() const override { return "rule"; }
  // Resolves the signals; throws std::invalid_argument when the model lacks one.
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;

 private:
  Plant plant_;
  ParallelRuleOptions options_;
  const dp::Problem* problem_ = nullptr;
  int engine_on_ = -1, engine_torque_ = -1, battery_power_ = -1, wheel_power_ = -1,
      vehicle_speed_ = -1;
};

// "rule" for a parallel drivetrain, its table [rule]; needs a battery SOC, a fuel, the trait
// parallel_drivetrain and the signals it reads.
ControllerEntry ParallelRuleEntry();

}  // namespace dpem::controllers
