#include "detail/parallel_hev_model.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "detail/soc_pairs.hpp"
#include "detail/thread_scratch.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems::detail {

namespace {

using models::Array;
using models::Mask;
using ConstMap = Eigen::Map<const Array>;
using Map = Eigen::Map<Array>;

// Scratch per thread: sized on first use, reused stage after stage (no allocation in the loop).
struct Scratch {
  ParallelOperation op;
  Array current, soc_rate;
  BatteryPairs battery;  // the signals' battery at every pair
  Mask feasible;
  std::vector<int32_t> index_of;
  Array was_on, previous_gear;  // StateShift: the present labels as every pair's state
  void Resize(Eigen::Index n) {
    ResizeEach(n, current, soc_rate, was_on, previous_gear, feasible);
    GrowEach(n, index_of);
  }
};

}  // namespace

void ParallelOperation::Resize(Eigen::Index n) {
  ResizeEach(n, shaft_speed, engine_speed, engine_torque, motor_torque, fuel_rate,
             motor_electric_power, battery_power, engine_on, gear, wheel_power,
             friction_brake_power, gearbox_loss, clutch_loss, inertia_power, feasible,
             engine_feasible, motor_feasible);
}

ParallelHevModel::ParallelHevModel(const ParallelHevParams& params, StageDemand demand)
    : params_(params),
      demand_(std::move(demand)),
      engine_(params.engine.Make()),
      motor_(params.motor.Make()),
      battery_(params.battery.Make()),
      gearbox_(params.gearbox.params),
      gear_by_dp_(params.gearbox.choice == "dp"),
      engine_state_(params.engine_state),
      gear_state_(params.gear_state) {
  int next = 1;
  if (engine_state_) engine_index_ = next++;
  if (gear_state_) gear_index_ = next++;
  const models::BatteryParameters& b = battery_.parameters();
  constant_battery_ = IsConstantBattery(battery_);
  ocv_ = b.open_circuit_voltage(0.5);
  r_dis_ = b.discharge_resistance(0.5);
  r_chg_ = b.charge_resistance(0.5);
  const double r_w = params.vehicle.params.wheel_radius;
  motor_inertia_torque_per_accel_ = params.motor.inertia / r_w;
  engine_inertia_torque_per_accel_ = engine_->properties().inertia / r_w;
}

std::vector<std::string> ParallelHevModel::signal_names() const {
  namespace s = signals;
  std::vector<std::string> names = {s::kVehicleSpeed, s::kWheelPower,     s::kWheelTorque,
                                    s::kGear,         s::kEngineSpeed,    s::kEngineTorque,
                                    s::kEnginePower,  s::kEngineOn,       s::kFuelRate,
                                    s::kMotorSpeed,   s::kMotorTorque,    s::kMotorElectricPower,
                                    s::kBatteryPower, s::kBatteryCurrent, s::kBatteryChemicalPower,
                                    s::kBrakePower,   s::kAuxiliaryPower, "gearbox_loss",
                                    "clutch_loss",    "motor_loss",       "battery_loss",
                                    "inertia_power",  "torque_split"};
  if (engine_state_) names.push_back(s::kEngineStart);
  if (gear_state_) names.push_back("gear_shift");
  return names;
}

