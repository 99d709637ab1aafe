#include "detail/power_split_model.hpp"

#include <algorithm>
#include <cmath>

#include "detail/soc_pairs.hpp"
#include "detail/thread_scratch.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems::detail {

namespace {

using models::Array;
using models::Mask;
using ConstMap = Eigen::Map<const Array>;
using Map = Eigen::Map<Array>;

// MG2 clamped onto its generating limit must pass the limit check, whose power test |T w| <= P
// can fail by an ulp when T = -P / |w|: stay this (relative) amount inside.
constexpr double kInside = 1e-12;

// Scratch per thread: sized on first use, reused stage after stage (no allocation in the loop).
struct Scratch {
  SplitOperation op;
  Array current, soc_rate;
  BatteryPairs battery;  // the signals' battery at every pair
  Mask feasible;
  void Resize(Eigen::Index n) { ResizeEach(n, current, soc_rate, feasible); }
};

}  // namespace

void SplitOperation::Resize(Eigen::Index n) {
  ResizeEach(n, engine_speed, engine_torque, engine_on, engine_firing, fuel_rate, ring_speed,
             ring_torque, generator_speed, generator_torque, generator_power, motor_torque,
             motor_power, battery_power, wheel_power, friction_brake_power, final_drive_loss,
             inertia_power, scratch, max_torque, min_torque, feasible, engine_feasible,
             generator_feasible, motor_feasible);
}

namespace {

models::PlanetaryGearParameters GearParameters(const PowerSplitTransmission& t) {
  models::PlanetaryGearParameters p;
  p.sun_teeth = t.sun_teeth;
  p.ring_teeth = t.ring_teeth;
  return p;
}

}  // namespace

PowerSplitModel::PowerSplitModel(const PowerSplitParams& params, StageDemand demand)
    : params_(params),
      demand_(std::move(demand)),
      engine_(params.engine.Make()),
      generator_(params.generator.Make()),
      motor_(params.motor.Make()),
      battery_(params.battery.Make()),
      gear_(GearParameters(params.transmission)),
      engine_state_(params.engine_state),
      constant_battery_(IsConstantBattery(battery_)) {
  const models::BatteryParameters& b = battery_.parameters();
  ocv_ = b.open_circuit_voltage(0.5);
  r_dis_ = b.discharge_resistance(0.5);
  r_chg_ = b.charge_resistance(0.5);
}

std::vector<std::string> PowerSplitModel::signal_names() const {
  namespace s = signals;
  std::vector<std::string> names = {
      s::kVehicleSpeed,   s::kWheelPower,      s::kWheelTorque,
      s::kEngineSpeed,    s::kEngineTorque,    s::kEnginePower,
      s::kEngineOn,       "engine_firing",     s::kFuelRate,
      s::kGeneratorSpeed, s::kGeneratorTorque, s::kGeneratorElectricPower,
      s::kMotorSpeed,     s::kMotorTorque,     s::kMotorElectricPower,
      s::kBatteryPower,   s::kBatteryCurrent,  s::kBatteryChemicalPower,
      s::kBrakePower,     s::kAuxiliaryPower,  "ring_torque",
      "final_drive_loss", "generator_loss",    "motor_loss",
      "battery_loss",     "inertia_power",     s::kMode};
  if (engine_state_) names.push_back(s::kEngineStart);
  return names;
}

void PowerSplitModel::Operate(int k, const double* speed, const double* torque, Eigen::Index n,
                              SplitOperation& op) const {
  op.Resize(n);
  const PowerSplitTransmission& t = params_.transmission;
  const bool standstill = demand_.standstill(k);
  const double wheel_speed = standstill ? 0.0 : demand_.wheel_speed(k);
  const double wheel_torque = standstill ? 0.0 : demand_.wheel_torque(k);
  const double fd = t.final_drive, eta = t.final_drive_efficiency;
  const double ring_speed = fd * wheel_speed;
  // The ring shaft (MG2's rotor) accelerates with the wheels: w_r = fd v / r_w.
  const double inertia_torque = standstill ? 0.0
                                           : t.ring_inertia * fd * demand_.acceleration(k) /
                                                 params_.vehicle.params.wheel_radius;
  // What the final drive asks of the ring (book 3.2.3: T_in = T_out / (gamma eta) driving,
  // T_out eta / gamma braking), plus the ring's own inertia.
  const double demanded = wheel_torque >= 0.0 ? wheel_torque / (fd * eta) : wheel_torque * eta / fd;
  const double ring_share = gear_.ring_share();

  ConstMap w_in(speed, n), t_in(torque, n);
  engine_->DragTorque(w_in, op.scratch);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = w_in(i), T = t_in(i);
    const bool on = w > 0.0;
    const bool firing = on && T > 0.0;
    // Off is (0, 0) only; negative torques are no input of this problem (cut-off is T = 0).
    op.feasible(i) = (on || T == 0.0) && T >= 0.0;
    op.engine_speed(i) = w;
    op.engine_torque(i) = firing ? T : (on ? op.scratch(i) : 0.0);
    op.engine_on(i) = on ? 1.0 : 0.0;
    op.engine_firing(i) = firing ? 1.0 : 0.0;
    op.ring_speed(i) = ring_speed;
    op.ring_torque(i) = demanded + inertia_torque;
  }
  gear_.Split(op.ring_speed, op.ring_torque, op.engine_speed, op.engine_torque, &op.split);
  motor_.TorqueLimits(op.ring_speed, op.max_torque, op.min_torque);
  for (Eigen::Index i = 0; i < n; ++i) {
    double motor_torque = op.split.motor_torque(i);
    double final_drive_in = demanded;  // ring torque into the final drive
    double brake_torque = 0.0;         // at the wheels, <= 0
    if (standstill) {
      motor_torque = 0.0;  // the brakes hold the ring (no power at zero speed)
      final_drive_in = 0.0;
    } else if (wheel_torque < 0.0 && motor_torque < op.min_torque(i)) {
      // MG2 recovers what its limits allow; the friction brakes take the rest of the demand.
      motor_torque = op.min_torque(i) * (1.0 - kInside);
      final_drive_in = motor_torque + ring_share * op.engine_torque(i) - inertia_torque;
      // Braking torque at the wheels that the brakes would need to add: the powertrain must
      // not push the ring forward while the wheels brake.
      if (final_drive_in > 0.0) op.feasible(i) = false;
      brake_torque = std::min(0.0, wheel_torque - final_drive_in * fd / eta);
    }
    op.motor_torque(i) = motor_torque;
    op.friction_brake_power(i) = -brake_torque * wheel_speed;
    op.final_drive_loss(i) =
        final_drive_in * ring_speed - (wheel_torque - brake_torque) * wheel_speed;
    op.inertia_power(i) = inertia_torque * ring_speed;
    op.wheel_power(i) = wheel_torque * wheel_speed;
  }
  engine_->Evaluate(op.engine_speed, op.engine_torque, op.fuel_rate, op.engine_feasible);
  generator_.Evaluate(op.split.generator_speed, op.split.generator_torque, op.generator_power,
                      op.generator_feasible);
  motor_.Evaluate(op.ring_speed, op.motor_torque, op.motor_power, op.motor_feasible);
  op.generator_speed = op.split.generator_speed;
  op.generator_torque = op.split.generator_torque;
  op.battery_power = op.generator_power + op.motor_power + params_.auxiliary_power;
  op.feasible = op.feasible && op.engine_feasible && op.generator_feasible && op.motor_feasible;
}

