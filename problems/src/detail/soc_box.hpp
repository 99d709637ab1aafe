// The final box and the start of the SOC-state problems (parallel, series, power-split HEVs):
// the three write them the same way, whatever further discrete states they carry.
#pragma once

#include "dpem/dp/problem.hpp"
#include "dpem/problems/component_config.hpp"

namespace dpem::problems::detail {

// SOC (state 0) ends within [soc.final_min, soc.final_max] and starts at soc.initial; every
// further state of the problem's `num_states` (engine on/off, previous gear) ends free and
// starts at 0 (engine off, no gear engaged).
void SetSocBoxAndStart(const SocConfig& soc, int num_states, dp::Problem* problem);

}  // namespace dpem::problems::detail
