// The equivalent consumption minimization strategy (Guzzella & Sciarretta, sec. 7.3; Paganelli et
// al. 2002): at every stage, among the inputs of the problem's own grid that are feasible at the
// present state, take the one that minimizes the equivalent fuel
//
//   g_k(x, u) + s h P(u) / H_l,
//
// g_k the stage cost (the fuel of the stage, start fuel included), P the battery power the factor
// weighs (W, > 0 discharging), h the step and s the equivalence factor: the fuel worth of a joule
// taken from the battery, in units of the fuel's heating value. Causal: it sees the present
// stage and state only. A constant s that makes the final SOC meet its target is found by
// shooting (shooting.hpp), which is not causal: it runs the whole cycle repeatedly.
#pragma once

#include <span>
#include <string>

#include "dpem/controllers/plant.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/dp/simulate.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::controllers {

struct EcmsOptions {
  // The equivalence factor s (-), > 0: typically 2 to 3 (the inverse of the mean efficiency with
  // which fuel becomes battery energy and back). Ignored when the comparison shoots it.
  double equivalence_factor = 2.5;
  // The battery power that s weighs, a model signal: the chemical power U_oc I (the default: it
  // is proportional to the SOC change when U_oc is constant, so that ECMS then equals PMP, and it
  // charges the battery's internal losses to the electric path) or "battery_power" (the power at
  // the terminals, as in much of the literature).
  std::string battery_signal = problems::signals::kBatteryChemicalPower;
  // For the comparison's preparation: shoot s so that the final SOC meets the target (not
  // causal); false runs the given factor. The controller itself does not read it.
  bool shoot = true;

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class EcmsController final : public dp::Controller {
 public:
  // `plant` gives H_l. Throws std::invalid_argument for bad options.
  EcmsController(const Plant& plant, EcmsOptions options = {});

  std::string name() const override { return "ecms"; }
  // Resolves the battery signal; throws std::invalid_argument when the model does not record it.
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;

  double equivalence_factor() const { return options_.equivalence_factor; }
  const EcmsOptions& options() const { return options_; }

 private:
  Plant plant_;
  EcmsOptions options_;
  const dp::Problem* problem_ = nullptr;
  int power_signal_ = -1;
};

// "ecms", its table [ecms] and the [shooting] it shares with PMP; needs a battery SOC and a fuel.
ControllerEntry EcmsEntry();

}  // namespace dpem::controllers