void PowerSplitModel::PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                                   double* stage_values) const {
  const Eigen::Index n = static_cast<Eigen::Index>(inputs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  SplitOperation& op = s.op;
  Operate(stage.k, inputs.u[0], inputs.u[1], n, op);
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
}

int PowerSplitModel::num_node_values() const { return constant_battery_ ? 0 : kNumSocNodeValues; }

void PowerSplitModel::PrepareNodes(const dp::Stage&, const dp::StateSet& states,
                                   double* node_values) const {
  PrepareSocNodes(battery_, states, node_values);
}

void PowerSplitModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  if (pairs.signals != nullptr) {
    EvaluateSignals(stage, pairs);
    return;
  }
  EvaluateSocPairs(battery_, constant_battery_, stage, pairs);
  if (engine_state_) AddEngineStarts(pairs, 1, params_.start_fuel);
}

void PowerSplitModel::EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  SplitOperation& op = s.op;
  Operate(stage.k, pairs.u[0], pairs.u[1], n, op);
  BatteryPairs& bat = s.battery;
  EvaluateBatteryPairs(battery_, constant_battery_, ocv_, r_dis_, r_chg_, stage, pairs,
                       op.battery_power, &bat);
  Map cost(pairs.cost, n);
  cost = op.fuel_rate * stage.h;
  for (Eigen::Index p = 0; p < n; ++p) pairs.feasible[p] = op.feasible(p) && bat.feasible(p);

  const bool standstill = demand_.standstill(stage.k);
  const double speed = demand_.vehicle_speed(stage.k);
  const double wheel_torque = standstill ? 0.0 : demand_.wheel_torque(stage.k);
  int c = 0;
  auto put = [&](const Array& values) { Map(pairs.signals[c++], n) = values; };
  auto put_constant = [&](double v) { Map(pairs.signals[c++], n).setConstant(v); };
  put_constant(speed);
  put(op.wheel_power);
  put_constant(wheel_torque);
  put(op.engine_speed);
  put(op.engine_torque);
  put(op.engine_torque * op.engine_speed);
  put(op.engine_on);
  put(op.engine_firing);
  put(op.fuel_rate);
  put(op.generator_speed);
  put(op.generator_torque);
  put(op.generator_power);
  put(op.ring_speed);
  put(op.motor_torque);
  put(op.motor_power);
  put(op.battery_power);
  put(bat.current);
  put(bat.ocv * bat.current);
  put(op.friction_brake_power);
  put_constant(params_.auxiliary_power);
  put(op.ring_torque);
  put(op.final_drive_loss);
  put(op.generator_power - op.generator_torque * op.generator_speed);
  put(op.motor_power - op.motor_torque * op.ring_speed);
  put(bat.resistance * bat.current.square());
  put(op.inertia_power);
  // 0 engine stopped (electric drive), 1 turning with the fuel cut off, 2 firing.
  put(op.engine_on + op.engine_firing);
  if (engine_state_) {
    const ConstMap was_on(pairs.x[1], n);
    Map(pairs.x_next[1], n) = op.engine_on;
    cost += params_.start_fuel * op.engine_on * (1.0 - was_on);
    put(op.engine_on * (1.0 - was_on));
  }
}

bool PowerSplitModel::StateShift(const dp::Stage&, const dp::InputSet& inputs,
                                 const double* stage_values, const double* labels,
                                 double* const* next, double* cost, uint8_t* feasible) const {
  if (!constant_battery_ || !engine_state_) return false;
  SocEngineShift(inputs, stage_values, labels, params_.start_fuel, next, cost, feasible);
  return true;
}

}  // namespace dpem::problems::detail
