#include "dpem/problems/curve_engine_config.hpp"

#include "detail/required_file.hpp"
#include "dpem/models/data_error.hpp"
#include "dpem/models/engine_map.hpp"

namespace dpem::problems {

namespace {

// Breakpoints of a sampled polynomial p_me0(w): the quadratic is smooth, so 41 points over the
// speed range keep the piecewise-linear curve within a few Pa of it.
constexpr int kFrictionSamples = 41;

std::string Key(const std::string& table, const char* name) { return table + "." + name; }

// A curve over `speeds` from a list of one value (a constant) or one value per speed.
models::Curve CurveOver(const std::vector<double>& speeds, const std::vector<double>& values,
                        const std::string& key) {
  if (values.size() == 1) return models::Curve::Constant(values.front());
  if (values.size() != speeds.size()) {
    throw base::ConfigError("key '" + key + "' has " + std::to_string(values.size()) +
                            " values; expected 1 (a constant) or one per speed (" +
                            std::to_string(speeds.size()) + ")");
  }
  return models::Curve(speeds, values, key);
}

}  // namespace

void CurveEngineConfig::Declare(base::ParameterSet& s, const std::string& t) {
  s.Section(t,
            "Combustion engine: a Willans line p_me = e(w) p_mf - p_me0(w) with a full-load "
            "curve over speed (book sec. 3.2), or a measured fuel map.");
  s.Choice(Key(t, "model"), &model, {"willans", "map"}, "Engine model");
  s.NumberList(Key(t, "speeds"), &speeds, 0.0, 3000.0, 1, 1000, "rad/s",
               "Willans: breakpoints of the curves below, increasing");
  s.NumberList(Key(t, "willans_efficiency"), &efficiency, 0.01, 1.0, 1, 1000, "-",
               "Willans: efficiency e, one value or one per speed");
  s.NumberList(Key(t, "friction_pressure"), &friction_pressure, 0.0, 1e7, 1, 1000, "Pa",
               "Willans: friction mean effective pressure p_me0, one value or one per speed");
  s.Number(Key(t, "friction_pressure_per_speed"), &friction_pressure_per_speed, -1e6, 1e6,
           "Pa s/rad", "Willans: k1 in p_me0(w) = friction_pressure + k1 w + k2 w^2");
  s.Number(Key(t, "friction_pressure_per_speed_squared"), &friction_pressure_per_speed_squared,
           -1e4, 1e4, "Pa s^2/rad^2",
           "Willans: k2 in p_me0(w) = friction_pressure + k1 w + k2 w^2");
  s.NumberList(Key(t, "max_torque"), &max_torque, 1.0, 1e5, 1, 1000, "N m",
               "Willans: full-load torque, one value or one per speed");
  s.Number(Key(t, "displacement"), &willans.displacement, 1e-5, 0.1, "m^3", "Displacement V_d");
  s.Number(Key(t, "idle_speed"), &willans.idle_speed, 1.0, 1000.0, "rad/s",
           "Idle speed: the lowest running speed");
  s.Number(Key(t, "max_speed"), &willans.max_speed, 1.0, 3000.0, "rad/s", "Highest speed");
  s.Number(Key(t, "lower_heating_value"), &willans.lower_heating_value, 1e6, 2e8, "J/kg",
           "Lower heating value of the fuel");
  s.Number(Key(t, "fuel_density"), &willans.fuel_density, 1.0, 2000.0, "kg/m^3", "Fuel density");
  s.Number(Key(t, "inertia"), &willans.inertia, 0.0, 100.0, "kg m^2", "Engine inertia");
  s.Number(Key(t, "start_fuel"), &willans.start_fuel, 0.0, 1.0, "kg",
           "Fuel equivalent of one engine start (used where starts are modelled)");
  s.Path(Key(t, "fuel_map"), &fuel_map, "Map model: fuel-rate map CSV (long format)");
  s.Path(Key(t, "max_torque_curve"), &max_torque_curve,
         "Map model: full-load (and closed-throttle) torque CSV");
  s.Number(Key(t, "map_drag_torque"), &map_drag_torque, -1e4, 0.0, "N m",
           "Map model: motoring torque when the torque CSV has no closed-throttle column");
  // The power-split HEV's former spelling of the full-load curve (EngineCurvesConfig): its own
  // breakpoints beside a constant efficiency and friction pressure, which are the speeds and
  // max_torque of this one. An empty list meant "max_torque at every speed": nothing to set.
  s.NumberListAlias(Key(t, "full_load_speeds"), [this](const std::vector<double>& v) {
    if (!v.empty()) speeds = v;
  });
  s.NumberListAlias(Key(t, "full_load_torques"), [this](const std::vector<double>& v) {
    if (!v.empty()) max_torque = v;
  });
}

std::shared_ptr<const models::Engine> CurveEngineConfig::Make(const std::string& t) const {
  if (model == "map") {
    return std::make_shared<models::MapEngine>(
        models::LoadMapEngine(detail::RequiredFile(fuel_map, Key(t, "fuel_map")),
                              detail::RequiredFile(max_torque_curve, Key(t, "max_torque_curve")),
                              willans, map_drag_torque));
  }
  for (std::size_t i = 1; i < speeds.size(); ++i) {
    if (!(speeds[i] > speeds[i - 1])) {
      throw base::ConfigError("key '" + Key(t, "speeds") + "' must be strictly increasing (value " +
                              std::to_string(i + 1) + ")");
    }
  }
  models::WillansEngineParams p = willans;
  p.efficiency = CurveOver(speeds, efficiency, Key(t, "willans_efficiency"));
  p.max_torque = CurveOver(speeds, max_torque, Key(t, "max_torque"));
  p.drag_torque = models::Curve();
  const double k1 = friction_pressure_per_speed, k2 = friction_pressure_per_speed_squared;
  if (k1 == 0.0 && k2 == 0.0) {
    p.friction_pressure = CurveOver(speeds, friction_pressure, Key(t, "friction_pressure"));
  } else {
    if (friction_pressure.size() != 1) {
      throw base::ConfigError("key '" + Key(t, "friction_pressure") +
                              "' must be one value with the polynomial terms " +
                              Key(t, "friction_pressure_per_speed") + "(_squared)");
    }
    // Sampled from standstill to the top speed, so that p_me0 holds its polynomial wherever the
    // engine can run.
    std::vector<double> w(kFrictionSamples), pme0(kFrictionSamples);
    const double lo = 0.0, hi = p.max_speed;
    for (int i = 0; i < kFrictionSamples; ++i) {
      w[i] = lo + (hi - lo) * i / (kFrictionSamples - 1);
      pme0[i] = friction_pressure.front() + k1 * w[i] + k2 * w[i] * w[i];
      if (pme0[i] < 0.0) {
        throw base::ConfigError("key '" + Key(t, "friction_pressure") +
                                "': p_me0(w) = friction_pressure + k1 w + k2 w^2 is negative at " +
                                std::to_string(w[i]) + " rad/s");
      }
    }
    p.friction_pressure = models::Curve(w, pme0, Key(t, "friction_pressure"));
  }
  return std::make_shared<models::WillansEngine>(p);
}

}  // namespace dpem::problems
