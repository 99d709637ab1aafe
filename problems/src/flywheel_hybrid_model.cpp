#include "detail/flywheel_hybrid_model.hpp"

#include <algorithm>

#include "detail/thread_scratch.hpp"
#include "dpem/models/vehicle.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::problems::detail {

namespace {

using models::Array;
using models::Mask;
using Map = Eigen::Map<Array>;

// Scratch per thread: sized on first use, reused stage after stage (no allocation in the loop).
struct Scratch {
  Array flywheel_power, brake_power, shaft_power, loss, next;
  Mask ok;
  void Resize(Eigen::Index n) {
    ResizeEach(n, flywheel_power, brake_power, shaft_power, loss, next, ok);
  }
};

}  // namespace

FlywheelHybridModel::FlywheelHybridModel(const FlywheelHybridParams& p, const models::Cycle& cycle,
                                         FlywheelHybridProblem::OnPoint on)
    : flywheel_(p.flywheel),
      on_(on),
      link_efficiency_(p.engine_link_efficiency),
      cvt_efficiency_(p.cvt_efficiency),
      max_speed_ratio_(p.max_speed_ratio) {
  const models::WheelDemand d = models::Vehicle(p.vehicle.params).Demand(cycle);
  vehicle_speed_ = d.speed;
  wheel_speed_ = d.standstill.select(0.0, d.wheel_speed);
  wheel_power_ = d.standstill.select(0.0, d.wheel_power);
}

std::vector<std::string> FlywheelHybridModel::signal_names() const {
  namespace s = signals;
  return {s::kVehicleSpeed, s::kWheelPower,   s::kFuelRate,
          s::kEngineSpeed,  s::kEngineTorque, s::kEnginePower,
          s::kEngineOn,     "flywheel_power", "flywheel_released_power",
          s::kBrakePower,   "cvt_loss",       "engine_link_loss",
          "flywheel_loss"};
}

void FlywheelHybridModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size);
  const int k = stage.k;
  Scratch& s = ThreadLocal<Scratch>();
  s.Resize(n);
  const double h = stage.h, p_w = wheel_power_(k), eta = cvt_efficiency_;
  const models::FlywheelParameters& f = flywheel_.parameters();
  // The energy just below the top speed: what braking may fill the flywheel to.
  const double full = 0.5 * f.inertia * f.max_speed * f.max_speed * (1.0 - 1e-12);
  const Eigen::Map<const Array> speed(pairs.x[0], n);
  flywheel_.LossPower(speed, s.loss);
  for (Eigen::Index p = 0; p < n; ++p) {
    const double engine = pairs.u[0][p] > 0.5 ? link_efficiency_ * on_.power : 0.0;
    double brake = 0.0;
    double shaft = p_w > 0.0 ? p_w / eta : p_w * eta;
    if (p_w < 0.0) {
      // The flywheel takes the braking energy up to its top speed; the friction brakes the rest.
      const double energy = 0.5 * f.inertia * speed(p) * speed(p);
      const double fill = (energy - full) / h - s.loss(p);  // P_fw that fills it exactly
      // ... and within its power limit.
      const double least_shaft = std::max(fill, -f.max_power * (1.0 - 1e-12)) + engine;
      if (shaft < least_shaft) {
        brake = std::min(least_shaft / eta - p_w, -p_w);
        shaft = (p_w + brake) * eta;
      }
    }
    s.brake_power(p) = brake;
    s.shaft_power(p) = shaft;
    s.flywheel_power(p) = shaft - engine;
  }
  flywheel_.Step(speed, s.flywheel_power, h, s.next, s.ok);
  const bool moving = wheel_speed_(k) > 0.0;
  for (Eigen::Index p = 0; p < n; ++p) {
    pairs.x_next[0][p] = s.next(p);
    const bool on = pairs.u[0][p] > 0.5;
    pairs.cost[p] = on ? on_.fuel_rate * h : 0.0;
    // The CVT's top ratio bounds the wheel speed by the flywheel's.
    pairs.feasible[p] = s.ok(p) && (!moving || wheel_speed_(k) <= max_speed_ratio_ * speed(p));
  }
  if (pairs.signals == nullptr) return;

  const Eigen::Map<const Array> u(pairs.u[0], n);
  const auto on = (u > 0.5).cast<double>();
  int c = 0;
  auto put = [&](const auto& values) { Map(pairs.signals[c++], n) = values; };
  auto put_constant = [&](double v) { Map(pairs.signals[c++], n).setConstant(v); };
  put_constant(vehicle_speed_(k));
  put_constant(p_w);
  put(on * on_.fuel_rate);
  put(on * on_.speed);
  put(on * on_.torque);
  put(on * on_.power);
  put(on);
  put(s.flywheel_power);
  // -dE/dt over the step: what the flywheel gives up, its losses included.
  put(0.5 * f.inertia * (speed.square() - s.next.square()) / h);
  put(s.brake_power);
  put(s.shaft_power - (p_w + s.brake_power));
  put(on * (1.0 - link_efficiency_) * on_.power);
  put(s.loss);
}

}  // namespace dpem::problems::detail
