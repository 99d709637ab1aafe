#include "dpem/problems/component_config.hpp"

#include "detail/required_file.hpp"
#include "dpem/models/battery_data.hpp"
#include "dpem/models/electric_machine_data.hpp"
#include "dpem/models/engine_map.hpp"
#include "dpem/models/table_file.hpp"

namespace dpem::problems {

namespace {

constexpr double kBig = 1e12;

std::string Key(const std::string& table, const char* name) { return table + "." + name; }

}  // namespace

void VehicleConfig::Declare(base::ParameterSet& s, const std::string& t) {
  s.Section(t, "The vehicle body and its road load (Guzzella & Sciarretta ch. 2).");
  s.Number(Key(t, "mass"), &params.mass, 1.0, 1e6, "kg", "Vehicle test mass");
  s.Number(Key(t, "wheel_inertia"), &params.wheel_inertia, 0.0, 1e4, "kg m^2",
           "Moment of inertia of all wheels together");
  s.Number(Key(t, "rotating_mass"), &params.rotating_mass, 0.0, 1e5, "kg",
           "Further rotating parts as an equivalent mass");
  s.Number(Key(t, "drag_coefficient"), &params.drag_coefficient, 0.0, 5.0, "-",
           "Aerodynamic drag coefficient c_d");
  s.Number(Key(t, "frontal_area"), &params.frontal_area, 0.0, 50.0, "m^2", "Frontal area A_f");
  s.Number(Key(t, "rolling_resistance"), &params.rolling_resistance, 0.0, 0.99, "-",
           "Rolling resistance coefficient c_r");
  s.Number(Key(t, "air_density"), &params.air_density, 0.0, 10.0, "kg/m^3", "Air density");
  s.Number(Key(t, "wheel_radius"), &params.wheel_radius, 0.05, 5.0, "m", "Dynamic wheel radius");
  s.Check(t, [this] { params.Validate(); });
}

void GearboxConfig::Declare(base::ParameterSet& s, const std::string& t) {
  s.Section(t, "Fixed-ratio gearbox: w_in = gamma w_out; T_in = T_out / (gamma eta) driving.");
  s.NumberList(Key(t, "ratios"), &params.ratios, 0.01, 100.0, 1, 20, "-",
               "Ratios of gears 1..n, decreasing (overall ratios when final_drive = 1)");
  s.Number(Key(t, "final_drive"), &params.final_drive, 0.01, 100.0, "-", "Final drive ratio");
  s.Number(Key(t, "efficiency"), &params.efficiency, 0.01, 1.0, "-", "Efficiency, both directions");
  s.Choice(Key(t, "gear_choice"), &choice, {"schedule", "cycle", "dp"},
           "Gear per stage: the shift schedule, the cycle's gear column, or chosen by DP");
  s.Number(Key(t, "shift_low_speed"), &shift_low_speed, 1.0, 2000.0, "rad/s",
           "Schedule: shift down when the engine speed would fall below this");
  s.Number(Key(t, "shift_high_speed"), &shift_high_speed, 1.0, 2000.0, "rad/s",
           "Schedule: shift up when the engine speed would exceed this");
  s.Check(t, [this] { params.Validate(); });
}

void EngineConfig::Declare(base::ParameterSet& s, const std::string& t) {
  s.Section(t,
            "Combustion engine: a Willans line p_me = e p_mf - p_me0 (book ch. 3) or a "
            "measured fuel map.");
  s.Choice(Key(t, "model"), &model, {"willans", "map"}, "Engine model");
  s.Number(Key(t, "willans_efficiency"), &efficiency, 0.01, 1.0, "-", "Willans efficiency e");
  s.Number(Key(t, "friction_pressure"), &friction_pressure, 0.0, 1e7, "Pa",
           "Friction mean effective pressure p_me0");
  s.Number(Key(t, "displacement"), &willans.displacement, 1e-5, 0.1, "m^3", "Displacement V_d");
  s.Number(Key(t, "max_torque"), &max_torque, 1.0, 1e5, "N m", "Full-load torque (Willans)");
  s.Number(Key(t, "idle_speed"), &willans.idle_speed, 1.0, 1000.0, "rad/s",
           "Idle speed: the lowest running speed (the clutch slips below it)");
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
}

std::shared_ptr<const models::Engine> EngineConfig::Make() const {
  if (model == "map") {
    return std::make_shared<models::MapEngine>(
        models::LoadMapEngine(detail::RequiredFile(fuel_map, "engine.fuel_map"),
                              detail::RequiredFile(max_torque_curve, "engine.max_torque_curve"),
                              willans, map_drag_torque));
  }
  models::WillansEngineParams p = willans;
  p.efficiency = models::Curve::Constant(efficiency);
  p.friction_pressure = models::Curve::Constant(friction_pressure);
  p.max_torque = models::Curve::Constant(max_torque);
  return std::make_shared<models::WillansEngine>(p);
}

void MachineConfig::Declare(base::ParameterSet& s, const std::string& t, const std::string& what) {
  table_ = t;
  s.Section(t, what +
                   ": constant efficiency, an efficiency map or a loss polynomial, limits in "
                   "both quadrants.");
  s.Choice(Key(t, "model"), &model, {"constant", "map", "polynomial"}, "Loss model");
  s.Number(Key(t, "efficiency"), &efficiency, 0.01, 1.0, "-",
           "Constant efficiency: P_el = P_mech / eta motoring, P_mech eta generating");
  s.Number(Key(t, "max_torque"), &max_torque, 0.0, 1e5, "N m",
           "Torque limit (constant and polynomial models)");
  s.Number(Key(t, "max_power"), &max_power, 0.0, 1e8, "W", "Power limit (every model)");
  s.Number(Key(t, "max_speed"), &max_speed, 1.0, kBig, "rad/s",
           "Speed limit (constant and polynomial models)");
  s.Number(Key(t, "inertia"), &inertia, 0.0, 100.0, "kg m^2", "Rotor inertia");
  s.Path(Key(t, "efficiency_map"), &efficiency_map, "Map model: efficiency map CSV (long format)");
  s.Path(Key(t, "torque_curve"), &torque_curve, "Map model: max-torque CSV");
  s.Flag(Key(t, "map_drop_placeholders"), &map_drop_placeholders,
         "Map model: ignore the map's 0 rad/s row and 0 N m column (placeholder values)");
  s.Number(Key(t, "loss_constant"), &loss_constant, 0.0, 1e6, "W",
           "Polynomial model: constant loss k00");
  s.Number(Key(t, "loss_per_speed"), &loss_per_speed, 0.0, 1e6, "W s/rad",
           "Polynomial model: k10, loss per |w| (iron losses)");
  s.Number(Key(t, "loss_per_speed_squared"), &loss_per_speed_squared, 0.0, 1e6, "W s^2/rad^2",
           "Polynomial model: k20, loss per w^2 (windage, eddy currents)");
  s.Number(Key(t, "loss_per_torque_squared"), &loss_per_torque_squared, 0.0, 1e6, "W/(N m)^2",
           "Polynomial model: k02, loss per T^2 (copper losses)");
  s.Number(Key(t, "loss_per_speed_torque"), &loss_per_speed_torque, 0.0, 1e6, "W s/(rad N m)",
           "Polynomial model: k11, loss per |w T| (a share of the power, e.g. the inverter)");
}

models::ElectricMachine MachineConfig::Make() const {
  if (model == "map") {
    models::EfficiencyMapFileOptions o;
    o.max_power = max_power;
    o.drop_zero_speed_row = o.drop_zero_torque_column = map_drop_placeholders;
    return models::LoadEfficiencyMapMachine(
        detail::RequiredFile(efficiency_map, table_ + ".efficiency_map"),
        detail::RequiredFile(torque_curve, table_ + ".torque_curve"), o);
  }
  models::ElectricMachineLimits limits;
  limits.max_torque = models::Curve::Constant(max_torque);
  limits.max_power = max_power;
  limits.max_speed = max_speed >= kBig ? models::kInfinity : max_speed;
  if (model == "polynomial") {
    models::MachineLossPolynomial losses;
    losses.coefficients[0][0] = loss_constant;
    losses.coefficients[1][0] = loss_per_speed;
    losses.coefficients[2][0] = loss_per_speed_squared;
    losses.coefficients[0][2] = loss_per_torque_squared;
    losses.coefficients[1][1] = loss_per_speed_torque;
    return models::ElectricMachine::LossPolynomial(losses, limits);
  }
  return models::ElectricMachine::ConstantEfficiency(efficiency, limits);
}

void BatteryConfig::Declare(base::ParameterSet& s, const std::string& t) {
  s.Section(t, "Battery: internal-resistance model P_b = U_oc I - R I^2 (book ch. 4).");
  s.Choice(Key(t, "model"), &model, {"constant", "table"},
           "Constant U_oc and R, or tables over SOC from a CSV (per module)");
  s.Number(Key(t, "open_circuit_voltage"), &open_circuit_voltage, 1.0, 1e4, "V",
           "Open-circuit voltage (constant model)");
  s.Number(Key(t, "discharge_resistance"), &discharge_resistance, 0.0, 100.0, "ohm",
           "Internal resistance when discharging (constant model)");
  s.Number(Key(t, "charge_resistance"), &charge_resistance, 0.0, 100.0, "ohm",
           "Internal resistance when charging (constant model)");
  s.Number(Key(t, "capacity_ah"), &capacity_ah, 0.01, 1e5, "A h", "Capacity of a string");
  s.Number(Key(t, "max_discharge_current"), &max_discharge_current, 0.0, 1e6, "A",
           "Discharge current limit of the pack");
  s.Number(Key(t, "max_charge_current"), &max_charge_current, 0.0, 1e6, "A",
           "Charge current limit of the pack");
  s.Number(Key(t, "coulombic_efficiency"), &coulombic_efficiency, 0.5, 1.0, "-",
           "Coulombic efficiency applied to charging currents");
  s.Path(Key(t, "table"), &table,
         "Table model: CSV with soc, ocv_V, r_discharge_ohm, r_charge_ohm");
  s.Integer(Key(t, "modules_in_series"), &modules_in_series, 1, 10000,
            "Table model: modules per string");
  s.Integer(Key(t, "strings_in_parallel"), &strings_in_parallel, 1, 1000, "Table model: strings");
}

models::Battery BatteryConfig::Make() const {
  models::BatteryParameters p;
  if (model == "table") {
    const models::BatteryParameters module =
        models::LoadBatteryTable(detail::RequiredFile(table, "battery.table"),
                                 models::AmpereHours(capacity_ah), coulombic_efficiency);
    p = models::SeriesParallelPack(module, modules_in_series, strings_in_parallel);
  } else {
    p.open_circuit_voltage = models::Curve::Constant(open_circuit_voltage);
    p.discharge_resistance = models::Curve::Constant(discharge_resistance);
    p.charge_resistance = models::Curve::Constant(charge_resistance);
    p.capacity = models::AmpereHours(capacity_ah);
    p.coulombic_efficiency = coulombic_efficiency;
  }
  p.max_discharge_current = max_discharge_current;
  p.max_charge_current = max_charge_current;
  return models::Battery(p);
}

void SocConfig::Declare(base::ParameterSet& s, const std::string& t) {
  s.Section(t, "State of charge: the grid's window, the start and the final box.");
  s.Number(Key(t, "initial"), &initial, 0.0, 1.0, "-", "SOC at the start of the cycle");
  s.Number(Key(t, "min"), &min, 0.0, 1.0, "-", "Lowest allowed SOC (the grid's lower end)");
  s.Number(Key(t, "max"), &max, 0.0, 1.0, "-", "Highest allowed SOC (the grid's upper end)");
  s.Number(Key(t, "final_min"), &final_min, 0.0, 1.0, "-", "Final SOC box, lower end");
  s.Number(Key(t, "final_max"), &final_max, 0.0, 1.0, "-", "Final SOC box, upper end");
}

void SocConfig::Check() const {
  if (!(min < max)) throw base::ConfigError("soc.min must be below soc.max");
  if (initial < min || initial > max) {
    throw base::ConfigError("soc.initial must lie in [soc.min, soc.max] = [" + std::to_string(min) +
                            ", " + std::to_string(max) + "]");
  }
  if (final_min > final_max) throw base::ConfigError("soc.final_min must not exceed soc.final_max");
  if (final_max < min || final_min > max) {
    throw base::ConfigError(
        "the final SOC box [soc.final_min, soc.final_max] must overlap [soc.min, soc.max]");
  }
}

}  // namespace dpem::problems
