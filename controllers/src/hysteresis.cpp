#include "dpem/controllers/hysteresis.hpp"

#include <memory>
#include <stdexcept>

#include "detail/candidates.hpp"
#include "detail/entry_helpers.hpp"
#include "dpem/problems/signals.hpp"

namespace dpem::controllers {

namespace {

void DeclareHysteresis(base::ParameterSet& s, const std::string& t, HysteresisOptions& o) {
  s.Section(t, "Engine on/off by the energy store with hysteresis (the flywheel hybrid).");
  s.Number(t + ".on_below", &o.on_below, -1.0, 2.0, "-",
           "On below this share of the store's final box (0 its lower end, 1 its upper end)");
  s.Number(t + ".off_above", &o.off_above, -1.0, 2.0, "-", "Off above this share of the box");
}

PreparedController PrepareHysteresis(const ControllerContext& c) {
  PreparedController p;
  const HysteresisOptions& o = c.settings.Get<HysteresisOptions>("hysteresis");
  const int store = c.capabilities.store_state;
  p.controller = std::make_unique<HysteresisController>(store, o);
  const double on = detail::StoreTarget(*c.dp_problem, store, o.on_below);
  const double off = detail::StoreTarget(*c.dp_problem, store, o.off_above);
  const std::string name = c.dp_problem->grid.names()[static_cast<std::size_t>(store)];
  p.note = "engine on below " + name + detail::Format(" %.4g, off above %.4g", on, off);
  p.details = c.settings.ToJson("hysteresis");
  p.details["store_on"] = on;
  p.details["store_off"] = off;
  return p;
}

}  // namespace

std::string HysteresisOptions::Validate() const {
  if (!(off_above > on_below)) return "HysteresisOptions.off_above must exceed on_below";
  return "";
}

HysteresisController::HysteresisController(int store_state, HysteresisOptions options)
    : store_state_(store_state), options_(options) {
  if (store_state_ < 0) throw std::invalid_argument("hysteresis: the problem has no energy store");
  if (const std::string bad = options_.Validate(); !bad.empty()) {
    throw std::invalid_argument(bad);
  }
}

void HysteresisController::Reset(const dp::Problem& problem) {
  problem_ = &problem;
  engine_on_ = detail::RequireSignal(problem, problems::signals::kEngineOn, "hysteresis");
  on_level_ = detail::StoreTarget(problem, store_state_, options_.on_below);
  off_level_ = detail::StoreTarget(problem, store_state_, options_.off_above);
  on_ = false;
}

bool HysteresisController::Decide(const dp::Stage& stage, std::span<const double> x,
                                  dp::StageEvaluator& evaluator, std::span<double> u) {
  const double store = x[static_cast<std::size_t>(store_state_)];
  if (store < on_level_) on_ = true;
  if (store > off_level_) on_ = false;
  const dp::StageEvaluation& e = evaluator.EvaluateGrid(stage.k, x);
  int64_t c = detail::CheapestWithEngine(e, engine_on_, on_);
  if (c < 0) c = detail::CheapestWithEngine(e, engine_on_, !on_);
  if (c < 0) return false;
  detail::SetGridInput(*problem_, c, u.data());
  return true;
}

ControllerEntry HysteresisEntry() {
  ControllerEntry e;
  e.name = "hysteresis";
  e.description = "engine on/off by the energy store with hysteresis (flywheel hybrid)";
  e.needs.store = true;
  e.needs.fuel = true;
  e.needs.num_inputs = 1;  // engine_on alone: a genset with its power as well is the thermostat's
  e.needs.inputs = {problems::signals::kEngineOn};
  e.needs.signals = {problems::signals::kEngineOn};
  e.sections = {MakeSection<HysteresisOptions>("hysteresis", DeclareHysteresis)};
  e.prepare = PrepareHysteresis;
  return e;
}

}  // namespace dpem::controllers
