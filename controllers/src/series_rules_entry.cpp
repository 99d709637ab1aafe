#include <memory>

#include "detail/entry_helpers.hpp"
#include "dpem/controllers/series_rules.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/traits.hpp"

namespace dpem::controllers {

namespace {

using detail::Format;

void DeclareThermostat(base::ParameterSet& s, const std::string& t, ThermostatOptions& o) {
  s.Section(t, "Series HEV thermostat: genset on/off by SOC with hysteresis.");
  s.Number(t + ".soc_on_offset", &o.soc_on_offset, -1.0, 1.0, "-", "On below target + this");
  s.Number(t + ".soc_off_offset", &o.soc_off_offset, -1.0, 1.0, "-", "Off above target + this");
  s.Number(t + ".on_power", &o.on_power, 0.0, 1e7, "W",
           "Engine power while on (0: the genset's most efficient point)");
}

void DeclareFollower(base::ParameterSet& s, const std::string& t, PowerFollowerOptions& o) {
  s.Section(t, "Series HEV power follower: the genset follows the demand, shifted by SOC.");
  s.Number(t + ".shift_power", &o.shift_power, 0.0, 1e7, "W",
           "Battery power aimed at at the edge of the SOC band");
  s.Number(t + ".soc_band", &o.soc_band, 1e-6, 1.0, "-", "Half width of the SOC band");
  s.Number(t + ".on_power", &o.on_power, 0.0, 1e7, "W",
           "The genset runs while the bus demand exceeds this");
}

PreparedController PrepareFollower(const ControllerContext& c) {
  PreparedController p;
  const PowerFollowerOptions& o = c.settings.Get<PowerFollowerOptions>("follower");
  p.controller = std::make_unique<PowerFollowerController>(c.plant, o);
  p.note = Format("power follower: on above %.1f kW, shift %.1f kW", o.on_power / 1e3,
                  o.shift_power / 1e3);
  p.details = c.settings.ToJson("follower");
  p.details["strategy"] = "power follower";
  return p;
}

PreparedController PrepareThermostat(const ControllerContext& c) {
  PreparedController p;
  const ThermostatOptions& o = c.settings.Get<ThermostatOptions>("thermostat");
  p.controller = std::make_unique<ThermostatController>(c.plant, o);
  p.note = Format("on below SOC %.3f, off above %.3f", c.plant.soc_target + o.soc_on_offset,
                  c.plant.soc_target + o.soc_off_offset);
  p.details = c.settings.ToJson("thermostat");
  p.details["soc_on"] = c.plant.soc_target + o.soc_on_offset;
  p.details["soc_off"] = c.plant.soc_target + o.soc_off_offset;
  return p;
}

ControllerNeeds GensetNeeds(std::vector<std::string> signals) {
  ControllerNeeds n;
  n.soc = true;
  n.fuel = true;
  n.traits = {problems::traits::kGenset};
  n.signals = std::move(signals);
  return n;
}

}  // namespace

ControllerEntry PowerFollowerEntry() {
  namespace s = problems::signals;
  ControllerEntry e;
  e.name = "rule";
  e.description = "rule-based, genset: the power follower, the demand shifted by SOC";
  e.needs = GensetNeeds({s::kEngineOn, s::kBatteryPower});
  e.sections = {MakeSection<PowerFollowerOptions>("follower", DeclareFollower)};
  e.prepare = PrepareFollower;
  return e;
}

ControllerEntry ThermostatEntry() {
  namespace s = problems::signals;
  ControllerEntry e;
  e.name = "thermostat";
  e.description = "genset thermostat: on/off by SOC at its best point";
  e.needs = GensetNeeds({s::kEngineOn, s::kEnginePower, s::kFuelRate, s::kBatteryPower});
  e.sections = {MakeSection<ThermostatOptions>("thermostat", DeclareThermostat)};
  e.prepare = PrepareThermostat;
  return e;
}

}  // namespace dpem::controllers
