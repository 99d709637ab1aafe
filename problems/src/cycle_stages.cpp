#include "detail/cycle_stages.hpp"

#include <cmath>

#include "dpem/models/shift_schedule.hpp"

namespace dpem::problems::detail {

StageDemand DemandStages(const models::WheelDemand& demand) {
  StageDemand stages;
  stages.vehicle_speed = demand.speed;
  stages.acceleration = demand.acceleration;
  stages.wheel_speed = demand.wheel_speed;
  stages.wheel_torque = demand.wheel_torque;
  stages.standstill = demand.standstill;
  return stages;
}

models::Cycle CycleAtStep(const models::Cycle& cycle, double h) {
  const double step = cycle.UniformStep();
  if (step > 0.0 && std::abs(step - h) <= 1e-9 * h) return cycle;
  models::Cycle resampled = cycle.Resampled(h);
  resampled.set_name(cycle.name());
  return resampled;
}

models::GearArray StageGears(const GearboxConfig& config, const models::Gearbox& gearbox,
                             double wheel_radius, const models::Cycle& cycle) {
  if (config.choice == "dp") return {};
  if (config.choice == "cycle") {
    if (!cycle.has_gear()) {
      throw base::ConfigError(
          "gearbox.gear_choice = \"cycle\" needs a cycle with a gear column; '" + cycle.name() +
          "' has none");
    }
    models::GearArray gears = cycle.StageGear();
    for (Eigen::Index k = 0; k < gears.size(); ++k) {
      if (gears(k) > gearbox.num_gears()) {
        throw base::ConfigError("cycle '" + cycle.name() + "' engages gear " +
                                std::to_string(gears(k)) + " at stage " + std::to_string(k) +
                                ", but the gearbox has " + std::to_string(gearbox.num_gears()) +
                                " (gearbox.ratios)");
      }
    }
    return gears;
  }
  try {
    return models::ShiftSchedule::FromEngineSpeedBand(gearbox, wheel_radius, config.shift_low_speed,
                                                      config.shift_high_speed)
        .Gears(cycle);
  } catch (const std::exception& e) {
    throw base::ConfigError(std::string("gearbox.shift_low_speed / shift_high_speed: ") + e.what());
  }
}

dp::ExogenousTable ExogenousColumns(const StageDemand& d) {
  const Eigen::Index n = d.vehicle_speed.size();
  dp::ExogenousTable w(n, 5);
  for (Eigen::Index k = 0; k < n; ++k) {
    w(k, 0) = d.vehicle_speed(k);
    w(k, 1) = d.acceleration(k);
    w(k, 2) = d.wheel_speed(k);
    w(k, 3) = d.wheel_torque(k);
    w(k, 4) = d.gear.size() > 0 ? d.gear(k) : 0.0;
  }
  return w;
}

std::vector<std::string> ExogenousNames() {
  return {"vehicle_speed", "acceleration", "wheel_speed", "wheel_torque", "gear"};
}

}  // namespace dpem::problems::detail
