#include "dpem/problems/series_hev.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "detail/cycle_stages.hpp"
#include "detail/series_hev_model.hpp"
#include "detail/soc_box.hpp"
#include "detail/soc_pairs.hpp"
#include "dpem/problems/traits.hpp"

namespace dpem::problems {

namespace {

constexpr double kRpm = 3.14159265358979323846 / 30.0;

// The shared pieces of Build, GensetLine and TractionDiagnosis.
std::shared_ptr<const models::Engine> MakeEngine(const SeriesHevParams& p) {
  return p.engine.Make("engine");
}

models::OperatingLine MakeLine(const SeriesHevParams& p, const models::Engine& engine) {
  models::OperatingLineOptions o;
  o.num_powers = p.line_points;
  return models::OptimalOperatingLine(engine, o);
}

}  // namespace

// A 12 m (40 ft) low-floor city bus at 15 t: an empty mass of 12-13 t, typical of the class,
// plus about 30 passengers (an assumption; the issue names ~15 t). c_d A_f = 0.7 x 7 m^2 (2.55 m
// wide, ~2.9 m high, c_d 0.6-0.8 for buses), c_r 0.008 (low-rolling-resistance tyres on asphalt),
// r_w 0.48 m (305/70 R 22.5 tyres), six wheels of about 15 kg m^2 each (all values typical, not of
// one bus).
VehicleConfig CityBusVehicle() {
  VehicleConfig v;
  v.params.mass = 15000.0;
  v.params.wheel_inertia = 90.0;
  v.params.rotating_mass = 0.0;
  v.params.drag_coefficient = 0.7;
  v.params.frontal_area = 7.0;
  v.params.rolling_resistance = 0.008;
  v.params.air_density = 1.18;
  v.params.wheel_radius = 0.48;
  return v;
}

// The genset engine of the Orion VII HybriDrive bus: a Cummins ISB 5.9 L rated 260 hp (194 kW)
// (DieselNet news, 3 March and 13 October 2005), whose ratings peak at 660 lb ft = 895 N m
// (Cummins ISB 2002 ratings, 185-275 hp, 420-660 lb ft; Bulk Transporter 2002). Rated power at
// 2500 rpm and peak torque from 1600 to 1800 rpm are the usual ISB figures; the full-load shape
// between them, idle 700 rpm and governor 2600 rpm are a typical turbodiesel curve through those
// points (an assumption). Willans line (book sec. 3.2): e falls from 0.465 to 0.43 and p_me0 =
// 0.9 bar + 1.6e-7 bar n^2 (n in rpm) rises from 1.0 to 2.0 bar over the speed range - values
// chosen so that the best point is about 195 g/kWh near full load at 900-1200 rpm, as measured
// on engines of this class. Diesel: LHV 43.1 MJ/kg, 832 kg/m^3 (JEC Well-to-Wheels, EN 590).
CurveEngineConfig CityBusEngine() {
  CurveEngineConfig e;
  e.model = "willans";
  const std::vector<double> rpm = {700, 1000, 1300, 1600, 1800, 2000, 2200, 2500, 2600};
  e.speeds.clear();
  e.efficiency.clear();
  e.friction_pressure.clear();
  for (double n : rpm) {
    e.speeds.push_back(n * kRpm);
    e.efficiency.push_back(0.465 - 0.035 * (n - 700.0) / 1900.0);
    e.friction_pressure.push_back((0.9 + 1.6e-7 * n * n) * 1e5);
  }
  e.max_torque = {480, 700, 850, 895, 895, 860, 820, 741, 600};
  e.willans.displacement = 5.9e-3;
  e.willans.idle_speed = 700.0 * kRpm;
  e.willans.max_speed = 2600.0 * kRpm;
  e.willans.lower_heating_value = 43.1e6;
  e.willans.fuel_density = 832.0;
  e.willans.inertia = 1.5;  // engine and generator rotor (estimate; unused: quasistatic genset)
  e.willans.start_fuel = 0.0;
  return e;
}

// The Orion VII's 120 kW traction generator (DieselNet 2005) with its rectifier at a constant
// 0.92 (an assumption); torque and speed limits above what the engine can give.
MachineConfig CityBusGenerator() {
  MachineConfig g;
  g.model = "constant";
  g.efficiency = 0.92;
  g.max_torque = 1000.0;
  g.max_power = 120e3;
  g.max_speed = 2800.0 * kRpm;
  g.inertia = 0.0;
  return g;
}

// The Orion VII's traction motor: 3657 N m (2700 lb ft), 250 hp = 186 kW (DieselNet, 13 October
// 2005), an AC induction motor with a fixed reduction on the drive shaft to the rear axle
// (BAE Systems HybriDrive, Green Car Congress 4 October 2011). A quasistatic model needs the
// short-time peak power, which is not published: 320 kW (an assumption, 1.7 x the rating) lets
// the 15 t bus follow every cycle dpem ships - with 186 kW it could follow neither the WVU
// Manhattan and New York bus cycles (193 and 301 kW at the wheels at 15 t) nor the NEDC's
// 120 km/h (286 kW). Inverter and motor at a constant 0.9; 4500 rpm (an assumption: 120 km/h at
// the 6.2 reduction is 4100 rpm); rotor inertia 1 kg m^2 (an estimate).
MachineConfig CityBusMotor() {
  MachineConfig m;
  m.model = "constant";
  m.efficiency = 0.9;
  m.max_torque = 3657.0;
  m.max_power = 320e3;
  m.max_speed = 4500.0 * kRpm;
  m.inertia = 1.0;
  return m;
}

// A lithium-iron-phosphate pack as in the Li-ion HybriDrive (A123 Systems, from 2008; Green Car
// Congress 2007): 180 cells of 3.3 V / 20 Ah (A123 AMP20) in series, two strings: 594 V, 40 Ah,
// 23.8 kWh. 10C continuous and 22C burst per cell (the AMP20 data sheet): the pack's 600 A
// limit (15C) lies between. R = 0.18 ohm from about 2 mOhm per cell (an estimate for this power
// cell); coulombic efficiency 0.99 (typical of LFP). A flat LFP voltage curve: U_oc constant.
BatteryConfig CityBusBattery() {
  BatteryConfig b;
  b.model = "constant";
  b.open_circuit_voltage = 594.0;
  b.discharge_resistance = 0.18;
  b.charge_resistance = 0.18;
  b.capacity_ah = 40.0;
  b.max_discharge_current = 600.0;
  b.max_charge_current = 600.0;
  b.coulombic_efficiency = 0.99;
  return b;
}

// A charge-sustaining window of 20 % (4.8 kWh) around 60 %: wide enough for a bus cycle's
// braking energy, narrow enough for a fine grid (401 points: 12 Wh per point).
SocConfig CityBusSoc() {
  SocConfig s;
  s.initial = 0.6;
  s.min = 0.5;
  s.max = 0.7;
  s.final_min = 0.6;
  s.final_max = 0.7;
  return s;
}

base::ParameterSet SeriesHevProblem::Parameters() {
  SeriesHevParams& p = params_;
  base::ParameterSet s;
  detail::DeclareElectricDrive(s, p.vehicle, &p.reduction_ratio, &p.reduction_efficiency, p.motor);
  p.engine.Declare(s, "engine");
  p.generator.Declare(s, "generator", "Generator on the engine shaft (P_el < 0 generating)");
  p.battery.Declare(s, "battery");
  p.soc.Declare(s, "soc");
  s.Section("control", "The DP's inputs, states and grids.");
  s.Flag("control.regenerative_braking", &p.regenerative_braking,
         "Brake with the traction motor within its limits (else the friction brakes take all)");
  s.Integer("control.state_points", &p.state_points, 2, 100000000, "Default SOC grid points");
  s.Integer("control.input_points", &p.input_points, 2, 100000000,
            "Default genset power points, from 0 (off) to the genset's maximum power");
  s.Flag("control.engine_state", &p.engine_state,
         "Add the engine on/off state and an on/off input, so that starts cost start_fuel and "
         "the engine may idle instead (a 2-state problem)");
  s.Number("control.start_fuel", &p.start_fuel, 0.0, 0.1, "kg",
           "Fuel equivalent of one engine start, with engine_state");
  s.Number("control.auxiliary_power", &p.auxiliary_power, 0.0, 1e6, "W",
           "Electric auxiliary load on the DC bus (lights, air compressor, steering, cooling)");
  s.Integer("control.line_points", &p.line_points, 2, 100000,
            "Powers at which the engine's optimal operating line is computed");
  s.Number("control.step", &p.step, 0.01, 100.0, "s", "Time step; the cycle is resampled to it");
  s.Section("accounting", "How the summary converts a SOC difference into fuel.");
  s.Number("accounting.soc_correction_efficiency", &p.soc_correction_efficiency, 0.01, 1.0, "-",
           "Efficiency from fuel to stored electric energy");
  return s;
}

models::OperatingLine SeriesHevProblem::GensetLine() const {
  return MakeLine(params_, *MakeEngine(params_));
}

double SeriesHevProblem::GensetMaxPower() const {
  return std::min(GensetLine().max_power, params_.generator.max_power);
}

namespace {

// Electric power per fuel power along the line's points up to max_power: the best point.
std::pair<double, double> BestGensetPoint(const SeriesHevParams& p) {
  const auto engine = MakeEngine(p);
  const models::OperatingLine line = MakeLine(p, *engine);
  const double max_power = std::min(line.max_power, p.generator.max_power);
  const models::ElectricMachine generator = p.generator.Make();
  const std::vector<double>& powers = line.fuel_rate.x();
  const Eigen::Index n = static_cast<Eigen::Index>(powers.size());
  models::Array w(n), t(n), electric(n);
  models::Mask ok(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double power = powers[static_cast<std::size_t>(i)];
    w(i) = line.speed(power);
    t(i) = -power / w(i);
  }
  generator.Evaluate(w, t, electric, ok);
  double best_power = 0.0, best = 0.0;
  for (Eigen::Index i = 1; i < n; ++i) {
    const double power = powers[static_cast<std::size_t>(i)];
    if (!ok(i) || power > max_power) continue;
    const double efficiency =
        -electric(i) / (line.fuel_rate(power) * engine->properties().lower_heating_value);
    if (efficiency > best) {
      best = efficiency;
      best_power = power;
    }
  }
  return {best_power, best};
}

}  // namespace

double SeriesHevProblem::GensetBestPower() const { return BestGensetPoint(params_).first; }
double SeriesHevProblem::GensetBestEfficiency() const { return BestGensetPoint(params_).second; }

std::string SeriesHevProblem::TractionDiagnosis(const models::Cycle& input_cycle) const {
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, params_.step);
  const models::ElectricMachine motor = params_.motor.Make();
  const detail::SeriesTraction t = detail::MakeSeriesTraction(params_, cycle, motor);
  for (Eigen::Index k = 0; k < t.motor_feasible.size(); ++k) {
    if (t.motor_feasible(k)) continue;
    std::ostringstream s;
    s << "stage " << k << " (t = " << cycle.time()(k) << " s, " << t.vehicle_speed(k) * 3.6
      << " km/h, " << t.acceleration(k) << " m/s^2): the traction motor would need "
      << t.motor_torque(k) << " N m at " << t.motor_speed(k) << " rad/s ("
      << t.motor_torque(k) * t.motor_speed(k) / 1e3
      << " kW); its limits are motor.max_torque = " << params_.motor.max_torque
      << " N m, motor.max_power = " << params_.motor.max_power / 1e3
      << " kW, motor.max_speed = " << params_.motor.max_speed << " rad/s";
    return s.str();
  }
  return "";
}

