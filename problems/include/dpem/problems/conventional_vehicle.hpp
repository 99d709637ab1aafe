// The conventional vehicle with the gear chosen by DP (Guzzella & Sciarretta ch. 3 and the
// gear-shift case studies of ch. 8): engine, clutch and fixed-ratio gearbox as in the book's
// sec. 3.3 fuel consumption (models::EvaluateConventional), the gear of every stage an input.
//
// Input: the gear g, discrete in 0..n. Neutral (0) is the gear at standstill and only there;
//   while the vehicle moves it is in one of the gears 1..n.
// State: the gear engaged in the previous stage (0..n, starting in neutral). It carries the
//   shift penalty: a stage costs its fuel plus `shift_penalty` (kg of fuel equivalent) when it
//   engages another driving gear than the previous stage (engaging gear 1 from neutral at a
//   launch, or neutral when stopping, is not a shift). The state is always there, also with the
//   penalty 0 (where it does not change the fuel optimum): it costs (n+1)^2 pairs per stage, gives
//   the trajectory a meaningful state column, and keeps one problem structure for every penalty, so
//   that results with and without penalty compare like with like.
// Driving rules on top of the book's chain: the clutch may slip only in first gear (a launch);
//   in gears 2..n the engine must turn at least at its idle speed whenever it drives (otherwise
//   the DP would slip the clutch in top gear at walking pace, which the quasistatic fuel model
//   rewards). With the clutch open (braking below idle speed) any gear is allowed.
// At standstill the engine idles, or is off with the start-stop option.
// gearbox.gear_choice = "schedule" or "cycle" restricts every stage to that gear: the DP then
// only evaluates that gear sequence (the reference the optimum is compared with).
#pragma once

#include <string>

#include "dpem/problems/component_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

// The gearbox block of this problem: the mid-size car's five gears, chosen by DP.
inline GearboxConfig GearsChosenByDp() {
  GearboxConfig g;
  g.choice = "dp";
  return g;
}

// Defaults: the mid-size car of ../shared/data/vehicles/README.md with its Willans engine.
struct ConventionalParams {
  VehicleConfig vehicle;
  GearboxConfig gearbox = GearsChosenByDp();
  EngineConfig engine;
  bool start_stop = false;  // engine off at standstill instead of idling
  // kg of fuel equivalent per shift between driving gears. The default, 0.01 g, is far below the
  // fuel of a stage: it leaves the fuel optimum as it is and only breaks the ties between gears
  // of equal fuel (braking with the fuel cut off in any gear), which without it go to the lowest
  // gear and make the optimal gear trace hunt. 0 is the pure fuel optimum.
  double shift_penalty = 1e-5;
  double step = 1.0;  // s, the cycle is resampled to it when it differs
};

// The option of the issue: the 1.0 L 41 kW map engine of ../shared/data/components (ADVISOR
// FC_SI41_emis, see models::Geo1LEngineProperties) in the mid-size body, lightened to 1200 kg:
// from about 1400 kg on (the 1500 kg of the reference car included) the 41 kW engine cannot
// follow the NEDC's acceleration from 100 to 120 km/h in any gear (see problems/README.md).
ConventionalParams SmallCarWithGeoEngine();

class ConventionalProblem final : public PowertrainProblem {
 public:
  ConventionalProblem() = default;
  explicit ConventionalProblem(ConventionalParams params) : params_(std::move(params)) {}

  std::string name() const override { return "conventional"; }
  std::string description() const override {
    return "conventional car, mid-size: gear chosen by DP, previous gear as state (shift penalty)";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  EnergyAccounting Accounting() const override;
  EngineEfficiencyMap EngineMap() const override;

  ConventionalParams& params() { return params_; }
  const ConventionalParams& params() const { return params_; }

 private:
  ConventionalParams params_;
};

}  // namespace dpem::problems
