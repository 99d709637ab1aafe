// Shooting for an equivalence factor (Guzzella & Sciarretta, sec. 7.3): the constant s of ECMS,
// or the initial co-state of PMP, such that the final SOC meets its target. The final SOC rises
// with s (a dearer battery makes the strategy charge), so the factor is bracketed and bisected,
// one whole-cycle simulation per iteration. Not causal: it knows the cycle in advance, which is
// what makes these strategies a benchmark rather than a real-time controller.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dpem/controllers/plant.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::controllers {

struct ShootingOptions {
  // The initial bracket of the factor, 0 < lower < upper. When the final SOC is already above
  // the window at `lower` (below it at `upper`) the bracket is widened, halving the lower (doubling
  // the upper) end up to `max_expansions` times.
  double lower = 1.0;
  double upper = 4.0;
  int max_expansions = 6;
  // The window the final SOC must land in: [soc_target, soc_target + soc_tolerance] (clipped to the
  // final box), > 0. It sits above the target, so a hit lies inside a charge-sustaining box.
  double soc_tolerance = 2e-3;
  // Bisection stops when the bracket is narrower than this (the final SOC can jump with s on a
  // grid of inputs; the upper end of the last bracket is then returned), > 0.
  double factor_tolerance = 1e-6;
  // At most this many simulations in all, >= 2.
  int max_iterations = 60;
  // Called before every simulation; may throw to stop the shooting (a pending Ctrl-C or signal:
  // the command line and Python stop there rather than after all runs). Empty: not called.
  std::function<void()> before_run;

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

struct ShootingIteration {
  double factor = 0.0;
  bool completed = false;  // the run reached the end of the cycle
  double final_soc = 0.0;  // at the end, or where the run stopped
  double cost = 0.0;       // of the run (NaN when it did not complete)
};

struct ShootingResult {
  enum class Outcome {
    kHit,      // the final SOC landed in the window
    kJumped,   // it jumps across the window as the factor grows (inputs on a grid)
    kClosest,  // no factor in the widened bracket reached the target
    kNoRun,    // no run completed the cycle
  };
  // The final SOC landed in the window.
  bool converged = false;
  Outcome outcome = Outcome::kNoRun;
  // The factor returned: the hit, else the end of the last bracket whose run ended at or above
  // the target (if any did), else the factor whose final SOC came closest.
  double factor = 0.0;
  std::vector<ShootingIteration> iterations;
  // The run with `factor`.
  dp::SimulationResult run;
  std::string message;          // how it ended, in a sentence
  int64_t pairs_evaluated = 0;  // over all runs
  double seconds = 0.0;         // over all runs

  int num_iterations() const { return static_cast<int>(iterations.size()); }
  // One line per iteration: factor, final SOC, cost.
  std::string Report() const;
};

// Builds the controller for a factor (ECMS with s, PMP with s_0 = -lambda_0 H_l / (Q_0 U_oc)).
using FactorController = std::function<std::unique_ptr<dp::Controller>(double factor)>;

// Shoots the factor so that the final SOC of `plant` lands in the window. Bad options throw
// std::invalid_argument.
ShootingResult ShootFinalSoc(const dp::Problem& problem, const Plant& plant,
                             const FactorController& make, const ShootingOptions& options = {});

}  // namespace dpem::controllers
