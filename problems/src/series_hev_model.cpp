#include "detail/series_hev_model.hpp"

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

// Scratch per thread: sized on first use, reused stage after stage (no allocation in the loop).
struct Scratch {
  GensetOperation genset;
  Array battery_power;
  Mask ok;
  BatteryPairs battery;  // the signals' battery at every pair
  void Resize(Eigen::Index n) { ResizeEach(n, battery_power, ok); }
};

}  // namespace

void GensetOperation::Resize(Eigen::Index n) {
  ResizeEach(n, speed, torque, generator_torque, fuel_rate, generator_power, engine_on, feasible,
             generator_feasible);
}

SeriesTraction MakeSeriesTraction(const SeriesHevParams& params, const models::Cycle& cycle,
                                  const models::ElectricMachine& motor) {
  return MakeElectricTraction(
      {params.vehicle.params, params.reduction_ratio, params.reduction_efficiency,
       params.motor.inertia, params.regenerative_braking},
      cycle, motor);
}

SeriesHevModel::SeriesHevModel(const SeriesHevParams& params, SeriesTraction traction,
                               std::shared_ptr<const models::Engine> engine,
                               models::OperatingLine line, double max_power)
    : traction_(std::move(traction)),
      engine_(std::move(engine)),
      line_(std::move(line)),
      max_power_(max_power),
      generator_(params.generator.Make()),
      battery_(params.battery.Make()),
      auxiliary_power_(params.auxiliary_power),
      start_fuel_(params.start_fuel),
      engine_state_(params.engine_state) {
  const models::BatteryParameters& b = battery_.parameters();
  constant_battery_ = IsConstantBattery(battery_);
  ocv_ = b.open_circuit_voltage(0.5);
  r_dis_ = b.discharge_resistance(0.5);
  r_chg_ = b.charge_resistance(0.5);
  idle_fuel_rate_ = engine_->IdleFuelRate();
}

std::vector<std::string> SeriesHevModel::signal_names() const {
  namespace s = signals;
  std::vector<std::string> names = {s::kVehicleSpeed,
                                    s::kWheelPower,
                                    s::kWheelTorque,
                                    s::kEngineSpeed,
                                    s::kEngineTorque,
                                    s::kEnginePower,
                                    s::kEngineOn,
                                    s::kFuelRate,
                                    s::kGeneratorSpeed,
                                    s::kGeneratorTorque,
                                    s::kGeneratorElectricPower,
                                    s::kMotorSpeed,
                                    s::kMotorTorque,
                                    s::kMotorElectricPower,
                                    s::kBatteryPower,
                                    s::kBatteryCurrent,
                                    s::kBatteryChemicalPower,
                                    s::kBrakePower,
                                    s::kAuxiliaryPower,
                                    "generator_loss",
                                    "motor_loss",
                                    "reduction_loss",
                                    "battery_loss",
                                    "inertia_power"};
  if (engine_state_) names.push_back(s::kEngineStart);
  return names;
}

void SeriesHevModel::Genset(const double* power, const double* on, Eigen::Index n,
                            GensetOperation& op) const {
  op.Resize(n);
  const double idle = engine_->properties().idle_speed;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double p = power[i];
    const bool running = on != nullptr ? on[i] > 0.5 : p > 0.0;
    op.feasible(i) = p >= 0.0 && p <= max_power_ * (1.0 + 1e-12) && (running || p <= 0.0);
    if (p > 0.0 && running) {
      // On the optimal operating line, interpolated between its points.
      const double w = line_.speed(p);
      op.speed(i) = w;
      op.torque(i) = p / w;
      op.fuel_rate(i) = line_.fuel_rate(p);
    } else if (running) {
      // Idling unloaded, to avoid a restart.
      op.speed(i) = idle;
      op.torque(i) = 0.0;
      op.fuel_rate(i) = idle_fuel_rate_;
    } else {
      op.speed(i) = op.torque(i) = op.fuel_rate(i) = 0.0;
    }
    op.engine_on(i) = running ? 1.0 : 0.0;
    op.generator_torque(i) = -op.torque(i);
  }
  generator_.Evaluate(op.speed, op.generator_torque, op.generator_power, op.generator_feasible);
  for (Eigen::Index i = 0; i < n; ++i) {
    // An unloaded generator converts nothing (and a map's zero-torque column is a placeholder).
    if (op.torque(i) == 0.0) {
      op.generator_power(i) = 0.0;
      op.generator_feasible(i) = true;
    }
    op.feasible(i) = op.feasible(i) && op.generator_feasible(i);
  }
}

