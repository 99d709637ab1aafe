// Pontryagin's minimum principle as a forward strategy (Guzzella & Sciarretta, sec. 7.3; Kim,
// Cha & Peng 2011): at every stage take the input of the problem's grid that minimizes the
// Hamiltonian
//
//   H_k(u) = g_k(x_k, u) + lambda_k (SOC_k+1(x_k, u) - SOC_k),
//
// and carry the co-state forward by its discrete dynamics at the chosen input,
//
//   lambda_k+1 = (lambda_k - dg_k/dSOC) / (dSOC_k+1/dSOC),
//
// (the discrete form of dlambda/dt = -dH/dSOC), whose derivatives come from the problem's own
// model by a central difference at SOC +- soc_step. Where the OCV and the resistance do not
// depend on the SOC, dSOC_k+1/dSOC = 1 and the co-state is constant: PMP is then ECMS with
// s = -lambda H_l / (Q_0 U_oc). The co-state is stated in that unit, as an equivalence factor.
// Causal given lambda_0; the initial co-state that meets the final SOC target is found by
// shooting (shooting.hpp), which is not causal.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "dpem/controllers/plant.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::controllers {

struct PmpOptions {
  // The initial co-state as an equivalence factor s_0 = -lambda_0 H_l / (Q_0 U_oc) (-), > 0.
  // Ignored when the comparison shoots it.
  double initial_equivalence_factor = 2.5;
  // Half step (in SOC) of the central difference that gives the co-state dynamics, > 0.
  double soc_step = 1e-4;
  // For the comparison's preparation: shoot the initial co-state (not causal); false runs the
  // given one. The controller itself does not read it.
  bool shoot = true;

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class PmpController final : public dp::Controller {
 public:
  // `plant` gives the SOC state, H_l and Q_0 U_oc. Throws std::invalid_argument for bad options.
  PmpController(const Plant& plant, PmpOptions options = {});

  std::string name() const override { return "pmp"; }
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;
  void Observe(const dp::Stage& stage, std::span<const double> x_next) override;

  // The co-state lambda_k (kg of fuel per unit SOC) at each stage of the last run, and the same
  // as an equivalence factor.
  const std::vector<double>& costates() const { return costates_; }
  std::vector<double> EquivalenceFactors() const;
  // lambda for an equivalence factor s, and back.
  double CostateOf(double equivalence_factor) const;
  double EquivalenceFactorOf(double costate) const;

 private:
  // dSOC_k+1/dSOC and dg_k/dSOC at (x, u) by central (or, at an edge, one-sided) differences.
  void Derivatives(int k, std::span<const double> x, dp::StageEvaluator& evaluator,
                   double center_next, double center_cost, double* dnext, double* dcost);

  Plant plant_;
  PmpOptions options_;
  const dp::Problem* problem_ = nullptr;
  double lambda_ = 0.0;
  double lambda_next_ = 0.0;
  std::vector<double> u_, shifted_;
  std::vector<double> costates_;
};

// "pmp", its table [pmp] and the [shooting] it shares with ECMS; needs a battery SOC and a fuel.
ControllerEntry PmpEntry();

}  // namespace dpem::controllers
