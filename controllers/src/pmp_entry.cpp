#include <memory>

#include "detail/entry_helpers.hpp"
#include "detail/shooting_section.hpp"
#include "dpem/controllers/pmp.hpp"

namespace dpem::controllers {

namespace {

void DeclarePmp(base::ParameterSet& s, const std::string& t, PmpOptions& o) {
  s.Section(t, "PMP: minimize g + lambda dSOC, the co-state carried by its dynamics.");
  s.Flag(t + ".shoot", &o.shoot, "Shoot the initial co-state (not causal)");
  s.Number(t + ".initial_equivalence_factor", &o.initial_equivalence_factor, 1e-3, 100.0, "-",
           "Initial co-state as s0 = -lambda0 H_l / (Q_0 U_oc), when not shot");
  s.Number(t + ".soc_step", &o.soc_step, 1e-9, 0.1, "-",
           "Half step in SOC of the central difference for the co-state dynamics");
}

PreparedController PreparePmp(const ControllerContext& c) {
  PreparedController p;
  PmpOptions o = c.settings.Get<PmpOptions>("pmp");
  const detail::Factor f = detail::ShootOrTake(
      c, o.shoot, o.initial_equivalence_factor,
      [&](double s) {
        PmpOptions shot = o;
        shot.initial_equivalence_factor = s;
        return std::make_unique<PmpController>(c.plant, shot);
      },
      p);
  o.initial_equivalence_factor = f.value;
  auto controller = std::make_unique<PmpController>(c.plant, o);
  const PmpController* raw = controller.get();
  p.controller = std::move(controller);
  p.note = f.note;
  p.details["initial_equivalence_factor"] = o.initial_equivalence_factor;
  p.details["initial_costate_kg_per_soc"] = raw->CostateOf(o.initial_equivalence_factor);
  p.details["soc_step"] = o.soc_step;
  p.details["shoot"] = o.shoot;
  p.annotate = [raw](dp::Trajectory& t) {
    detail::AppendSignal(t, "costate", raw->costates());
    detail::AppendSignal(t, "equivalence_factor", raw->EquivalenceFactors());
  };
  return p;
}

}  // namespace

ControllerEntry PmpEntry() {
  ControllerEntry e;
  e.name = "pmp";
  e.description = "PMP: the co-state carried by its SOC dynamics, its initial value shot";
  e.needs.soc = true;
  e.needs.fuel = true;
  e.sections = {MakeSection<PmpOptions>("pmp", DeclarePmp), detail::ShootingSection()};
  e.prepare = PreparePmp;
  return e;
}

}  // namespace dpem::controllers
