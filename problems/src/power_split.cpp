#include "dpem/problems/power_split.hpp"

#include <algorithm>
#include <cmath>

#include "detail/cycle_stages.hpp"
#include "detail/power_split_model.hpp"
#include "detail/soc_box.hpp"
#include "detail/soc_pairs.hpp"
#include "dpem/models/constants.hpp"

namespace dpem::problems {

namespace {

using models::Rpm;

// The Prius (JPN 1998) 1.5 L Atkinson engine's full-load curve, ADVISOR FC_PRIUS_JPN
// (../shared/data/components/engine_prius_jpn_43kW_max_torque.csv): 77.3 N m at 1000 rpm to
// 102.0 N m at 4000 rpm, 42.7 kW.
const std::vector<double> kFullLoadRpm = {1000, 1250, 1500, 1750, 2000, 2250,
                                          2500, 2750, 3000, 3250, 3500, 4000};
const std::vector<double> kFullLoadTorque = {77.292, 82.038,  84.75,   86.784,  89.3604, 91.1232,
                                             92.886, 94.6488, 96.4116, 98.1744, 99.9372, 101.971};

}  // namespace

PowerSplitParams::PowerSplitParams() {
  // Vehicle: prius_jpn_1998_params.csv (ADVISOR VEH_PRIUS_JPN, WH_PRIUS_JPN); the file gives no
  // wheel inertia, so the mid-size car's 0.6 kg m^2 (../shared/data/vehicles/README.md) stays.
  models::VehicleParams& v = vehicle.params;
  v.mass = 1368.0;
  v.drag_coefficient = 0.30;
  v.frontal_area = 1.746;
  v.rolling_resistance = 0.009;
  v.air_density = 1.2;
  v.wheel_radius = 0.287;
  v.wheel_inertia = 0.6;
  v.rotating_mass = 0.0;

  // Engine: a Willans line fitted (least squares on p_me against p_mf, all 123 points within full
  // load of ADVISOR's FC_PRIUS_JPN map) with e constant and p_me0 quadratic in speed:
  // e = 0.44462, p_me0(w) = 221249 - 727.59 w + 1.52918 w^2 Pa (w in rad/s; 1.54 bar at
  // 1200 rpm, 1.36 bar at 2500 rpm, 1.85 bar at 4000 rpm). The fit reproduces the map's fuel rate
  // within 0.5 % RMS and 2 % at worst (its best point, 219 g/kWh at 2750 rpm / 93 N m, comes out at
  // 224 g/kWh). Speed range 1200-4000 rpm, inertia 0.18 kg m^2, gasoline 42.6 MJ/kg and
  // 749 kg/m^3, crank torque 40 N m (prius_jpn_1998_params.csv, FC_PRIUS_JPN).
  engine.model = "willans";
  engine.willans.displacement = 1.497e-3;
  engine.willans.idle_speed = Rpm(1200.0);
  engine.willans.max_speed = Rpm(4000.0);
  engine.willans.lower_heating_value = 42.6e6;
  engine.willans.fuel_density = 749.0;
  engine.willans.inertia = 0.18;
  engine.efficiency = {0.44462};
  engine.friction_pressure = {221249.0};
  engine.friction_pressure_per_speed = -727.59;
  engine.friction_pressure_per_speed_squared = 1.52918;
  engine.speeds.clear();
  for (double rpm : kFullLoadRpm) engine.speeds.push_back(Rpm(rpm));
  engine.max_torque = kFullLoadTorque;
  engine.fuel_map = "data:components/engine_prius_jpn_43kW_fuel_map.csv";
  engine.max_torque_curve = "data:components/engine_prius_jpn_43kW_max_torque.csv";
  engine.map_drag_torque = -40.0;

  // MG1 and MG2: the Prius limits (prius_jpn_1998_params.csv: MG1 15 kW, 55 N m, +-5500 rpm;
  // MG2 30 kW, 305 N m, 6000 rpm) with loss polynomials P_loss = k10 |w| + k20 w^2 + k02 T^2 +
  // k11 |w T| fitted (least squares on the loss the map's efficiency implies, inverter included,
  // at every map point within the torque limits, w != 0, T != 0) to ADVISOR's GC_PRIUS_JPN and
  // MC_PRIUS_JPN maps; every coefficient came out positive. RMS efficiency error 0.05 (MG1) and
  // 0.044 (MG2), worst at low speed and full torque where the maps drop to 50 %.
  generator.model = "polynomial";
  generator.max_torque = 55.0;
  generator.max_power = 15e3;
  generator.max_speed = Rpm(5500.0);
  generator.inertia = 0.0226;
  generator.efficiency = 0.85;
  generator.loss_per_speed = 0.67428;
  generator.loss_per_speed_squared = 5.5954e-4;
  generator.loss_per_torque_squared = 0.68878;
  generator.loss_per_speed_torque = 0.074436;
  generator.efficiency_map = "data:components/generator_prius_jpn_mg1_15kW_eff_map.csv";
  generator.torque_curve = "data:components/generator_prius_jpn_mg1_15kW_max_torque.csv";
  motor.model = "polynomial";
  motor.max_torque = 305.0;
  motor.max_power = 30e3;
  motor.max_speed = Rpm(6000.0);
  motor.inertia = 0.0226;
  motor.efficiency = 0.85;
  motor.loss_per_speed = 0.50994;
  motor.loss_per_speed_squared = 8.3299e-4;
  motor.loss_per_torque_squared = 0.10635;
  motor.loss_per_speed_torque = 0.069256;
  motor.efficiency_map = "data:components/motor_prius_jpn_mg2_30kW_eff_map.csv";
  motor.torque_curve = "data:components/motor_prius_jpn_mg2_30kW_max_torque.csv";
  motor.map_drop_placeholders = true;  // the MG2 map's 0 rpm row and 0 N m column

  // Battery: 40 NiMH modules (ESS_NIMH6) in series, 6.0 Ah, coulombic efficiency 0.905; as a
  // constant-OCV model the pack table (battery_prius_jpn_pack40_ocv_r.csv) at SOC 0.6, the
  // controller's target: U_oc 309.176 V, R 1.076 ohm discharging, 0.792 ohm charging. The data
  // give no current limit: 100 A (about 16 C, some 20 kW) is this project's estimate.
  battery.model = "constant";
  battery.open_circuit_voltage = 309.176;
  battery.discharge_resistance = 1.076;
  battery.charge_resistance = 0.792;
  battery.capacity_ah = 6.0;
  battery.coulombic_efficiency = 0.905;
  battery.max_discharge_current = 100.0;
  battery.max_charge_current = 100.0;
  battery.table = "data:components/battery_prius_jpn_pack40_ocv_r.csv";
  battery.modules_in_series = 1;

  // SOC: ADVISOR's Prius controller window 0.45-0.75 with target 0.6; charge sustaining.
  soc.initial = 0.6;
  soc.min = 0.45;
  soc.max = 0.75;
  soc.final_min = 0.6;
  soc.final_max = 0.75;
}

PowerSplitParams PriusJpn1998Params(const models::ParameterTable& t) {
  PowerSplitParams p;
  auto speed = [&](const std::string& name) {
    const double v = t.Value(name);
    return t.Unit(name) == "rpm" ? Rpm(v) : v;
  };
  p.transmission.sun_teeth = t.Value("planetary_sun_teeth_Ns");
  p.transmission.ring_teeth = t.Value("planetary_ring_teeth_Nr");
  p.transmission.final_drive = t.Value("final_drive_ratio");
  p.transmission.ring_inertia = t.Value("MG2_inertia");
  models::VehicleParams& v = p.vehicle.params;
  v.wheel_radius = t.Value("wheel_radius");
  v.rolling_resistance = t.Value("rolling_resistance_coef");
  v.drag_coefficient = t.Value("drag_coef");
  v.frontal_area = t.Value("frontal_area");
  v.mass = t.Value("test_mass_used_in_saved_vehicle");
  v.air_density = t.Value("air_density");
  p.engine.willans.max_speed = speed("engine_max_speed");
  p.engine.willans.idle_speed = speed("engine_idle_or_min_fuel_speed");
  p.engine.willans.inertia = t.Value("engine_inertia");
  p.engine.map_drag_torque = -t.Value("engine_crank_torque");
  p.generator.inertia = t.Value("MG1_inertia");
  p.motor.inertia = t.Value("MG2_inertia");
  p.battery.capacity_ah = t.Value("battery_capacity");
  p.battery.coulombic_efficiency = t.Value("battery_coulombic_eff");
  p.auxiliary_power = t.Value("electrical_accessory_load");
  return p;
}

base::ParameterSet PowerSplitProblem::Parameters() {
  PowerSplitParams& p = params_;
  base::ParameterSet s;
  p.vehicle.Declare(s, "vehicle");
  s.Section("transmission",
            "Planetary gear (engine on the carrier, MG1 on the sun, MG2 and the final drive on the "
            "ring)\nand final drive. Willis: w_s z_s + w_r z_r = w_c (z_s + z_r).");
  s.Number("transmission.sun_teeth", &p.transmission.sun_teeth, 1.0, 1000.0, "-",
           "Sun gear teeth z_s");
  s.Number("transmission.ring_teeth", &p.transmission.ring_teeth, 1.0, 1000.0, "-",
           "Ring gear teeth z_r (more than the sun's)");
  s.Number("transmission.final_drive", &p.transmission.final_drive, 0.01, 100.0, "-",
           "Final drive ratio: ring speed / wheel speed");
  s.Number("transmission.final_drive_efficiency", &p.transmission.final_drive_efficiency, 0.01, 1.0,
           "-", "Final drive efficiency, both directions");
  s.Number("transmission.ring_inertia", &p.transmission.ring_inertia, 0.0, 100.0, "kg m^2",
           "Inertia of the ring shaft with MG2's rotor");
  s.Section(
      "engine",
      "Default: Willans fit of the Prius 1.5 L map, p_me0 quadratic in speed. model = \"map\" "
      "reads the\nmeasured map and full-load curve named below (engine off: speed 0).");
  p.engine.Declare(s, "engine");
  p.generator.Declare(s, "generator", "MG1 on the sun gear");
  p.motor.Declare(s, "motor", "MG2 on the ring gear");
  p.battery.Declare(s, "battery");
  p.soc.Declare(s, "soc");
  s.Section(
      "control",
      "The DP's inputs and grids: engine speed {0} u [idle, max] and torque [0, torque_max];\n"
      "Nu = speed_points x torque_points combinations (input_points on the command line sets "
      "both).");
  s.Integer("control.speed_points", &p.speed_points, 3, 10000,
            "Engine speed grid points: 0 (engine off) and speed_points - 1 from idle to max speed");
  s.Integer("control.torque_points", &p.torque_points, 2, 10000,
            "Engine torque grid points from 0 (off or fuel cut-off) to torque_max");
  s.Number("control.torque_max", &p.torque_max, 0.0, 1e5, "N m",
           "Top of the torque grid; 0 takes the engine's full-load maximum");
  s.Integer("control.state_points", &p.state_points, 2, 100000000, "Default SOC grid points");
  s.Flag("control.engine_state", &p.engine_state,
         "Add the engine-turning state, so that starts cost start_fuel (a 2-state problem)");
  s.Number("control.start_fuel", &p.start_fuel, 0.0, 0.1, "kg",
           "Fuel equivalent of one engine start, with engine_state");
  s.Number("control.auxiliary_power", &p.auxiliary_power, 0.0, 1e5, "W",
           "Electric accessory load on the battery");
  s.Number("control.step", &p.step, 0.01, 100.0, "s", "Time step; the cycle is resampled to it");
  s.Section("accounting", "How the summary converts a SOC difference into fuel.");
  s.Number("accounting.soc_correction_efficiency", &p.soc_correction_efficiency, 0.01, 1.0, "-",
           "Efficiency from fuel to stored electric energy");
  return s;
}

dp::Problem PowerSplitProblem::Build(const models::Cycle& input_cycle,
                                     const GridSettings& grids) const {
  const PowerSplitParams& p = params_;
  p.soc.Check();
  if (!(p.transmission.ring_teeth > p.transmission.sun_teeth)) {
    throw base::ConfigError("transmission.ring_teeth must exceed transmission.sun_teeth");
  }
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  const models::Vehicle vehicle(p.vehicle.params);
  const models::WheelDemand demand = vehicle.Demand(cycle);
  detail::StageDemand stages = detail::DemandStages(demand);

  auto model = std::make_shared<detail::PowerSplitModel>(p, stages);
  const models::Engine& engine = model->engine();
  const int state_points = grids.state_points > 0 ? grids.state_points : p.state_points;
  const int speed_points =
      grids.input_points > 0 ? std::max(3, grids.input_points) : p.speed_points;
  const int torque_points = grids.input_points > 0 ? grids.input_points : p.torque_points;
  const double torque_max =
      p.torque_max > 0.0
          ? p.torque_max
          : engine
                .MaxTorque(models::Array::LinSpaced(200, engine.properties().idle_speed,
                                                    engine.properties().max_speed))
                .maxCoeff();

  // Engine off is the explicit speed 0; the running speeds span idle..max.
  std::vector<double> speeds = {0.0};
  const double lo = engine.properties().idle_speed, hi = engine.properties().max_speed;
  for (int i = 0; i < speed_points - 1; ++i) {
    speeds.push_back(speed_points == 2 ? lo : lo + (hi - lo) * i / (speed_points - 2));
  }

  dp::Problem problem;
  problem.model = model;
  std::vector<dp::Axis> axes = {dp::Axis::Uniform(p.soc.min, p.soc.max, state_points)};
  std::vector<std::string> names = {"soc"};
  if (p.engine_state) {
    axes.push_back(dp::Axis::Discrete({0.0, 1.0}));  // its next value is the input's flag
    names.push_back("engine_was_on");
  }
  problem.grid = dp::StateGrid(axes, names);
  problem.inputs = dp::InputGrid(
      {dp::Input::Continuous("engine_speed", dp::Axis::Points(speeds)),
       dp::Input::Continuous("engine_torque", dp::Axis::Uniform(0.0, torque_max, torque_points))});
  problem.num_stages = cycle.num_stages();
  problem.h = p.step;
  problem.exogenous = detail::ExogenousColumns(stages);
  problem.exogenous_names = detail::ExogenousNames();
  detail::SetSocBoxAndStart(p.soc, static_cast<int>(axes.size()), &problem);
  return problem;
}

EnergyAccounting PowerSplitProblem::Accounting() const {
  return detail::SocAccounting(params_.engine.willans, params_.battery, params_.soc,
                               params_.soc_correction_efficiency);
}

dp::Options PowerSplitProblem::DefaultOptions() const {
  dp::Options o;
  // The charge-sustaining SOC box: the boundary line on one state (it keeps the box on coarse
  // grids, where the plain method loses the feasible set); with the engine state (two states, no
  // line) the plain method, whose forward run is the more robust there.
  o.boundary = params_.engine_state ? dp::Boundary::kNone : dp::Boundary::kLine;
  // Interpolating the stored policy between the off speed 0 and the idle speed would ask for
  // speeds the engine cannot run at: re-optimize each forward stage instead.
  o.forward = dp::ForwardMode::kReoptimize;
  return o;
}

}  // namespace dpem::problems
