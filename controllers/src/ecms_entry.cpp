#include <memory>

#include "detail/entry_helpers.hpp"
#include "detail/shooting_section.hpp"
#include "dpem/controllers/ecms.hpp"

namespace dpem::controllers {

namespace {

void DeclareEcms(base::ParameterSet& s, const std::string& t, EcmsOptions& o) {
  s.Section(t, "ECMS (book 7.3): minimize g + s h P / H_l over the DP's input grid.");
  s.Flag(t + ".shoot", &o.shoot,
         "Shoot s so that the final SOC meets the target (not causal); false uses "
         "equivalence_factor");
  s.Number(t + ".equivalence_factor", &o.equivalence_factor, 1e-3, 100.0, "-",
           "Constant equivalence factor s when not shot");
  s.Choice(t + ".battery_signal", &o.battery_signal, {"battery_chemical_power", "battery_power"},
           "Battery power weighed by s: chemical U_oc I, or at the terminals");
}

PreparedController PrepareEcms(const ControllerContext& c) {
  PreparedController p;
  EcmsOptions o = c.settings.Get<EcmsOptions>("ecms");
  const detail::Factor f = detail::ShootOrTake(
      c, o.shoot, o.equivalence_factor,
      [&](double s) {
        EcmsOptions shot = o;
        shot.equivalence_factor = s;
        return std::make_unique<EcmsController>(c.plant, shot);
      },
      p);
  o.equivalence_factor = f.value;
  p.controller = std::make_unique<EcmsController>(c.plant, o);
  p.note = f.note;
  p.details["equivalence_factor"] = o.equivalence_factor;
  p.details["battery_signal"] = o.battery_signal;
  p.details["shoot"] = o.shoot;
  const double s = o.equivalence_factor;
  p.annotate = [s](dp::Trajectory& t) {
    detail::AppendSignal(t, "equivalence_factor",
                         std::vector<double>(static_cast<std::size_t>(t.num_stages()), s));
  };
  return p;
}

}  // namespace

ControllerEntry EcmsEntry() {
  ControllerEntry e;
  e.name = "ecms";
  e.description = "ECMS with a constant equivalence factor, shot to the final SOC target";
  e.needs.soc = true;
  e.needs.fuel = true;
  e.sections = {MakeSection<EcmsOptions>("ecms", DeclareEcms), detail::ShootingSection()};
  e.prepare = PrepareEcms;
  return e;
}

}  // namespace dpem::controllers
