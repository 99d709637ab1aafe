// The power-split HEV as a dp::Model (see power_split.hpp for the conventions).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "detail/parallel_hev_model.hpp"
#include "detail/soc_shift_model.hpp"
#include "dpem/dp/model.hpp"
#include "dpem/models/battery.hpp"
#include "dpem/models/electric_machine.hpp"
#include "dpem/models/engine.hpp"
#include "dpem/models/planetary_gear.hpp"
#include "dpem/problems/power_split.hpp"

namespace dpem::problems::detail {

// The operating point of every (engine speed, engine torque) combination of a stage, before the
// battery.
struct SplitOperation {
  models::Array engine_speed, engine_torque, engine_on, engine_firing, fuel_rate;
  models::Array ring_speed, ring_torque, generator_speed, generator_torque, generator_power,
      motor_torque, motor_power, battery_power, wheel_power, friction_brake_power, final_drive_loss,
      inertia_power;
  models::Array scratch, max_torque, min_torque;  // MG2 limits at the ring speed
  models::Mask feasible, engine_feasible, generator_feasible, motor_feasible;
  models::PowerSplitPoint split;
  void Resize(Eigen::Index n);
};

class PowerSplitModel final : public SocShiftModel {
 public:
  PowerSplitModel(const PowerSplitParams& params, StageDemand demand);

  int num_states() const override { return engine_state_ ? 2 : 1; }
  int num_inputs() const override { return 2; }
  std::vector<std::string> signal_names() const override;
  int num_stage_values() const override { return 4; }
  void PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                    double* stage_values) const override;
  // A SOC-dependent battery's OCV and resistances, once per stage and state.
  int num_node_values() const override;
  // The SOC is read once per group (EvaluateSocPairs); the discrete states per pair.
  bool reads_pair_states() const override { return engine_state_; }
  void PrepareNodes(const dp::Stage& stage, const dp::StateSet& states,
                    double* node_values) const override;
  void Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const override;
  // The SOC shift (SocShiftModel) beside the engine on/off state: the start cost depends on the
  // flag only.
  bool StateShift(const dp::Stage& stage, const dp::InputSet& inputs, const double* stage_values,
                  const double* labels, double* const* next, double* cost,
                  uint8_t* feasible) const override;

  // The operating points of n combinations (engine speed[i], engine torque[i]) at stage k.
  void Operate(int k, const double* speed, const double* torque, Eigen::Index n,
               SplitOperation& op) const;

  const models::Engine& engine() const { return *engine_; }
  const models::PlanetaryGear& gear() const { return gear_; }

 private:
  bool SocShiftHolds() const override { return constant_battery_ && !engine_state_; }
  // Stage values: the SOC problems' common layout (soc_pairs.hpp), kEngineOn holding whether the
  // engine turns.

  void EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const;

  PowerSplitParams params_;
  StageDemand demand_;
  std::shared_ptr<const models::Engine> engine_;
  models::ElectricMachine generator_;
  models::ElectricMachine motor_;
  models::Battery battery_;
  models::PlanetaryGear gear_;
  bool engine_state_;
  bool constant_battery_;
  double ocv_, r_dis_, r_chg_;  // of a constant battery
};

}  // namespace dpem::problems::detail
