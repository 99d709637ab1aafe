// The parallel HEV as a dp::Model (see parallel_hev.hpp for the equations' conventions).
#pragma once

#include <memory>
#include <vector>

#include "detail/soc_shift_model.hpp"
#include "dpem/dp/model.hpp"
#include "dpem/models/battery.hpp"
#include "dpem/models/electric_machine.hpp"
#include "dpem/models/engine.hpp"
#include "dpem/models/gearbox.hpp"
#include "dpem/models/vehicle.hpp"
#include "dpem/problems/parallel_hev.hpp"

namespace dpem::problems::detail {

// The demand of every stage at the wheels, and the gear the schedule (or the cycle) engages.
struct StageDemand {
  models::Array vehicle_speed, acceleration, wheel_speed, wheel_torque;
  models::Mask standstill;
  models::GearArray gear;  // empty when the DP chooses the gear
};

// The operating point of every input combination of a stage, before the battery.
struct ParallelOperation {
  models::Array shaft_speed, engine_speed, engine_torque, motor_torque, fuel_rate,
      motor_electric_power, battery_power, engine_on, gear, wheel_power, friction_brake_power,
      gearbox_loss, clutch_loss, inertia_power;
  models::Mask feasible, engine_feasible, motor_feasible;
  void Resize(Eigen::Index n);
};

class ParallelHevModel final : public SocShiftModel {
 public:
  ParallelHevModel(const ParallelHevParams& params, StageDemand demand);

  int num_states() const override { return 1 + (engine_state_ ? 1 : 0) + (gear_state_ ? 1 : 0); }
  int num_inputs() const override { return gear_by_dp_ ? 2 : 1; }
  std::vector<std::string> signal_names() const override;
  int num_stage_values() const override { return 5; }
  void PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                    double* stage_values) const override;
  // The SOC shift (SocShiftModel) beside the engine and previous-gear states: the SOC change, the
  // fuel plus the start and shift costs, and the next flag and gear depend on the input and the
  // present flag and gear only.
  bool StateShift(const dp::Stage& stage, const dp::InputSet& inputs, const double* stage_values,
                  const double* labels, double* const* next, double* cost,
                  uint8_t* feasible) const override;
  // A SOC-dependent battery's OCV and resistances, once per stage and state.
  int num_node_values() const override;
  // The SOC is read once per group (EvaluateSocPairs); the discrete states per pair.
  bool reads_pair_states() const override { return engine_state_ || gear_state_; }
  void PrepareNodes(const dp::Stage& stage, const dp::StateSet& states,
                    double* node_values) const override;
  void Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const override;

  // The operating points of n input combinations at stage k (split[i], gear[i] or the stage's).
  void Operate(int k, const double* split, const double* gear, Eigen::Index n,
               ParallelOperation& op) const;

  const models::Battery& battery() const { return battery_; }
  bool constant_battery() const { return constant_battery_; }

 private:
  bool SocShiftHolds() const override {
    return constant_battery_ && !engine_state_ && !gear_state_;
  }
  // Stage values: the SOC problems' common layout (soc_pairs.hpp), then the gear engaged (0 at
  // rest).
  static constexpr int kGear = 4;

  // The discrete states after the SOC: start and shift costs, and their next values.
  void DiscreteStates(const double* const* x, double* const* x_next, const double* on,
                      const double* gear, const int32_t* index, int64_t count, double* cost) const;

  void EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const;

  ParallelHevParams params_;
  StageDemand demand_;
  std::shared_ptr<const models::Engine> engine_;
  models::ElectricMachine motor_;
  models::Battery battery_;
  models::Gearbox gearbox_;
  bool gear_by_dp_;
  bool engine_state_;
  bool gear_state_;
  int engine_index_ = -1, gear_index_ = -1;  // of those states, or -1
  bool constant_battery_;
  double ocv_, r_dis_, r_chg_;              // of a constant battery
  double motor_inertia_torque_per_accel_;   // (Theta_m / r_w), times gamma a gives torque
  double engine_inertia_torque_per_accel_;  // (Theta_e / r_w)
};

}  // namespace dpem::problems::detail
