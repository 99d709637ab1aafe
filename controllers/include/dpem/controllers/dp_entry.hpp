// DP as a controller of the comparison: its backward sweep, then its policy forward through the
// same simulator as every causal controller. It applies to every problem.
#pragma once

#include "dpem/controllers/registry.hpp"

namespace dpem::controllers {

// "dp": DP's options are the context's dp_options; its preparation finds the marginal value of
// the energy store (soc_value.hpp) by which the comparison values the others' final deviations.
ControllerEntry DpEntry();

}  // namespace dpem::controllers
