#include "detail/supercap_ev_model.hpp"

#include "detail/thread_scratch.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems::detail {

namespace {

using models::Array;
using models::Mask;
using Map = Eigen::Map<Array>;
using ConstMap = Eigen::Map<const Array>;

// Scratch per thread: sized on first use, reused stage after stage (no allocation in the loop).
struct Scratch {
  Array source_power, battery_power, battery_current, resistance, supercap_power, supercap_current;
  Mask battery_ok, link_ok, supercap_ok;
  void Resize(Eigen::Index n) {
    ResizeEach(n, source_power, battery_power, battery_current, resistance, supercap_power,
               supercap_current, battery_ok, link_ok, supercap_ok);
  }
};

}  // namespace

ElectricDrive SupercapEvDrive(const SupercapEvParams& p) {
  return {p.vehicle.params, p.reduction_ratio, p.reduction_efficiency, p.motor.inertia,
          p.regenerative_braking};
}

SupercapEvModel::SupercapEvModel(const SupercapEvParams& params, ElectricTraction traction)
    : traction_(std::move(traction)),
      dcdc_(params.dcdc),
      supercap_(params.supercap.Make()),
      battery_(params.battery.Make()),
      auxiliary_power_(params.auxiliary_power),
      energy_cost_(params.cost == "battery_energy") {
  const models::BatteryParameters& b = battery_.parameters();
  ocv_ = b.open_circuit_voltage(0.5);
  r_dis_ = b.discharge_resistance(0.5);
  r_chg_ = b.charge_resistance(0.5);
}

std::vector<std::string> SupercapEvModel::signal_names() const {
  namespace s = signals;
  return {s::kVehicleSpeed,   s::kWheelPower,     s::kWheelTorque,
          s::kMotorSpeed,     s::kMotorTorque,    s::kMotorElectricPower,
          s::kBatteryPower,   s::kBatteryCurrent, s::kBatteryChemicalPower,
          s::kAuxiliaryPower, s::kBrakePower,     "dcdc_power",
          "supercap_power",   "supercap_current", "supercap_internal_power",
          "battery_loss",     "supercap_loss",    "dcdc_loss",
          "motor_loss",       "reduction_loss",   "inertia_power"};
}

void SupercapEvModel::PrepareStage(const dp::Stage& stage, const dp::InputSet& inputs,
                                   double* stage_values) const {
  const Eigen::Index n = static_cast<Eigen::Index>(inputs.size);
  const int k = stage.k;
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  const ConstMap dcdc_power(inputs.u[0], n);
  Map supercap_power(stage_values + kSupercapPower * n, n), cost(stage_values + kCost * n, n);
  Map feasible(stage_values + kFeasible * n, n);
  dcdc_.SourcePower(dcdc_power, supercap_power);
  dcdc_.Feasible(dcdc_power, s.link_ok);
  s.battery_power = traction_.motor_electric_power(k) + auxiliary_power_ - dcdc_power;
  battery_.Current(ocv_, r_dis_, r_chg_, s.battery_power, s.battery_current, s.battery_ok);
  if (energy_cost_) {
    cost = stage.h * ocv_ * s.battery_current;
  } else {
    s.resistance = (s.battery_power > 0.0)
                       .select(Array::Constant(n, r_dis_), r_chg_);  // Battery::Resistance's rule
    cost = stage.h * s.resistance * s.battery_current.square();
  }
  const bool motor_ok = traction_.motor_feasible(k);
  for (Eigen::Index i = 0; i < n; ++i) {
    feasible(i) = motor_ok && s.link_ok(i) && s.battery_ok(i) ? 1.0 : 0.0;
  }
}

void SupercapEvModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  const int k = stage.k;
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  for (Eigen::Index p = 0; p < n; ++p) s.supercap_power(p) = pairs.stage_value(kSupercapPower, p);
  const ConstMap voltage(pairs.x[0], n);
  Map next_voltage(pairs.x_next[0], n);
  supercap_.Step(voltage, s.supercap_power, stage.h, s.supercap_current, next_voltage,
                 s.supercap_ok);
  for (Eigen::Index p = 0; p < n; ++p) {
    pairs.cost[p] = pairs.stage_value(kCost, p);
    pairs.feasible[p] = pairs.stage_value(kFeasible, p) != 0.0 && s.supercap_ok(p);
  }
  if (pairs.signals == nullptr) return;

  // The signals: the battery again at every pair (a recording run only).
  const ConstMap dcdc_power(pairs.u[0], n);
  s.battery_power = traction_.motor_electric_power(k) + auxiliary_power_ - dcdc_power;
  battery_.Current(ocv_, r_dis_, r_chg_, s.battery_power, s.battery_current, s.battery_ok);
  s.resistance = (s.battery_power > 0.0).select(Array::Constant(n, r_dis_), r_chg_);
  const ElectricTraction& t = traction_;
  const double r_sc = supercap_.parameters().series_resistance;
  int c = 0;
  auto put = [&](const auto& values) { Map(pairs.signals[c++], n) = values; };
  auto put_constant = [&](double v) { Map(pairs.signals[c++], n).setConstant(v); };
  put_constant(t.vehicle_speed(k));
  put_constant(t.wheel_power(k));
  put_constant(t.wheel_torque(k));
  put_constant(t.motor_speed(k));
  put_constant(t.motor_torque(k));
  put_constant(t.motor_electric_power(k));
  put(s.battery_power);
  put(s.battery_current);
  put(ocv_ * s.battery_current);
  put_constant(auxiliary_power_);
  put_constant(t.brake_power(k));
  put(dcdc_power);
  put(s.supercap_power);
  put(s.supercap_current);
  // U I: what the capacitor itself gives (its terminals give U I - R I^2).
  put(voltage * s.supercap_current);
  put(s.resistance * s.battery_current.square());
  put(r_sc * s.supercap_current.square());
  put(s.supercap_power - dcdc_power);
  put_constant(t.motor_electric_power(k) - t.motor_torque(k) * t.motor_speed(k));
  put_constant(t.reduction_loss(k));
  put_constant(t.inertia_power(k));
}

}  // namespace dpem::problems::detail
