// The parallel hybrid electric vehicle (Guzzella & Sciarretta ch. 4 and 7; the torque-split DP
// of ETH's DPM and of the Linkoeping teaching lab): engine and electric machine on one shaft
// before the gearbox ("pre-transmission" parallel), the engine behind a clutch.
//
// State: SOC; as options, whether the engine ran in the previous stage (for start costs) and the
// previous gear (for a shift penalty, when the DP chooses the gear): up to three states.
// Inputs: the torque split u (continuous) and, as an option, the gear (discrete).
//   Traction (shaft torque T > 0): motor T_m = u T, engine T_e = (1 - u) T; u < 0 charges the
//     battery from the engine (load-point shifting), u = 1 drives electrically.
//   Braking (T <= 0): the engine is off; u in [0, 1] is the share of the wheel braking torque
//     recovered by the motor, the friction brakes at the wheels take the rest.
// The engine runs exactly when T_e > 0 (start-stop: it is off at standstill and while coasting);
// below its idle speed the clutch slips (book 3.2.4).
#pragma once

#include <memory>
#include <string>

#include "dpem/models/arrays.hpp"
#include "dpem/problems/component_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

struct ParallelHevParams {
  VehicleConfig vehicle;
  GearboxConfig gearbox;
  EngineConfig engine;
  MachineConfig motor;
  BatteryConfig battery;
  SocConfig soc;
  double split_min = -1.0;       // lowest torque split (u < 0 charges from the engine)
  double split_max = 1.0;        // highest torque split (1 = electric only)
  int state_points = 201;        // default SOC grid points
  int input_points = 41;         // default torque-split points
  bool engine_state = false;     // add the engine on/off state (start costs; a 2-state problem)
  double start_fuel = 0.3e-3;    // kg per start when engine_state is on
  bool gear_state = false;       // add the previous gear as a state (with gear_choice = "dp")
  double shift_penalty = 1e-5;   // kg of fuel per gear change when gear_state is on
  double auxiliary_power = 0.0;  // W, from the battery
  double soc_correction_efficiency = 0.3;
  double step = 1.0;  // s, the cycle is resampled to it when it differs
};

class ParallelHevProblem final : public PowertrainProblem {
 public:
  ParallelHevProblem() = default;
  explicit ParallelHevProblem(ParallelHevParams params) : params_(std::move(params)) {}

  std::string name() const override { return "parallel"; }
  std::string description() const override {
    return "parallel HEV, mid-size car: SOC state, torque split (and gear) input";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  // The same problem over given stage conditions instead of a cycle, for stochastic DP, where a
  // "stage" is a state of a driver model: stage k runs at the mean speed speed[k] (m/s, standstill
  // below models::kStandstillSpeed) with the acceleration acceleration[k] (m/s^2) on the grade
  // grade[k] (rad; empty: flat), for one step of control.step seconds. Without a sequence there is
  // no shift hysteresis: the schedule's gear is the one it reaches shifting up from rest when
  // acceleration[k] >= 0, shifting down from the top gear otherwise; gearbox.choice = "dp" leaves
  // the gear to the DP, and "cycle" (which needs a cycle's gear column) is a ConfigError.
  dp::Problem BuildStages(const models::Array& speed, const models::Array& acceleration,
                          const models::Array& grade, const GridSettings& grids) const;
  EnergyAccounting Accounting() const override;
  std::vector<std::string> Traits() const override;
  dp::Options DefaultOptions() const override;
  EngineEfficiencyMap EngineMap() const override;

  ParallelHevParams& params() { return params_; }
  const ParallelHevParams& params() const { return params_; }

 private:
  ParallelHevParams params_;
};

}  // namespace dpem::problems
