#include <functional>
#include <map>

#include "dpem/problems/conventional_vehicle.hpp"
#include "dpem/problems/eco_driving.hpp"
#include "dpem/problems/flywheel_hybrid.hpp"
#include "dpem/problems/fuel_cell_hev.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/problems/pneumatic_hybrid.hpp"
#include "dpem/problems/power_split.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/problems/series_hev.hpp"
#include "dpem/problems/supercap_ev.hpp"

namespace dpem::problems {

namespace {

using Factory = std::function<std::unique_ptr<PowertrainProblem>()>;

const std::vector<std::pair<std::string, Factory>>& Registry() {
  static const std::vector<std::pair<std::string, Factory>> registry = {
      {"conventional", [] { return std::make_unique<ConventionalProblem>(); }},
      {"parallel", [] { return std::make_unique<ParallelHevProblem>(); }},
      {"series", [] { return std::make_unique<SeriesHevProblem>(); }},
      {"power-split", [] { return std::make_unique<PowerSplitProblem>(); }},
      {"pneumatic", [] { return std::make_unique<PneumaticHybridProblem>(); }},
      {"fuel-cell", [] { return std::make_unique<FuelCellHevProblem>(); }},
      {"supercap-ev", [] { return std::make_unique<SupercapEvProblem>(); }},
      {"flywheel", [] { return std::make_unique<FlywheelHybridProblem>(); }},
      {"eco-driving", [] { return std::make_unique<EcoDrivingProblem>(); }},
  };
  return registry;
}

}  // namespace

base::ParameterSet PowertrainProblem::Config() {
  base::ParameterSet s = Parameters();
  s.CycleName("cycle", &cycle_,
              "The driving cycle when --cycle (Python: cycle=) names none, \"\" for nedc; a file "
              "is taken relative to this one");
  return s;
}

std::string PowertrainProblem::CycleFor(const std::string& requested) const {
  if (!requested.empty()) return requested;
  return cycle_.empty() ? "nedc" : cycle_;
}

std::vector<std::string> ProblemNames() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : Registry()) names.push_back(name);
  return names;
}

std::unique_ptr<PowertrainProblem> MakeProblem(const std::string& name) {
  for (const auto& [n, factory] : Registry()) {
    if (n == name) return factory();
  }
  std::string list;
  for (const auto& n : ProblemNames()) list += (list.empty() ? "" : ", ") + n;
  throw base::ConfigError("unknown problem '" + name + "'; known problems: " + list);
}

}  // namespace dpem::problems
