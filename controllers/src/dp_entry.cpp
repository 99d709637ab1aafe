#include "dpem/controllers/dp_entry.hpp"

#include <memory>

#include "detail/entry_helpers.hpp"
#include "dpem/base/json_number.hpp"
#include "dpem/controllers/soc_value.hpp"
#include "dpem/dp/solver.hpp"

namespace dpem::controllers {

namespace {

using detail::Format;

PreparedController PrepareDp(const ControllerContext& c) {
  PreparedController p;
  // The cost-to-go of stage 0 gives the marginal value of the store; keep the tables.
  dp::Options options = c.dp_options;
  options.store_cost_to_go = true;
  auto solution = std::make_shared<dp::Solution>(dp::Solve(*c.dp_problem, options));
  const dp::Statistics& st = solution->statistics;
  p.setup_seconds = st.backward_seconds;
  p.setup_pairs_evaluated = st.pairs_evaluated;
  p.peak_bytes = st.peak_bytes();
  const dp::Options& o = solution->options;
  p.details = {{"boundary", dp::ToString(o.boundary)},
               {"interpolation", dp::ToString(o.interpolation)},
               {"forward", dp::ToString(o.forward)},
               {"threads", st.num_threads},
               {"backward_time_s", st.backward_seconds},
               {"cost_to_go_initial", base::JsonNumber(solution->cost_to_go_initial)}};
  if (!solution->ok()) {
    p.status = solution->status;
    p.message = solution->message;
    return p;
  }
  p.controller = dp::MakeOptimalController(*c.dp_problem, *solution);
  p.note = Format("backward sweep %.2f s, %.3g (x, u) pairs", st.backward_seconds,
                  static_cast<double>(st.pairs_evaluated));
  const int store = c.capabilities.store_state;
  if (c.plant.soc_state >= 0 && store == c.plant.soc_state) {
    p.soc_value = MarginalSocValue(*c.dp_problem, *solution, c.plant.soc_state);
    const double s =
        p.soc_value * c.plant.fuel_lower_heating_value / c.plant.battery_energy_per_soc;
    p.details["soc_value_kg_per_soc"] = base::JsonNumber(p.soc_value);
    p.details["marginal_equivalence_factor"] = base::JsonNumber(s);
    p.note += Format("; marginal value of SOC: s = %.4f", s);
  } else if (store >= 0) {
    // Another store (a flywheel's speed, a capacitor's voltage): the slope over 1 % of its grid
    // on either side, in cost per unit of the state.
    const dp::Axis& axis = c.dp_problem->grid.axis(store);
    p.soc_value = MarginalSocValue(*c.dp_problem, *solution, store, 0.01 * (axis.hi() - axis.lo()));
    const std::string name = c.dp_problem->grid.names()[static_cast<std::size_t>(store)];
    p.details["store_value_per_unit"] = base::JsonNumber(p.soc_value);
    p.note += "; marginal value of " + name + Format(": %.4g per unit", p.soc_value);
  }
  p.keep_alive = solution;
  return p;
}

}  // namespace

ControllerEntry DpEntry() {
  ControllerEntry e;
  e.name = "dp";
  e.description = "dynamic programming: the benchmark (backward sweep, then its policy forward)";
  e.prepare = PrepareDp;
  return e;
}

}  // namespace dpem::controllers
