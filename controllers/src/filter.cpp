#include "dpem/controllers/filter.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "detail/candidates.hpp"
#include "detail/entry_helpers.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::controllers {

namespace {

constexpr const char* kDcdcPower = "dcdc_power";

void DeclareFilter(base::ParameterSet& s, const std::string& t, FilterOptions& o) {
  s.Section(t,
            "Frequency split: the battery takes the low-pass-filtered demand, the store the rest.");
  s.Number(t + ".time_constant", &o.time_constant, 1e-3, 1e5, "s",
           "Time constant of the first-order filter of the bus demand");
  s.Number(t + ".shift_power", &o.shift_power, 0.0, 1e7, "W",
           "Battery power added at the edge of the store's band (below the target: charging it)");
  s.Number(t + ".band", &o.band, 1e-6, 1.0, "-",
           "Half width of the band around the target, as a share of the store's grid");
  s.Number(t + ".target", &o.target, 0.0, 1.0, "-",
           "The store's target within its final box: 0 its lower end, 1 its upper end");
}

PreparedController PrepareFilter(const ControllerContext& c) {
  PreparedController p;
  const FilterOptions& o = c.settings.Get<FilterOptions>("filter");
  const int store = c.capabilities.store_state;
  p.controller = std::make_unique<FilterController>(store, o);
  const double target = detail::StoreTarget(*c.dp_problem, store, o.target);
  p.note = detail::Format("battery on the demand filtered over %.1f s, store aimed at %.4g",
                          o.time_constant, target) +
           detail::Format(" +- %.0f %% of its grid (%.1f kW)", 100.0 * o.band, o.shift_power / 1e3);
  p.details = c.settings.ToJson("filter");
  p.details["store_target"] = target;
  return p;
}

}  // namespace

std::string FilterOptions::Validate() const {
  if (!(time_constant > 0.0)) return "FilterOptions.time_constant must be > 0";
  if (!(shift_power >= 0.0) || !std::isfinite(shift_power)) {
    return "FilterOptions.shift_power must be finite and >= 0";
  }
  if (!(band > 0.0)) return "FilterOptions.band must be > 0";
  if (!(target >= 0.0 && target <= 1.0)) return "FilterOptions.target must lie in [0, 1]";
  return "";
}

FilterController::FilterController(int store_state, FilterOptions options)
    : store_state_(store_state), options_(options) {
  if (store_state_ < 0) throw std::invalid_argument("filter: the problem has no energy store");
  if (const std::string bad = options_.Validate(); !bad.empty()) {
    throw std::invalid_argument(bad);
  }
}

void FilterController::Reset(const dp::Problem& problem) {
  problem_ = &problem;
  battery_power_ = detail::RequireSignal(problem, problems::signals::kBatteryPower, "filter");
  dcdc_power_ = detail::RequireSignal(problem, kDcdcPower, "filter");
  target_ = detail::StoreTarget(problem, store_state_, options_.target);
  const dp::Axis& axis = problem.grid.axis(store_state_);
  band_ = options_.band * (axis.hi() - axis.lo());
  filtered_ = 0.0;  // from rest
}

bool FilterController::Decide(const dp::Stage& stage, std::span<const double> x,
                              dp::StageEvaluator& evaluator, std::span<double> u) {
  const dp::StageEvaluation& e = evaluator.EvaluateGrid(stage.k, x);
  if (e.size == 0) return false;
  // The demand at the bus is the same for every candidate: battery plus converter.
  double demand = NAN;
  for (int64_t i = 0; i < e.size && !std::isfinite(demand); ++i) {
    demand = detail::Signal(e, battery_power_, i) + detail::Signal(e, dcdc_power_, i);
  }
  if (std::isfinite(demand)) {
    filtered_ += stage.h * (demand - filtered_) / (options_.time_constant + stage.h);
  }
  const double store = x[static_cast<std::size_t>(store_state_)];
  const double error = std::clamp((target_ - store) / band_, -1.0, 1.0);
  const double aim = filtered_ + options_.shift_power * error;
  const int64_t c = detail::ClosestToTarget(e, battery_power_, aim, [](int64_t) { return true; });
  if (c < 0) return false;
  detail::SetGridInput(*problem_, c, u.data());
  return true;
}

ControllerEntry FilterEntry() {
  ControllerEntry e;
  e.name = "filter";
  e.description =
      "frequency split: the battery takes the filtered demand, the supercapacitor the rest";
  e.needs.store = true;
  e.needs.inputs = {kDcdcPower};
  e.needs.signals = {problems::signals::kBatteryPower, kDcdcPower};
  e.sections = {MakeSection<FilterOptions>("filter", DeclareFilter)};
  e.prepare = PrepareFilter;
  return e;
}

}  // namespace dpem::controllers
