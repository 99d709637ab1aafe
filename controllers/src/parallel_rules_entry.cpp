#include <limits>
#include <memory>

#include "detail/entry_helpers.hpp"
#include "dpem/controllers/parallel_rules.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/traits.hpp"

namespace dpem::controllers {

namespace {

void DeclareParallelRule(base::ParameterSet& s, const std::string& t, ParallelRuleOptions& o) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  s.Section(t, "Parallel HEV rules: electric launch, load-point shifting by SOC, regeneration.");
  s.Number(t + ".launch_speed", &o.launch_speed, 0.0, 100.0, "m/s",
           "Electric launch below this vehicle speed");
  s.Number(t + ".launch_power", &o.launch_power, 0.0, 1e7, "W", "... and below this wheel power");
  s.Number(t + ".launch_soc_margin", &o.launch_soc_margin, 0.0, 1.0, "-",
           "... while the SOC is above target - this margin");
  s.Number(t + ".electric_power", &o.electric_power, 0.0, 1e7, "W",
           "Electric drive at any speed below this wheel power while the SOC is above the target");
  s.Number(t + ".min_engine_torque", &o.min_engine_torque, 0.0, 1e5, "N m",
           "The load-point shift keeps the engine torque at or above this");
  s.Number(t + ".shift_power", &o.shift_power, 0.0, 1e7, "W",
           "Battery power of the load-point shift at the edge of the SOC band");
  s.Number(t + ".soc_band", &o.soc_band, 1e-6, 1.0, "-",
           "Half width of the SOC band of the load-point shift");
  s.Number(t + ".max_regen_power", &o.max_regen_power, 1.0, kInf, "W",
           "Most power recovered while braking (inf: the limits of machine and battery)");
}

PreparedController PrepareParallelRule(const ControllerContext& c) {
  using detail::Format;
  PreparedController p;
  const ParallelRuleOptions& o = c.settings.Get<ParallelRuleOptions>("rule");
  p.controller = std::make_unique<ParallelRuleController>(c.plant, o);
  p.note = Format("electric launch below %.0f km/h and %.1f kW", o.launch_speed * 3.6,
                  o.launch_power / 1e3) +
           Format(", electric below %.1f kW; load-point shift %.1f kW", o.electric_power / 1e3,
                  o.shift_power / 1e3) +
           Format(" over +-%.3f SOC, engine >= %.0f N m", o.soc_band, o.min_engine_torque);
  p.details = c.settings.ToJson("rule");
  p.details["strategy"] = "electric launch, load-point shifting by SOC, regenerative braking";
  return p;
}

}  // namespace

ControllerEntry ParallelRuleEntry() {
  namespace s = problems::signals;
  ControllerEntry e;
  e.name = "rule";
  e.description = "rule-based, parallel drivetrain: electric launch and load-point shifting by SOC";
  e.needs.soc = true;
  e.needs.fuel = true;
  e.needs.traits = {problems::traits::kParallelDrivetrain};
  e.needs.signals = {s::kEngineOn,     s::kBatteryPower, s::kFuelRate,    s::kEnginePower,
                     s::kEngineTorque, s::kWheelPower,   s::kVehicleSpeed};
  e.sections = {MakeSection<ParallelRuleOptions>("rule", DeclareParallelRule)};
  e.prepare = PrepareParallelRule;
  return e;
}

}  // namespace dpem::controllers
