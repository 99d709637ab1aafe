// What the registry entries of the controllers share: formatting their notes and details, the
// shooting of ECMS's and PMP's factor, and extra trajectory columns.
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dpem/base/json_number.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/controllers/shooting.hpp"

namespace dpem::controllers::detail {

double SecondsSince(std::chrono::steady_clock::time_point since);
// snprintf of one or two numbers.
std::string Format(const char* format, double a, double b = 0.0);

// Appends a per-stage column to the trajectory's signals (values of the stages; NaN-padded).
void AppendSignal(dp::Trajectory& t, const std::string& name, const std::vector<double>& values);

// The factor to run with: shot to the final SOC window when `shoot` (time, pairs and the shooting
// record go into p), else `given`; and the note that says which.
struct Factor {
  double value = 0.0;
  std::string note;
};
Factor ShootOrTake(const ControllerContext& c, bool shoot, double given,
                   const FactorController& make, PreparedController& p);

// The target of a controller that keeps an energy store within the final box: the box's lower
// end plus `fraction` of its width (the whole grid where the box is open).
double StoreTarget(const dp::Problem& problem, int state, double fraction);

}  // namespace dpem::controllers::detail
