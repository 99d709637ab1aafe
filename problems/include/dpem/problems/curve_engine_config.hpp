// A combustion engine whose Willans line and full-load torque vary with speed (book sec. 3.2:
// e(w) and p_me0(w) depend on the mean piston speed), or a measured fuel map. Where
// EngineConfig holds constants (enough for a car engine driving through a gearbox), an engine
// that chooses its own speed (the generator set of a series hybrid, the engine of a power split)
// needs the speed dependence: with constant e, p_me0 and T_max every point of the full-load curve
// is equally efficient and the optimal operating line is degenerate.
//
// The curves are piecewise linear over one list of speeds; the friction pressure may instead be
// a polynomial in the speed, p_me0(w) = p_me0 + k1 w + k2 w^2, as a fit of a measured map gives
// it. TOML (the one spelling, `dpem info`):
//
//   [engine]
//   speeds = [73.3, 104.7, ...]         # rad/s
//   willans_efficiency = [0.465, ...]   # one value (a constant) or one per speed
//   friction_pressure = [1.0e5, ...]    # likewise; with k1 or k2, one value: p_me0
//   max_torque = [480, 700, ...]        # likewise
//   friction_pressure_per_speed = 0.0   # k1
//   friction_pressure_per_speed_squared = 0.0  # k2
//
// Older power-split files named the full-load curve full_load_speeds / full_load_torques (and
// gave the lists above as single numbers): both are still read, as speeds and max_torque.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dpem/base/parameter_set.hpp"
#include "dpem/models/engine.hpp"
#include "dpem/models/engine_willans.hpp"

namespace dpem::problems {

struct CurveEngineConfig {
  std::string model = "willans";  // "willans" (curves over speed) or "map"
  // Displacement and the EngineProperties (idle and maximum speed, fuel, inertia, start fuel);
  // its curve fields are replaced by the lists below.
  models::WillansEngineParams willans;
  // Breakpoints (rad/s, increasing) of the curves below; each curve has one value (a constant)
  // or one value per breakpoint, interpolated linearly and held beyond the ends.
  std::vector<double> speeds = {0.0};
  std::vector<double> efficiency = {0.4};           // Willans e (-)
  std::vector<double> friction_pressure = {1.0e5};  // p_me0 (Pa)
  std::vector<double> max_torque = {115.0};         // full load (N m)
  // k1 (Pa s/rad) and k2 (Pa s^2/rad^2) of p_me0(w) = friction_pressure + k1 w + k2 w^2, with a
  // single friction_pressure; both 0 (the default): friction_pressure as it is.
  double friction_pressure_per_speed = 0.0;
  double friction_pressure_per_speed_squared = 0.0;
  std::string fuel_map;            // map model: the long-format fuel-rate CSV
  std::string max_torque_curve;    // map model: the full-load (and closed-throttle) torque CSV
  double map_drag_torque = -20.0;  // map model without a closed-throttle column (N m)

  // Declares the keys into `table`, with the former spellings as read-only aliases.
  void Declare(base::ParameterSet& set, const std::string& table);
  // Throws ConfigError (lists of the wrong length, speeds not increasing, a negative polynomial
  // friction pressure, a missing map file) or models::DataError.
  std::shared_ptr<const models::Engine> Make(const std::string& table = "engine") const;
};

}  // namespace dpem::problems
