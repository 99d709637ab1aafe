// The pneumatic hybrid engine in a small car (Guzzella & Sciarretta 5.6 and case study 8.8): a
// downsized 1.0 L engine whose cylinders reach an air tank through an extra valve, driving the
// wheels through a clutch and a 5-speed gearbox shifted by a schedule that keeps the engine speed
// in a band. There is no battery: the energy store is the tank.
//
// State: the tank pressure p_t (Pa). Inputs: the mode (discrete, models::PneumaticMode) and its
// setting s in [0, 1] (continuous). The engine speed and the crankshaft torque demand T follow
// from the cycle and the gear (clutch slip at the idle speed below it; the engine's inertia adds
// to the demand while the clutch is engaged, as in models::EvaluateConventional):
//   0 conventional    fuel only; when braking, fuel cut-off up to the friction torque and the
//                     friction brakes for the rest. s has no effect.
//   1 supercharged    fuel, and tank air beyond what the engine inducts (needed above the
//                     naturally aspirated full-load torque). s has no effect.
//   2 pneumatic motor in traction, the share s of the engine cycles runs on tank air at the
//                     demanded torque, the others fire conventionally: fuel (1 - s) m_f(T),
//                     air s m_air(T, p_t); s = 1 drives on air alone. At idle, s of the cycles
//                     idle on air.
//   3 pneumatic pump  when braking, the engine absorbs the share s of the crankshaft braking
//                     demand as a compressor (feasible while s |T| lies between the friction
//                     torque and the pump's limit at p_t), the friction brakes take the rest.
// A mode that cannot serve the stage (supercharging or motoring while braking, pumping while
// driving) is infeasible. With stop_at_standstill the engine stops whenever the vehicle stands
// still and the pneumatic motor restarts it at the next launch, which draws start_work of shaft
// work from the tank; only with the pneumatic modes disabled (modes = "conventional", the
// comparison car) is the restart left to a starter motor at no cost.
#pragma once

#include <memory>
#include <string>

#include "dpem/models/engine_willans.hpp"
#include "dpem/problems/air_tank_config.hpp"
#include "dpem/problems/component_config.hpp"
#include "dpem/problems/pneumatic_engine_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

// Defaults: the small car and gearbox are this project's choice (a B-segment car of about 1 t
// with a 1.0 L engine); the engine and the tank are the defaults of the models (see
// models/pneumatic_engine.hpp and models/air_tank.hpp).
struct PneumaticHybridParams {
  PneumaticHybridParams();

  VehicleConfig vehicle;
  GearboxConfig gearbox;
  PneumaticEngineConfig engine;
  AirTankConfig tank;
  std::string modes = "all";       // "all" four modes, or "conventional" only
  bool stop_at_standstill = true;  // stop the engine at rest, restart it pneumatically
  double start_work = 500.0;       // J of shaft work per pneumatic restart
  int state_points = 181;          // default pressure grid points
  int input_points = 11;           // default setting grid points (0..1)
  double step = 1.0;               // s
};

// The same engine restricted to its conventional mode, as a models::WillansEngine: e, p_me0 and
// V_d of the pneumatic engine, the naturally aspirated full-load torque T_na, the same speeds,
// fuel and inertia. The comparison car of models::ConventionalFuelConsumption.
models::WillansEngineParams PneumaticConventionalEngine(const PneumaticHybridParams& params);

class PneumaticHybridProblem final : public PowertrainProblem {
 public:
  PneumaticHybridProblem() = default;
  explicit PneumaticHybridProblem(PneumaticHybridParams params) : params_(std::move(params)) {}

  std::string name() const override { return "pneumatic"; }
  std::string description() const override {
    return "pneumatic hybrid engine, small car: tank pressure state, mode and setting inputs";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  EnergyAccounting Accounting() const override;
  dp::Options DefaultOptions() const override;

  PneumaticHybridParams& params() { return params_; }
  const PneumaticHybridParams& params() const { return params_; }

 private:
  PneumaticHybridParams params_;
};

}  // namespace dpem::problems