void SeriesHevModel::PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                                  double* stage_values) const {
  const Eigen::Index n = static_cast<Eigen::Index>(inputs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  GensetOperation& g = s.genset;
  Genset(inputs.u[0], engine_state_ ? inputs.u[1] : nullptr, n, g);
  const int k = stage.k;
  s.battery_power = traction_.motor_electric_power(k) + auxiliary_power_ + g.generator_power;
  s.ok = g.feasible && Mask::Constant(n, static_cast<bool>(traction_.motor_feasible(k)));
  WriteSocStageValues(battery_, constant_battery_, ocv_, r_dis_, r_chg_, stage.h, s.battery_power,
                      s.ok, g.fuel_rate, g.engine_on, stage_values);
}

int SeriesHevModel::num_node_values() const { return constant_battery_ ? 0 : kNumSocNodeValues; }

void SeriesHevModel::PrepareNodes(const dp::Stage&, const dp::StateSet& states,
                                  double* node_values) const {
  PrepareSocNodes(battery_, states, node_values);
}

void SeriesHevModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  if (pairs.signals != nullptr) {
    EvaluateSignals(stage, pairs);
    return;
  }
  EvaluateSocPairs(battery_, constant_battery_, stage, pairs);
  if (engine_state_) AddEngineStarts(pairs, 1, start_fuel_);
}

void SeriesHevModel::EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  const int k = stage.k;
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  GensetOperation& g = s.genset;
  Genset(pairs.u[0], engine_state_ ? pairs.u[1] : nullptr, n, g);
  s.battery_power = traction_.motor_electric_power(k) + auxiliary_power_ + g.generator_power;
  BatteryPairs& bat = s.battery;
  EvaluateBatteryPairs(battery_, constant_battery_, ocv_, r_dis_, r_chg_, stage, pairs,
                       s.battery_power, &bat);
  Map cost(pairs.cost, n);
  cost = g.fuel_rate * stage.h;
  const bool motor_ok = traction_.motor_feasible(k);
  for (Eigen::Index p = 0; p < n; ++p) {
    pairs.feasible[p] = motor_ok && g.feasible(p) && bat.feasible(p);
  }

  const SeriesTraction& t = traction_;
  int c = 0;
  auto put = [&](const auto& values) { Map(pairs.signals[c++], n) = values; };
  auto put_constant = [&](double v) { Map(pairs.signals[c++], n).setConstant(v); };
  put_constant(t.vehicle_speed(k));
  put_constant(t.wheel_power(k));
  put_constant(t.wheel_torque(k));
  put(g.speed);
  put(g.torque);
  put(g.torque * g.speed);
  put(g.engine_on);
  put(g.fuel_rate);
  put(g.speed);
  put(g.generator_torque);
  put(g.generator_power);
  put_constant(t.motor_speed(k));
  put_constant(t.motor_torque(k));
  put_constant(t.motor_electric_power(k));
  put(s.battery_power);
  put(bat.current);
  put(bat.ocv * bat.current);
  put_constant(t.brake_power(k));
  put_constant(auxiliary_power_);
  // Generator loss: electric output short of the mechanical input (P_g < 0 generating).
  put(g.generator_power + g.torque * g.speed);
  put_constant(t.motor_electric_power(k) - t.motor_torque(k) * t.motor_speed(k));
  put_constant(t.reduction_loss(k));
  put(bat.resistance * bat.current.square());
  put_constant(t.inertia_power(k));
  if (engine_state_) {
    const ConstMap was_on(pairs.x[1], n);
    Map(pairs.x_next[1], n) = g.engine_on;
    cost += start_fuel_ * g.engine_on * (1.0 - was_on);
    put(g.engine_on * (1.0 - was_on));
  }
}

bool SeriesHevModel::StateShift(const dp::Stage&, const dp::InputSet& inputs,
                                const double* stage_values, const double* labels,
                                double* const* next, double* cost, uint8_t* feasible) const {
  if (!constant_battery_ || !engine_state_) return false;
  SocEngineShift(inputs, stage_values, labels, start_fuel_, next, cost, feasible);
  return true;
}

}  // namespace dpem::problems::detail
