#include <memory>

#include "detail/entry_helpers.hpp"
#include "dpem/controllers/adaptive_ecms.hpp"

namespace dpem::controllers {

namespace {

void DeclareAdaptiveEcms(base::ParameterSet& s, const std::string& t, AdaptiveEcmsOptions& o) {
  s.Section(t, "Adaptive ECMS: s = s0 + Kp (SOC* - SOC) + Ki integral (SOC* - SOC) dt.");
  s.Number(t + ".initial_equivalence_factor", &o.initial_equivalence_factor, 1e-3, 100.0, "-",
           "s0, the factor at zero SOC error");
  s.Number(t + ".proportional_gain", &o.proportional_gain, 0.0, 1e6, "1/SOC",
           "Kp, per unit SOC error");
  s.Number(t + ".integral_gain", &o.integral_gain, 0.0, 1e6, "1/(SOC s)",
           "Ki, per unit SOC error and second");
  s.Number(t + ".min_equivalence_factor", &o.min_equivalence_factor, 1e-3, 100.0, "-",
           "Lower limit of s");
  s.Number(t + ".max_equivalence_factor", &o.max_equivalence_factor, 1e-3, 100.0, "-",
           "Upper limit of s");
  s.Choice(t + ".battery_signal", &o.battery_signal, {"battery_chemical_power", "battery_power"},
           "Battery power weighed by s");
}

PreparedController PrepareAdaptiveEcms(const ControllerContext& c) {
  PreparedController p;
  const AdaptiveEcmsOptions& o = c.settings.Get<AdaptiveEcmsOptions>("aecms");
  auto controller = std::make_unique<AdaptiveEcmsController>(c.plant, o);
  const AdaptiveEcmsController* raw = controller.get();
  p.controller = std::move(controller);
  p.note =
      detail::Format("s0 = %.3f, Kp = %.3g", o.initial_equivalence_factor, o.proportional_gain) +
      detail::Format(", Ki = %.3g per s", o.integral_gain);
  p.details = c.settings.ToJson("aecms");
  p.details["soc_target"] = c.plant.soc_target;
  p.annotate = [raw](dp::Trajectory& t) {
    detail::AppendSignal(t, "equivalence_factor", raw->factors());
  };
  return p;
}

}  // namespace

ControllerEntry AdaptiveEcmsEntry() {
  ControllerEntry e;
  e.name = "aecms";
  e.description = "adaptive ECMS: the factor follows the SOC by a PI law (causal)";
  e.needs.soc = true;
  e.needs.fuel = true;
  e.sections = {MakeSection<AdaptiveEcmsOptions>("aecms", DeclareAdaptiveEcms)};
  e.prepare = PrepareAdaptiveEcms;
  return e;
}

}  // namespace dpem::controllers