void ParallelHevModel::Operate(int k, const double* split, const double* gear, Eigen::Index n,
                               ParallelOperation& op) const {
  op.Resize(n);
  const double wheel_speed = demand_.wheel_speed(k);
  const double wheel_torque = demand_.wheel_torque(k);
  const double accel = demand_.acceleration(k);
  const bool standstill = demand_.standstill(k);
  const double eta = gearbox_.params().efficiency;
  const double idle = engine_->properties().idle_speed;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = split[i];
    const int g = gear != nullptr ? static_cast<int>(std::lround(gear[i])) : demand_.gear(k);
    op.gear(i) = g;
    op.feasible(i) = true;
    op.shaft_speed(i) = op.engine_speed(i) = op.engine_torque(i) = op.motor_torque(i) = 0.0;
    op.engine_on(i) = op.friction_brake_power(i) = op.gearbox_loss(i) = op.clutch_loss(i) = 0.0;
    op.inertia_power(i) = 0.0;
    op.wheel_power(i) = standstill ? 0.0 : wheel_torque * wheel_speed;
    if (standstill || g == 0) {
      // Decoupled (at rest, or in neutral while rolling): nothing can drive, the brakes can brake.
      if (!standstill && wheel_torque > 0.0) op.feasible(i) = false;
      if (!standstill && wheel_torque < 0.0)
        op.friction_brake_power(i) = -wheel_torque * wheel_speed;
      continue;
    }
    const double gamma = gearbox_.OverallRatio(g);
    const double w = gamma * wheel_speed;
    const double motor_inertia = motor_inertia_torque_per_accel_ * gamma * accel;
    const double engine_inertia = engine_inertia_torque_per_accel_ * gamma * accel;
    double gearbox_torque, through_torque = wheel_torque, motor_torque, engine_torque = 0.0;
    bool on = false;
    if (wheel_torque > 0.0) {
      gearbox_torque = wheel_torque / (gamma * eta);
      // With the engine clutched in, its inertia adds to the shaft torque that is split.
      const double shaft_torque = gearbox_torque + motor_inertia + engine_inertia;
      if (u < 1.0 && shaft_torque > 0.0) {
        on = true;
        motor_torque = u * shaft_torque;
        engine_torque = shaft_torque - motor_torque;
      } else {
        motor_torque = gearbox_torque + motor_inertia;
      }
      if (u > 1.0) op.feasible(i) = false;
    } else {
      // u is the recovered share of the braking torque; the friction brakes take the rest.
      if (u < 0.0 || u > 1.0) op.feasible(i) = false;
      const double share = std::clamp(u, 0.0, 1.0);
      through_torque = share * wheel_torque;
      gearbox_torque = through_torque * eta / gamma;
      motor_torque = gearbox_torque + motor_inertia;
      op.friction_brake_power(i) = -(1.0 - share) * wheel_torque * wheel_speed;
    }
    op.shaft_speed(i) = w;
    op.motor_torque(i) = motor_torque;
    op.engine_torque(i) = engine_torque;
    op.engine_on(i) = on ? 1.0 : 0.0;
    op.engine_speed(i) = on ? std::max(w, idle) : 0.0;
    op.clutch_loss(i) = on ? engine_torque * (op.engine_speed(i) - w) : 0.0;
    op.gearbox_loss(i) = gearbox_torque * w - through_torque * wheel_speed;
    op.inertia_power(i) = (motor_inertia + (on ? engine_inertia : 0.0)) * w;
  }
  engine_->Evaluate(op.engine_speed, op.engine_torque, op.fuel_rate, op.engine_feasible);
  motor_.Evaluate(op.shaft_speed, op.motor_torque, op.motor_electric_power, op.motor_feasible);
  op.battery_power = op.motor_electric_power + params_.auxiliary_power;
  op.feasible = op.feasible && op.engine_feasible && op.motor_feasible;
}

void ParallelHevModel::PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                                    double* stage_values) const {
  const Eigen::Index n = static_cast<Eigen::Index>(inputs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  ParallelOperation& op = s.op;
  Operate(stage.k, inputs.u[0], gear_by_dp_ ? inputs.u[1] : nullptr, n, op);
  Map first(stage_values + kSocChangeOrPower * n, n), fuel(stage_values + kFuel * n, n);
  Map feasible(stage_values + kFeasible * n, n), on(stage_values + kEngineOn * n, n);
  if (constant_battery_) {
    battery_.Current(ocv_, r_dis_, r_chg_, op.battery_power, s.current, s.feasible);
    battery_.SocRate(s.current, s.soc_rate);
    first = stage.h * s.soc_rate;
    op.feasible = op.feasible && s.feasible;
  } else {
    first = op.battery_power;
  }
  fuel = op.fuel_rate * stage.h;
  feasible = op.feasible.cast<double>();
  on = op.engine_on;
  Map gear(stage_values + kGear * n, n);
  gear = demand_.standstill(stage.k) ? Array::Zero(n) : op.gear;
}

void ParallelHevModel::DiscreteStates(const double* const* x, double* const* x_next,
                                      const double* on, const double* gear, const int32_t* index,
                                      int64_t count, double* cost) const {
  if (engine_state_) {
    const double* was_on = x[engine_index_];
    double* next = x_next[engine_index_];
    for (int64_t p = 0; p < count; ++p) {
      const double now_on = on[index[p]];
      next[p] = now_on;
      cost[p] += params_.start_fuel * now_on * (1.0 - was_on[p]);
    }
  }
  if (gear_state_) {
    // A change between two engaged gears costs the penalty; leaving or entering neutral does not.
    const double* previous = x[gear_index_];
    double* next = x_next[gear_index_];
    for (int64_t p = 0; p < count; ++p) {
      const double g = gear[index[p]];
      next[p] = g;
      const bool shift = previous[p] != 0.0 && g != 0.0 && previous[p] != g;
      cost[p] += shift ? params_.shift_penalty : 0.0;
    }
  }
}

bool ParallelHevModel::StateShift(const dp::Stage&, const dp::InputSet& inputs,
                                  const double* stage_values, const double* labels,
                                  double* const* next, double* cost, uint8_t* feasible) const {
  if (!constant_battery_ || !(engine_state_ || gear_state_)) return false;
  const int64_t n = inputs.size;
  SocStateIncrement(inputs, stage_values, next[0], cost, feasible);
  // Evaluate's rules for the discrete states, every combination starting from `labels`.
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(static_cast<Eigen::Index>(n));
  const double* x[3] = {nullptr, nullptr, nullptr};
  if (engine_state_) {
    s.was_on.setConstant(labels[engine_index_]);
    x[engine_index_] = s.was_on.data();
  }
  if (gear_state_) {
    s.previous_gear.setConstant(labels[gear_index_]);
    x[gear_index_] = s.previous_gear.data();
  }
  for (int64_t p = 0; p < n; ++p) s.index_of[static_cast<std::size_t>(p)] = static_cast<int32_t>(p);
  DiscreteStates(x, next, stage_values + kEngineOn * n, stage_values + kGear * n, s.index_of.data(),
                 n, cost);
  return true;
}

int ParallelHevModel::num_node_values() const { return constant_battery_ ? 0 : kNumSocNodeValues; }

void ParallelHevModel::PrepareNodes(const dp::Stage&, const dp::StateSet& states,
                                    double* node_values) const {
  PrepareSocNodes(battery_, states, node_values);
}

void ParallelHevModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  if (pairs.signals != nullptr) {
    EvaluateSignals(stage, pairs);
    return;
  }
  EvaluateSocPairs(battery_, constant_battery_, stage, pairs);
  const int64_t stride = pairs.stage_values_stride;
  const double* on = pairs.stage_values + kEngineOn * stride;
  const int32_t* index = pairs.input_index;
  DiscreteStates(pairs.x, pairs.x_next, on, pairs.stage_values + kGear * stride, index, pairs.size,
                 pairs.cost);
}

