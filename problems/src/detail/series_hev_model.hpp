// The series HEV as a dp::Model (see series_hev.hpp for the equations). The traction side
// depends on the stage only and is evaluated for all stages at construction; the genset depends
// on the input only; the battery joins them per (state, input) pair.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "detail/electric_traction.hpp"
#include "detail/soc_shift_model.hpp"
#include "dpem/dp/model.hpp"
#include "dpem/models/battery.hpp"
#include "dpem/models/electric_machine.hpp"
#include "dpem/models/engine.hpp"
#include "dpem/models/engine_operating_line.hpp"
#include "dpem/models/vehicle.hpp"
#include "dpem/problems/series_hev.hpp"

namespace dpem::problems::detail {

// Per stage: the wheels, the reduction, the traction motor and the friction brakes.
using SeriesTraction = ElectricTraction;

SeriesTraction MakeSeriesTraction(const SeriesHevParams& params, const models::Cycle& cycle,
                                  const models::ElectricMachine& motor);

// The genset at a set of inputs.
struct GensetOperation {
  models::Array speed, torque, generator_torque, fuel_rate, generator_power, engine_on;
  models::Mask feasible, generator_feasible;
  void Resize(Eigen::Index n);
};

class SeriesHevModel final : public SocShiftModel {
 public:
  SeriesHevModel(const SeriesHevParams& params, SeriesTraction traction,
                 std::shared_ptr<const models::Engine> engine, models::OperatingLine line,
                 double max_power);

  int num_states() const override { return engine_state_ ? 2 : 1; }
  int num_inputs() const override { return engine_state_ ? 2 : 1; }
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

  // The genset at n inputs: engine power[i] and, with the engine state, on[i] (else nullptr).
  void Genset(const double* power, const double* on, Eigen::Index n, GensetOperation& op) const;

  const SeriesTraction& traction() const { return traction_; }
  const models::Battery& battery() const { return battery_; }

 private:
  bool SocShiftHolds() const override { return constant_battery_ && !engine_state_; }
  // Stage values: the SOC problems' common layout (kSocChangeOrPower, kFuel, kFeasible,
  // kEngineOn of soc_pairs.hpp).

  void EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const;

  SeriesTraction traction_;
  std::shared_ptr<const models::Engine> engine_;
  models::OperatingLine line_;
  double max_power_;
  models::ElectricMachine generator_;
  models::Battery battery_;
  double auxiliary_power_;
  double start_fuel_;
  bool engine_state_;
  bool constant_battery_;
  double ocv_, r_dis_, r_chg_;  // of a constant battery
  double idle_fuel_rate_;
};

}  // namespace dpem::problems::detail
