// A number as JSON, which has no infinity and no NaN: those are null. Every summary, statistics
// and table file writes its figures so (an infeasible run's fuel, an unbounded cost).
#pragma once

#include <nlohmann/json.hpp>

namespace dpem::base {

nlohmann::json JsonNumber(double v);

}  // namespace dpem::base
