#include "detail/electric_traction.hpp"

#include <algorithm>
#include <cmath>

namespace dpem::problems::detail {

namespace {

// Where braking would generate more than max_regen_power, the motor takes less of the wheels'
// braking torque (found by bisection on it: the generated power grows with it) and the friction
// brakes the rest. Once per stage when a problem is built.
void LimitRegeneration(const ElectricDrive& drive, const models::ElectricMachine& motor,
                       ElectricTraction& t) {
  const double gamma = drive.reduction_ratio, eta = drive.reduction_efficiency;
  models::Array w(1), torque(1), power(1);
  models::Mask ok(1);
  for (Eigen::Index k = 0; k < t.motor_speed.size(); ++k) {
    if (!(t.motor_electric_power(k) < -drive.max_regen_power)) continue;
    const double inertia = t.motor_speed(k) > 0.0 ? t.inertia_power(k) / t.motor_speed(k) : 0.0;
    w(0) = t.motor_speed(k);
    // The wheel torque the motor takes: from all it took (too much power) towards none.
    double lo = (t.motor_torque(k) - inertia) * gamma / eta, hi = 0.0;
    auto generated = [&](double through) {
      torque(0) = through * eta / gamma + inertia;
      motor.Evaluate(w, torque, power, ok);
      return power(0);
    };
    for (int i = 0; i < 100 && hi - lo > 1e-12 * (1.0 - lo); ++i) {
      const double mid = 0.5 * (lo + hi);
      (generated(mid) < -drive.max_regen_power ? lo : hi) = mid;
    }
    const double through = hi, wheel_torque = t.wheel_torque(k);
    t.motor_torque(k) = through * eta / gamma + inertia;
    t.brake_power(k) = (through - wheel_torque) * t.wheel_speed(k);
    t.reduction_loss(k) = through * eta / gamma * t.motor_speed(k) - through * t.wheel_speed(k);
    t.motor_electric_power(k) = generated(through);
    t.motor_feasible(k) = ok(0);
  }
}

}  // namespace

ElectricTraction MakeElectricTraction(const ElectricDrive& drive, const models::Cycle& cycle,
                                      const models::ElectricMachine& motor) {
  const models::Vehicle vehicle(drive.vehicle);
  const models::WheelDemand d = vehicle.Demand(cycle);
  const Eigen::Index n = d.speed.size();
  const double gamma = drive.reduction_ratio;
  const double eta = drive.reduction_efficiency;
  const double inertia_per_accel = drive.rotor_inertia * gamma / drive.vehicle.wheel_radius;

  ElectricTraction t;
  t.vehicle_speed = d.speed;
  t.acceleration = d.acceleration;
  t.wheel_speed = d.standstill.select(0.0, d.wheel_speed);
  t.wheel_torque = d.standstill.select(0.0, d.wheel_torque);
  t.wheel_power = t.wheel_torque * t.wheel_speed;
  t.motor_speed = gamma * t.wheel_speed;
  models::Array max_torque(n), min_torque(n);
  motor.TorqueLimits(t.motor_speed, max_torque, min_torque);
  t.motor_torque.resize(n);
  t.brake_power.resize(n);
  t.reduction_loss.resize(n);
  t.inertia_power.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double tw = t.wheel_torque(k);
    // The rotor is accelerated with the wheels (nothing at standstill).
    const double inertia = d.standstill(k) ? 0.0 : inertia_per_accel * d.acceleration(k);
    double through = tw, reduction_torque;
    if (tw > 0.0) {
      reduction_torque = tw / (gamma * eta);
    } else {
      // The motor takes as much of the braking torque as its generating limit leaves after
      // braking its own rotor; the friction brakes take the rest.
      const double most = (min_torque(k) - inertia) * gamma / eta;
      through = drive.regenerative_braking ? std::min(0.0, std::max(tw, most)) : 0.0;
      reduction_torque = through * eta / gamma;
    }
    t.motor_torque(k) = reduction_torque + inertia;
    t.brake_power(k) = (through - tw) * t.wheel_speed(k);
    t.reduction_loss(k) = reduction_torque * t.motor_speed(k) - through * t.wheel_speed(k);
    t.inertia_power(k) = inertia * t.motor_speed(k);
  }
  t.motor_electric_power.resize(n);
  t.motor_feasible.resize(n);
  motor.Evaluate(t.motor_speed, t.motor_torque, t.motor_electric_power, t.motor_feasible);
  if (std::isfinite(drive.max_regen_power)) LimitRegeneration(drive, motor, t);
  return t;
}

dp::ExogenousTable TractionExogenous(const ElectricTraction& t, double auxiliary_power) {
  dp::ExogenousTable w(t.vehicle_speed.size(), 5);
  for (Eigen::Index k = 0; k < w.rows(); ++k) {
    w(k, 0) = t.vehicle_speed(k);
    w(k, 1) = t.acceleration(k);
    w(k, 2) = t.wheel_speed(k);
    w(k, 3) = t.wheel_torque(k);
    w(k, 4) = t.motor_electric_power(k) + auxiliary_power;
  }
  return w;
}

std::vector<std::string> TractionExogenousNames() {
  return {"vehicle_speed", "acceleration", "wheel_speed", "wheel_torque", "bus_demand_power"};
}

void DeclareElectricDrive(base::ParameterSet& s, VehicleConfig& vehicle, double* reduction_ratio,
                          double* reduction_efficiency, MachineConfig& motor) {
  vehicle.Declare(s, "vehicle");
  s.Section("reduction", "Fixed reduction between the traction motor and the wheels.");
  s.Number("reduction.ratio", reduction_ratio, 0.1, 100.0, "-", "Motor speed / wheel speed");
  s.Number("reduction.efficiency", reduction_efficiency, 0.01, 1.0, "-",
           "Efficiency, both directions");
  motor.Declare(s, "motor", "Traction motor, driving the wheels through the reduction");
}

}  // namespace dpem::problems::detail
