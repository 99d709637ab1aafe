#include "detail/shooting_section.hpp"

#include "dpem/controllers/shooting.hpp"

namespace dpem::controllers::detail {

namespace {

void DeclareShooting(base::ParameterSet& s, const std::string& t, ShootingOptions& o) {
  s.Section(t, "Shooting of ECMS's s and PMP's s0 by bisection on the final SOC.");
  s.Number(t + ".lower", &o.lower, 1e-6, 1e3, "-", "Lower end of the initial bracket");
  s.Number(t + ".upper", &o.upper, 1e-6, 1e3, "-", "Upper end of the initial bracket");
  s.Integer(t + ".max_expansions", &o.max_expansions, 0, 50,
            "Times the bracket may be widened (halved below, doubled above)");
  s.Number(t + ".soc_tolerance", &o.soc_tolerance, 1e-9, 1.0, "-",
           "Final SOC window: [target, target + this]");
  s.Number(t + ".factor_tolerance", &o.factor_tolerance, 1e-15, 1.0, "-",
           "Bisection stops at this bracket width (relative)");
  s.Integer(t + ".max_iterations", &o.max_iterations, 2, 10000, "Most simulations");
}

}  // namespace

std::shared_ptr<const ParameterSection> ShootingSection() {
  return MakeSection<ShootingOptions>("shooting", DeclareShooting);
}

}  // namespace dpem::controllers::detail
