// The flywheel hybrid (Guzzella & Sciarretta ch. 4.3 and 5, case study 3): the mid-size car of the
// conventional problem with its engine and a flywheel on one shaft that drives the wheels through
// a continuously variable transmission; the engine runs in on-off mode at its best operating point,
// the flywheel buffers every transient and takes the braking energy.
//
//   wheels     P_w from the road load (models::Vehicle), zero at standstill
//   CVT        an infinitely variable transmission (a CVT with a geared neutral, so that the car
//              launches from a spinning flywheel without slipping a clutch): speed ratio
//              w_w / w_fw in [0, max_speed_ratio], power P_fs = P_w / eta_cvt driving,
//              P_w eta_cvt braking at the flywheel shaft (models::PowerLink)
//   engine     input on/off: on, it runs at its best point (full-load torque at engine.on_speed,
//              where the Willans line's efficiency is highest) and gives eta_e P_e* to the shaft
//              through its own fixed reduction; off, nothing (its clutch open)
//   flywheel   P_fw = P_fs - eta_e P_e (delivered), models::Flywheel: E_k+1 = E_k - h (P_fw +
//              T_loss(w) w); braking energy beyond what fills the flywheel to its top speed goes to
//              the friction brakes
//
// State: the flywheel speed, from w_0 into the final box [w_0, w_max] (charge sustaining). Input:
// engine on/off (discrete). Cost: the fuel (kg).
#pragma once

#include <string>

#include "dpem/models/cycle.hpp"
#include "dpem/models/flywheel.hpp"
#include "dpem/problems/component_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

// The reference flywheel (sources in flywheel_hybrid.cpp): 0.135 kg m^2, 15 000 .. 30 000 rpm,
// 500 kJ usable, 60 kW.
models::FlywheelParameters CarFlywheel();

struct FlywheelHybridParams {
  VehicleConfig vehicle;  // the conventional problem's mid-size car
  EngineConfig engine;    // and its 1.5 L Willans engine
  double on_speed = 3500.0 * 3.14159265358979323846 / 30.0;  // rad/s, at full-load torque
  double engine_link_efficiency = 0.95;  // engine -> flywheel shaft (fixed reduction)
  models::FlywheelParameters flywheel = CarFlywheel();
  double cvt_efficiency = 0.92;       // both directions
  double max_speed_ratio = 0.05;      // w_wheel / w_flywheel at the CVT's top ratio
  double initial_speed_share = 0.75;  // w_0 / w_max, also the final box's lower end
  int state_points = 201;             // flywheel speed grid points
  double step = 1.0;                  // s, the cycle is resampled to it when it differs
};

class FlywheelHybridProblem final : public PowertrainProblem {
 public:
  FlywheelHybridProblem() = default;
  explicit FlywheelHybridProblem(FlywheelHybridParams params) : params_(std::move(params)) {}

  std::string name() const override { return "flywheel"; }
  std::string description() const override {
    return "flywheel hybrid with a CVT (mid-size car): flywheel speed state, engine on/off at its "
           "best point";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  EnergyAccounting Accounting() const override;
  dp::Options DefaultOptions() const override;
  EngineEfficiencyMap EngineMap() const override;

  // The engine's operating point when on: speed (rad/s), torque (N m), power (W), fuel (kg/s).
  struct OnPoint {
    double speed = 0.0, torque = 0.0, power = 0.0, fuel_rate = 0.0;
  };
  OnPoint EngineOnPoint() const;

  FlywheelHybridParams& params() { return params_; }
  const FlywheelHybridParams& params() const { return params_; }

 private:
  FlywheelHybridParams params_;
};

}  // namespace dpem::problems
