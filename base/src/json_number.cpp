#include "dpem/base/json_number.hpp"

#include <cmath>

namespace dpem::base {

nlohmann::json JsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

}  // namespace dpem::base
