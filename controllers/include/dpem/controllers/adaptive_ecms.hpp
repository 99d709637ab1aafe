// Adaptive ECMS (Guzzella & Sciarretta, sec. 7.3; Ambuehl & Guzzella 2009, Onori et al. 2016):
// ECMS whose equivalence factor follows the SOC by a PI law on the SOC error,
//
//   s_k = s_0 + K_p (SOC* - SOC_k) + K_i sum_{j<k} (SOC* - SOC_j) h,
//
// clamped to [s_min, s_max] (the integral stops growing while the factor is clamped), SOC* the
// plant's target. A low SOC raises s, so electric energy becomes dearer and the engine charges.
// Causal: the factor depends on the present and past SOC only; no shooting.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "dpem/controllers/plant.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/dp/simulate.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::controllers {

struct AdaptiveEcmsOptions {
  // The factor at zero error, s_0 (-), > 0: a value that suits most cycles, not one shot for
  // this cycle.
  double initial_equivalence_factor = 2.6;
  // Proportional gain K_p (per unit SOC), >= 0: 20 raises s by 1 for a SOC 0.05 below target.
  double proportional_gain = 20.0;
  // Integral gain K_i (per unit SOC and second), >= 0.
  double integral_gain = 0.02;
  // Limits of the factor, 0 < min < max.
  double min_equivalence_factor = 0.5;
  double max_equivalence_factor = 8.0;
  // The battery power that s weighs (see EcmsOptions::battery_signal).
  std::string battery_signal = problems::signals::kBatteryChemicalPower;

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class AdaptiveEcmsController final : public dp::Controller {
 public:
  // `plant` gives H_l and the SOC target. Throws std::invalid_argument for bad options.
  AdaptiveEcmsController(const Plant& plant, AdaptiveEcmsOptions options = {});

  std::string name() const override { return "aecms"; }
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;

  // The factor used at each stage of the last run.
  const std::vector<double>& factors() const { return factors_; }

 private:
  Plant plant_;
  AdaptiveEcmsOptions options_;
  const dp::Problem* problem_ = nullptr;
  int power_signal_ = -1;
  double integral_ = 0.0;  // sum of (SOC* - SOC_j) h
  double factor_ = 0.0;    // of the present stage
  bool clamped_ = false;
  std::vector<double> factors_;
};

// "aecms" and its table [aecms]; needs a battery SOC and a fuel.
ControllerEntry AdaptiveEcmsEntry();

}  // namespace dpem::controllers
