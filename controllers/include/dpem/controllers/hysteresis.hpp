// An engine switched on and off by the energy in its store, with hysteresis (the thermostat
// strategy of Guzzella & Sciarretta, sec. 7.2, on any store): on when the store falls below
// on_below, off when it rises above off_above, both as shares of the store's final box (0 its
// lower end, 1 its upper end). In the flywheel hybrid the engine, on, charges the flywheel at its
// best point, and the flywheel drives the car and takes its braking energy. Among the feasible
// inputs with the engine as decided it takes the cheapest; when none is feasible, the other
// state's cheapest. Causal; it remembers whether the engine is on.
#pragma once

#include <span>
#include <string>

#include "dpem/controllers/registry.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::controllers {

struct HysteresisOptions {
  double on_below = 0.2;   // share of the final box, < off_above
  double off_above = 0.9;  // share of the final box

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class HysteresisController final : public dp::Controller {
 public:
  HysteresisController(int store_state, HysteresisOptions options);

  std::string name() const override { return "hysteresis"; }
  // Resolves the engine_on signal; throws std::invalid_argument when the model has none.
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;

 private:
  int store_state_;
  HysteresisOptions options_;
  const dp::Problem* problem_ = nullptr;
  int engine_on_ = -1;
  double on_level_ = 0.0, off_level_ = 0.0;
  bool on_ = false;
};

// "hysteresis" and its table [hysteresis]: needs an energy store, a fuel and the input and
// signal engine_on.
ControllerEntry HysteresisEntry();

}  // namespace dpem::controllers
