// Cruising at one constant speed over a route (the baseline of eco-driving, Guzzella &
// Sciarretta, case study 5): a problem whose stage is a distance step, with the states `speed`
// and `time`, drives a launch at `acceleration` up to the cruising speed, holds it, and stops at
// the same deceleration at the end of the route, below the route's per-stage speed bounds. At each
// step it finds the input (the wheel force) that reaches the profile's speed at the step's end by
// bisection on the model itself, so it needs no knowledge of the vehicle. Its speed is shot (not
// causal: whole runs of the route) so that it arrives at the time state's final box lower end plus
// `arrival` of its width.
#pragma once

#include <span>
#include <string>

#include "dpem/controllers/registry.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::controllers {

struct CruiseOptions {
  double acceleration = 1.0;  // m/s^2 of the launch and the stop, > 0
  double arrival = 0.9;       // the arrival time aimed at, as a share of the time's final box
  int max_runs = 60;          // simulations of the shooting, >= 2

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class CruiseController final : public dp::Controller {
 public:
  // Throws std::invalid_argument for bad options or a speed <= 0.
  CruiseController(double cruise_speed, CruiseOptions options);

  std::string name() const override { return "cruise"; }
  // Resolves the speed state; throws std::invalid_argument when the problem has none.
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;

  // The speed profile's value at the end of stage k (m/s).
  double TargetSpeed(int k) const;

 private:
  double cruise_speed_;
  CruiseOptions options_;
  const dp::Problem* problem_ = nullptr;
  int speed_state_ = -1;
  double route_length_ = 0.0, step_ = 0.0;
  int num_stages_ = 0;
  std::vector<double> input_;
};

// "cruise" and its table [cruise]: needs the states speed and time and one input.
ControllerEntry CruiseEntry();

}  // namespace dpem::controllers
