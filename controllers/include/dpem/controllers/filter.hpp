// A frequency split between a battery and a fast store (a supercapacitor behind a DC/DC): the
// battery supplies the low-pass-filtered demand at the bus and the store everything faster, so
// that the battery's current peaks, and with them its losses and ageing, are shaved (Guzzella &
// Sciarretta, sec. 4.6). A band feedback keeps the store near its target: the battery aims at
//
//   P_b* = P_lp + shift_power * clamp((x* - x) / (band * (x_max - x_min)), -1, 1),
//
// P_lp the demand filtered with the time constant tau, P_lp,k+1 = P_lp,k + h (P_k - P_lp,k) /
// (tau + h), x the store's state (the capacitor voltage), x* = the final box's lower end plus
// `target` of its width, [x_min, x_max] its grid. Among the feasible inputs of the problem's grid
// it takes the one whose battery power comes closest to P_b*. Causal; it remembers P_lp.
#pragma once

#include <span>
#include <string>

#include "dpem/controllers/registry.hpp"
#include "dpem/dp/simulate.hpp"

namespace dpem::controllers {

struct FilterOptions {
  double time_constant = 60.0;  // tau (s), > 0
  double shift_power = 3e3;     // W, >= 0, at the edge of the band
  double band = 0.25;           // half width as a share of the store's grid, > 0
  double target = 0.5;          // x* as a share of the final box, in [0, 1]

  // Describes the first bad field by name, or returns "".
  std::string Validate() const;
};

class FilterController final : public dp::Controller {
 public:
  // `store_state` is the fast store's state; the problem records the signals battery_power
  // (W at the terminals, > 0 discharging) and dcdc_power (W the store's converter gives the bus).
  FilterController(int store_state, FilterOptions options);

  std::string name() const override { return "filter"; }
  void Reset(const dp::Problem& problem) override;
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override;

 private:
  int store_state_;
  FilterOptions options_;
  const dp::Problem* problem_ = nullptr;
  int battery_power_ = -1, dcdc_power_ = -1;
  double target_ = 0.0, band_ = 1.0, filtered_ = 0.0;
};

// "filter" and its table [filter]: needs an energy store, the input and signal dcdc_power and the
// signal battery_power.
ControllerEntry FilterEntry();

}  // namespace dpem::controllers