dp::Problem SeriesHevProblem::Build(const models::Cycle& input_cycle,
                                    const GridSettings& grids) const {
  const SeriesHevParams& p = params_;
  p.soc.Check();
  const models::Cycle cycle = detail::CycleAtStep(input_cycle, p.step);
  const auto engine = MakeEngine(p);
  models::OperatingLine line = MakeLine(p, *engine);
  const double max_power = std::min(line.max_power, p.generator.max_power);
  if (!(max_power > 0.0)) throw base::ConfigError("generator.max_power must be positive");
  const models::ElectricMachine motor = p.motor.Make();
  detail::SeriesTraction traction = detail::MakeSeriesTraction(p, cycle, motor);

  dp::ExogenousTable w = detail::TractionExogenous(traction, p.auxiliary_power);
  auto model =
      std::make_shared<detail::SeriesHevModel>(p, std::move(traction), engine, line, max_power);

  const int state_points = grids.state_points > 0 ? grids.state_points : p.state_points;
  const int input_points = grids.input_points > 0 ? grids.input_points : p.input_points;
  dp::Problem problem;
  problem.model = model;
  std::vector<dp::Axis> axes = {dp::Axis::Uniform(p.soc.min, p.soc.max, state_points)};
  std::vector<std::string> names = {"soc"};
  std::vector<dp::Input> inputs = {
      dp::Input::Continuous("genset_power", dp::Axis::Uniform(0.0, max_power, input_points))};
  if (p.engine_state) {
    axes.push_back(dp::Axis::Discrete({0.0, 1.0}));  // its next value is the input's flag
    names.push_back("engine_was_on");
    inputs.push_back(dp::Input::Discrete("engine_on", {0.0, 1.0}));
  }
  problem.grid = dp::StateGrid(axes, names);
  problem.inputs = dp::InputGrid(inputs);
  problem.num_stages = cycle.num_stages();
  problem.h = p.step;
  problem.exogenous = std::move(w);
  // The electric power the traction and the auxiliaries draw from the DC bus (W): what a
  // rule-based strategy balances with the genset and the battery.
  problem.exogenous_names = detail::TractionExogenousNames();
  detail::SetSocBoxAndStart(p.soc, static_cast<int>(axes.size()), &problem);
  return problem;
}

std::vector<std::string> SeriesHevProblem::Traits() const { return {traits::kGenset}; }

EnergyAccounting SeriesHevProblem::Accounting() const {
  return detail::SocAccounting(params_.engine.willans, params_.battery, params_.soc,
                               params_.soc_correction_efficiency);
}

dp::Options SeriesHevProblem::DefaultOptions() const {
  dp::Options o;
  // The charge-sustaining SOC box: the boundary line on one state (it keeps the box on coarse
  // grids, where the plain method loses the feasible set); with the engine state (two states, no
  // line) the plain method, whose forward run is the more robust there.
  o.boundary = params_.engine_state ? dp::Boundary::kNone : dp::Boundary::kLine;
  o.forward = dp::ForwardMode::kReoptimize;
  return o;
}

EngineEfficiencyMap SeriesHevProblem::EngineMap() const {
  return TabulateEngine(*params_.engine.Make());
}

}  // namespace dpem::problems