void ParallelHevModel::EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  ParallelOperation& op = s.op;
  Operate(stage.k, pairs.u[0], gear_by_dp_ ? pairs.u[1] : nullptr, n, op);
  BatteryPairs& bat = s.battery;
  EvaluateBatteryPairs(battery_, constant_battery_, ocv_, r_dis_, r_chg_, stage, pairs,
                       op.battery_power, &bat);
  Map cost(pairs.cost, n);
  cost = op.fuel_rate * stage.h;
  for (Eigen::Index p = 0; p < n; ++p) pairs.feasible[p] = op.feasible(p) && bat.feasible(p);

  const double speed = demand_.vehicle_speed(stage.k);
  const double wheel_torque = demand_.standstill(stage.k) ? 0.0 : demand_.wheel_torque(stage.k);
  int c = 0;
  auto put = [&](const Array& values) { Map(pairs.signals[c++], n) = values; };
  auto put_constant = [&](double v) { Map(pairs.signals[c++], n).setConstant(v); };
  put_constant(speed);
  put(op.wheel_power);
  put_constant(wheel_torque);
  put(op.gear);
  put(op.engine_speed);
  put(op.engine_torque);
  put(op.engine_torque * op.engine_speed);
  put(op.engine_on);
  put(op.fuel_rate);
  put(op.shaft_speed);
  put(op.motor_torque);
  put(op.motor_electric_power);
  put(op.battery_power);
  put(bat.current);
  put(bat.ocv * bat.current);
  put(op.friction_brake_power);
  put_constant(params_.auxiliary_power);
  put(op.gearbox_loss);
  put(op.clutch_loss);
  put(op.motor_electric_power - op.motor_torque * op.shaft_speed);
  put(bat.resistance * bat.current.square());
  put(op.inertia_power);
  put(ConstMap(pairs.u[0], n));
  // The same discrete-state rules as the fast path, on this set's own operating points.
  const Array engaged = demand_.standstill(stage.k) ? Array::Zero(n) : Array(op.gear);
  s.Resize(n);
  for (Eigen::Index p = 0; p < n; ++p) s.index_of[p] = static_cast<int32_t>(p);
  DiscreteStates(pairs.x, pairs.x_next, op.engine_on.data(), engaged.data(), s.index_of.data(),
                 pairs.size, pairs.cost);
  if (engine_state_) put(op.engine_on * (1.0 - ConstMap(pairs.x[engine_index_], n)));
  if (gear_state_) {
    const ConstMap previous(pairs.x[gear_index_], n);
    put(((previous != 0.0) && (engaged != 0.0) && (previous != engaged)).cast<double>());
  }
}

}  // namespace dpem::problems::detail
