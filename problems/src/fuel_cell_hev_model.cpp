#include "detail/fuel_cell_hev_model.hpp"

#include "detail/soc_pairs.hpp"
#include "detail/thread_scratch.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems::detail {

namespace {

using models::Array;
using models::Mask;
using Map = Eigen::Map<Array>;

// Scratch per thread: sized on first use, reused stage after stage (no allocation in the loop).
struct Scratch {
  FuelCellOperation fuel_cell;
  Array battery_power;
  Mask ok;
  BatteryPairs battery;  // the signals' battery at every pair
  void Resize(Eigen::Index n) { ResizeEach(n, battery_power, ok); }
};

}  // namespace

ElectricDrive FuelCellHevDrive(const FuelCellHevParams& p) {
  // The small buffer battery bounds regeneration: with the fuel cell off it absorbs at most
  // U_oc I_max + R I_max^2 at its charge limit (at the SOC window's lowest, so least, OCV), of
  // which the auxiliaries take their share first (less a rounding margin, so that the current
  // computed back from that power stays within the limit).
  const models::Battery battery = p.battery.Make();
  const models::BatteryParameters& b = battery.parameters();
  const double i_max = b.max_charge_current;
  const double absorbed =
      b.open_circuit_voltage(p.soc.min) * i_max + b.charge_resistance(p.soc.min) * i_max * i_max;
  return {p.vehicle.params, p.reduction_ratio,      p.reduction_efficiency,
          p.motor.inertia,  p.regenerative_braking, (absorbed + p.auxiliary_power) * (1.0 - 1e-9)};
}

void FuelCellOperation::Resize(Eigen::Index n) {
  ResizeEach(n, current, hydrogen_rate, on, bus_power, feasible);
}

void EvaluateFuelCell(const models::FuelCellSystem& system, double min_power,
                      double dcdc_efficiency, const double* net_power, Eigen::Index n,
                      FuelCellOperation& op) {
  op.Resize(n);
  const Eigen::Map<const Array> power(net_power, n);
  system.ForNetPower(power, op.current, op.hydrogen_rate, op.feasible);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double p = power(i);
    // Between off and the minimum power the system may not run.
    op.feasible(i) = op.feasible(i) && (p == 0.0 || p >= min_power);
    op.on(i) = p > 0.0 ? 1.0 : 0.0;
    op.bus_power(i) = dcdc_efficiency * p;
  }
}

FuelCellHevModel::FuelCellHevModel(const FuelCellHevParams& params, ElectricTraction traction)
    : traction_(std::move(traction)),
      fuel_cell_(params.fuel_cell.Make()),
      min_power_(params.fuel_cell.min_power),
      dcdc_efficiency_(params.dcdc_efficiency),
      battery_(params.battery.Make()),
      auxiliary_power_(params.auxiliary_power) {
  const models::BatteryParameters& b = battery_.parameters();
  constant_battery_ = IsConstantBattery(battery_);
  ocv_ = b.open_circuit_voltage(0.5);
  r_dis_ = b.discharge_resistance(0.5);
  r_chg_ = b.charge_resistance(0.5);
}

std::vector<std::string> FuelCellHevModel::signal_names() const {
  namespace s = signals;
  return {s::kVehicleSpeed,    s::kWheelPower,         s::kWheelTorque,
          s::kFuelRate,        "fuel_cell_power",      "fuel_cell_on",
          "fuel_cell_current", "fuel_cell_efficiency", "dcdc_power",
          s::kMotorSpeed,      s::kMotorTorque,        s::kMotorElectricPower,
          s::kBatteryPower,    s::kBatteryCurrent,     s::kBatteryChemicalPower,
          s::kBrakePower,      s::kAuxiliaryPower,     "fuel_cell_loss",
          "dcdc_loss",         "motor_loss",           "reduction_loss",
          "battery_loss",      "inertia_power"};
}

void FuelCellHevModel::PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                                    double* stage_values) const {
  const Eigen::Index n = static_cast<Eigen::Index>(inputs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  FuelCellOperation& f = s.fuel_cell;
  EvaluateFuelCell(fuel_cell_, min_power_, dcdc_efficiency_, inputs.u[0], n, f);
  const int k = stage.k;
  s.battery_power = traction_.motor_electric_power(k) + auxiliary_power_ - f.bus_power;
  s.ok = f.feasible && Mask::Constant(n, static_cast<bool>(traction_.motor_feasible(k)));
  WriteSocStageValues(battery_, constant_battery_, ocv_, r_dis_, r_chg_, stage.h, s.battery_power,
                      s.ok, f.hydrogen_rate, f.on, stage_values);
}

int FuelCellHevModel::num_node_values() const { return constant_battery_ ? 0 : kNumSocNodeValues; }

void FuelCellHevModel::PrepareNodes(const dp::Stage&, const dp::StateSet& states,
                                    double* node_values) const {
  PrepareSocNodes(battery_, states, node_values);
}

void FuelCellHevModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  if (pairs.signals != nullptr) {
    EvaluateSignals(stage, pairs);
    return;
  }
  EvaluateSocPairs(battery_, constant_battery_, stage, pairs);
}

void FuelCellHevModel::EvaluateSignals(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  const int k = stage.k;
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  FuelCellOperation& f = s.fuel_cell;
  EvaluateFuelCell(fuel_cell_, min_power_, dcdc_efficiency_, pairs.u[0], n, f);
  s.battery_power = traction_.motor_electric_power(k) + auxiliary_power_ - f.bus_power;
  BatteryPairs& bat = s.battery;
  EvaluateBatteryPairs(battery_, constant_battery_, ocv_, r_dis_, r_chg_, stage, pairs,
                       s.battery_power, &bat);
  Map cost(pairs.cost, n);
  cost = f.hydrogen_rate * stage.h;
  const bool motor_ok = traction_.motor_feasible(k);
  for (Eigen::Index p = 0; p < n; ++p) {
    pairs.feasible[p] = motor_ok && f.feasible(p) && bat.feasible(p);
  }

  const ElectricTraction& t = traction_;
  const Eigen::Map<const Array> net(pairs.u[0], n);
  int c = 0;
  auto put = [&](const auto& values) { Map(pairs.signals[c++], n) = values; };
  auto put_constant = [&](double v) { Map(pairs.signals[c++], n).setConstant(v); };
  put_constant(t.vehicle_speed(k));
  put_constant(t.wheel_power(k));
  put_constant(t.wheel_torque(k));
  put(f.hydrogen_rate);
  put(net);
  put(f.on);
  put(f.current);
  // Net power per hydrogen power (lower heating value), 0 while off.
  const double lhv = models::kHydrogenLowerHeatingValue;
  put((f.hydrogen_rate > 0.0).select(net / (f.hydrogen_rate * lhv), 0.0));
  put(f.bus_power);
  put_constant(t.motor_speed(k));
  put_constant(t.motor_torque(k));
  put_constant(t.motor_electric_power(k));
  put(s.battery_power);
  put(bat.current);
  put(bat.ocv * bat.current);
  put_constant(t.brake_power(k));
  put_constant(auxiliary_power_);
  // What the hydrogen's heating value gives beyond the net power: stack and auxiliary losses.
  put(f.hydrogen_rate * lhv - net);
  put(net - f.bus_power);
  put_constant(t.motor_electric_power(k) - t.motor_torque(k) * t.motor_speed(k));
  put_constant(t.reduction_loss(k));
  put(bat.resistance * bat.current.square());
  put_constant(t.inertia_power(k));
}

}  // namespace dpem::problems::detail
