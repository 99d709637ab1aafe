#include "detail/eco_driving_model.hpp"

#include <algorithm>
#include <cmath>

#include "detail/thread_scratch.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems::detail {

namespace {

using models::Array;
using models::Mask;
using Map = Eigen::Map<Array>;

// Scratch per thread: sized on first use, reused stage after stage (no allocation in the loop).
struct Scratch {
  Array v_next, dt, mean_speed, motor_speed, motor_torque, max_torque, min_torque, motor_power,
      battery_power, battery_current, through_force;
  Mask moves, motor_ok, battery_ok;
  void Resize(Eigen::Index n) {
    ResizeEach(n, v_next, dt, mean_speed, motor_speed, motor_torque, max_torque, min_torque,
               motor_power, battery_power, battery_current, through_force, moves, motor_ok,
               battery_ok);
  }
};

}  // namespace

EcoDrivingModel::EcoDrivingModel(const EcoDrivingParams& p)
    : vehicle_(p.vehicle.params),
      gamma_(p.reduction_ratio),
      eta_(p.reduction_efficiency),
      motor_(p.motor.Make()),
      battery_(p.battery.Make()),
      auxiliary_power_(p.auxiliary_power),
      time_price_(p.time_price) {
  const models::BatteryParameters& b = battery_.parameters();
  ocv_ = b.open_circuit_voltage(0.5);
  r_dis_ = b.discharge_resistance(0.5);
  r_chg_ = b.charge_resistance(0.5);
  const double r = vehicle_.wheel_radius;
  effective_mass_ = vehicle_.InertialMass() + p.motor.inertia * gamma_ * gamma_ / (r * r);
}

double EcoDrivingModel::max_force() const {
  Array w(1), max_t(1), min_t(1);
  w(0) = 0.0;
  motor_.TorqueLimits(w, max_t, min_t);
  return max_t(0) * gamma_ * eta_ / vehicle_.wheel_radius;
}

double EcoDrivingModel::Resistance(double v, double alpha) const {
  const models::VehicleParams& b = vehicle_;
  return 0.5 * b.air_density * b.frontal_area * b.drag_coefficient * v * v +
         b.rolling_resistance * b.mass * b.gravity * std::cos(alpha) +
         b.mass * b.gravity * std::sin(alpha);
}

std::vector<std::string> EcoDrivingModel::signal_names() const {
  namespace s = signals;
  // No battery_power: the summary integrates that over a time step, and the step here is a
  // distance; the figures carry the energy.
  return {s::kVehicleSpeed,       "wheel_force",
          s::kWheelPower,         "stage_time",
          s::kMotorSpeed,         s::kMotorTorque,
          s::kMotorElectricPower, "battery_terminal_power",
          s::kBatteryCurrent,     s::kBatteryChemicalPower,
          s::kAuxiliaryPower,     s::kBrakePower,
          "kinetic_power",        "road_load_power",
          "motor_loss",           "reduction_loss",
          "battery_loss"};
}

void EcoDrivingModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  const double ds = stage.h, alpha = stage.w[0], r = vehicle_.wheel_radius;
  const double* v = pairs.x[0];
  const double* t = pairs.x[1];
  const double* force = pairs.u[0];
  for (Eigen::Index p = 0; p < n; ++p) {
    // Kinetic energy over the step, explicit in distance.
    const double e =
        v[p] * v[p] + 2.0 * ds * (force[p] - Resistance(v[p], alpha)) / effective_mass_;
    const double v1 = std::sqrt(std::max(e, 0.0));
    s.moves(p) = e >= 0.0 && v[p] + v1 > 0.0;
    s.v_next(p) = v1;
    s.dt(p) = s.moves(p) ? 2.0 * ds / (v[p] + v1) : 0.0;
    s.mean_speed(p) = 0.5 * (v[p] + v1);
    s.motor_speed(p) = gamma_ * s.mean_speed(p) / r;
  }
  motor_.TorqueLimits(s.motor_speed, s.max_torque, s.min_torque);
  for (Eigen::Index p = 0; p < n; ++p) {
    const double f = force[p];
    // Braking: the motor generates within its limits, the friction brakes take the rest.
    s.motor_torque(p) =
        f >= 0.0 ? f * r / (gamma_ * eta_) : std::max(f * r * eta_ / gamma_, s.min_torque(p));
    s.through_force(p) = f >= 0.0 ? f : s.motor_torque(p) * gamma_ / (eta_ * r);
  }
  motor_.Evaluate(s.motor_speed, s.motor_torque, s.motor_power, s.motor_ok);
  s.battery_power = s.motor_power + auxiliary_power_;
  battery_.Current(ocv_, r_dis_, r_chg_, s.battery_power, s.battery_current, s.battery_ok);
  for (Eigen::Index p = 0; p < n; ++p) {
    pairs.x_next[0][p] = s.v_next(p);
    pairs.x_next[1][p] = t[p] + s.dt(p);
    pairs.cost[p] = ocv_ * s.battery_current(p) * s.dt(p) + time_price_ * s.dt(p);
    pairs.feasible[p] = s.moves(p) && s.motor_ok(p) && s.battery_ok(p);
  }
  if (pairs.signals == nullptr) return;

  const Eigen::Map<const Array> v0(v, n), f(force, n);
  int c = 0;
  auto put = [&](const auto& values) { Map(pairs.signals[c++], n) = values; };
  auto put_constant = [&](double value) { Map(pairs.signals[c++], n).setConstant(value); };
  const models::VehicleParams& b = vehicle_;
  const double c2 = 0.5 * b.air_density * b.frontal_area * b.drag_coefficient;
  const double c0 = b.rolling_resistance * b.mass * b.gravity * std::cos(alpha) +
                    b.mass * b.gravity * std::sin(alpha);
  const auto resistance = c0 + c2 * v0.square();
  put(s.mean_speed);
  put(f);
  put(f * s.mean_speed);
  put(s.dt);
  put(s.motor_speed);
  put(s.motor_torque);
  put(s.motor_power);
  put(s.battery_power);
  put(s.battery_current);
  put(ocv_ * s.battery_current);
  put_constant(auxiliary_power_);
  put((s.through_force - f) * s.mean_speed);
  // F v_mean = 1/2 m_eff (v_k+1^2 - v_k^2) / dt + F_res(v_k) v_mean: the step's equation.
  put(0.5 * effective_mass_ * (s.v_next.square() - v0.square()) / s.dt);
  put(resistance * s.mean_speed);
  put(s.motor_power - s.motor_torque * s.motor_speed);
  put(s.motor_torque * s.motor_speed - s.through_force * s.mean_speed);
  const auto resistance_in_use = (s.battery_power > 0.0).select(Array::Constant(n, r_dis_), r_chg_);
  put(resistance_in_use * s.battery_current.square());
}

}  // namespace dpem::problems::detail
