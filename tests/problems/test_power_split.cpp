// Scenario tests of the power-split HEV (Toyota THS, Prius JPN 1998): the planetary gear's
// kinematics from the recorded speeds, the limits of the Prius data sheet, the conventional car
// with the same engine (book 3.3), a thermostat heuristic through the same simulator, the energy
// balance of the signals, and the fits of the Prius maps against the maps themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include "dpem/dp.hpp"
#include "dpem/models/battery_data.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/models/constants.hpp"
#include "dpem/models/conventional.hpp"
#include "dpem/models/csv_table.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/models/electric_machine_data.hpp"
#include "dpem/models/engine_map.hpp"
#include "dpem/models/parameter_table.hpp"
#include "dpem/models/shift_schedule.hpp"
#include "dpem/problems/power_split.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/summary.hpp"

namespace dp = dpem::dp;
namespace models = dpem::models;
namespace pr = dpem::problems;
namespace sig = dpem::problems::signals;

namespace {

struct Solved {
  pr::PowerSplitProblem problem;
  models::Cycle cycle;
  dp::Problem dp_problem;
  dp::Solution solution;
  pr::Summary summary;
};

std::unique_ptr<Solved> Solve(const std::string& cycle_name, const pr::PowerSplitParams& params,
                              pr::GridSettings grids = {}) {
  auto s = std::make_unique<Solved>();
  s->problem = pr::PowerSplitProblem(params);
  s->cycle = models::BuiltinCycle(cycle_name);
  s->dp_problem = s->problem.Build(s->cycle, grids);
  dp::Options o = s->problem.DefaultOptions();
  o.num_threads = 1;
  s->solution = dp::Solve(s->dp_problem, o);
  s->summary = pr::SummarizeSolution(s->problem, s->cycle, s->dp_problem, s->solution, grids);
  return s;
}

// The reference solves (default grids: 201 SOC points, 21 x 21 engine speeds and torques), once
// per cycle for all tests.
const Solved& Reference(const std::string& cycle_name) {
  static std::map<std::string, std::unique_ptr<Solved>> cache;
  auto& entry = cache[cycle_name];
  if (!entry) entry = Solve(cycle_name, pr::PowerSplitParams());
  return *entry;
}

double At(const dp::Trajectory& t, int k, const std::string& name) {
  return t.signals(k, t.SignalIndex(name));
}

bool HaveFiles(std::initializer_list<const char*> relative, std::string* missing) {
  for (const char* r : relative) {
    if (!std::filesystem::exists(models::DataFile(r))) {
      *missing = models::DataFile(r).string();
      return false;
    }
  }
  return true;
}

// A thermostat rule (book ch. 7): the engine at one efficient operating point while the wheels
// ask for more than a power threshold (or the SOC is low, unless it is high), else off with MG2
// driving; when that input is infeasible (MG1 overspeed with the engine stopped, SOC window),
// the first feasible of: engine off, engine turning without fuel at increasing speeds, the
// operating point.
class Thermostat final : public dp::Controller {
 public:
  Thermostat(double threshold, double speed, double torque)
      : threshold_(threshold), speed_(speed), torque_(torque) {}
  std::string name() const override { return "thermostat"; }
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override {
    const double wheel_power = stage.w[2] * stage.w[3];  // wheel speed x wheel torque
    const double soc = x[0];
    std::vector<std::pair<double, double>> candidates;
    if ((wheel_power > threshold_ && soc < 0.70) || soc < 0.55) {
      candidates.emplace_back(speed_, torque_);
    }
    candidates.emplace_back(0.0, 0.0);
    for (int i = 0; i <= 40; ++i) candidates.emplace_back(models::Rpm(1200.0 + 70.0 * i), 0.0);
    candidates.emplace_back(speed_, torque_);
    for (const auto& [w, t] : candidates) {
      const double input[2] = {w, t};
      if (evaluator.EvaluateOne(stage.k, x, input).feasible[0]) {
        u[0] = w;
        u[1] = t;
        return true;
      }
    }
    return false;
  }

 private:
  double threshold_, speed_, torque_;
};

}  // namespace

TEST(PowerSplit, WillisHoldsAtEveryStageOfTheOptimalTrajectory) {
  const Solved& s = Reference("nedc");
  ASSERT_TRUE(s.solution.ok()) << s.solution.message;
  const dp::Trajectory& t = s.solution.trajectory;
  const double zs = 30.0, zr = 78.0;  // prius_jpn_1998_params.csv
  const double r_w = 0.287, fd = 3.93;
  int engine_on = 0;
  for (int k = 0; k < t.num_stages(); ++k) {
    const double carrier = At(t, k, sig::kEngineSpeed);
    const double sun = At(t, k, sig::kGeneratorSpeed);
    const double ring = At(t, k, sig::kMotorSpeed);
    const double scale = std::abs(sun) * zs + std::abs(ring) * zr + std::abs(carrier) * (zs + zr);
    ASSERT_LE(std::abs(sun * zs + ring * zr - carrier * (zs + zr)), 1e-9 * std::max(scale, 1e-300))
        << "stage " << k << ": sun " << sun << ", ring " << ring << ", carrier " << carrier;
    // The ring turns with the wheels through the final drive...
    if (At(t, k, sig::kVehicleSpeed) >= models::kStandstillSpeed) {
      EXPECT_NEAR(ring, fd * At(t, k, sig::kVehicleSpeed) / r_w, 1e-9 * ring) << "stage " << k;
    }
    // ...and MG1 holds the sun against the carrier's torque share z_s / (z_s + z_r).
    EXPECT_NEAR(At(t, k, sig::kGeneratorTorque), -At(t, k, sig::kEngineTorque) * zs / (zs + zr),
                1e-9)
        << "stage " << k;
    engine_on += At(t, k, sig::kEngineOn) > 0.5 ? 1 : 0;
    // The mode signal: 0 stopped, 1 turning without fuel, 2 firing.
    const double mode = carrier == 0.0 ? 0.0 : At(t, k, sig::kFuelRate) > 0.0 ? 2.0 : 1.0;
    EXPECT_EQ(At(t, k, sig::kMode), mode) << "stage " << k;
  }
  // Not a vacuous check: the engine runs for part of the cycle and stops for part of it.
  EXPECT_GT(engine_on, 100);
  EXPECT_LT(engine_on, t.num_stages() - 100);
}

TEST(PowerSplit, EveryLimitOfThePriusDataSheetHoldsAlongTheOptimum) {
  for (const std::string cycle : {"nedc", "jp1015"}) {
    const Solved& s = Reference(cycle);
    ASSERT_TRUE(s.solution.ok()) << s.solution.message;
    const dp::Trajectory& t = s.solution.trajectory;
    // prius_jpn_1998_params.csv and the full-load curve of engine_prius_jpn_43kW_max_torque.csv.
    const models::Curve full_load(s.problem.params().engine.speeds,
                                  s.problem.params().engine.max_torque);
    const double tol = 1e-9;
    for (int k = 0; k < t.num_stages(); ++k) {
      const double we = At(t, k, sig::kEngineSpeed), te = At(t, k, sig::kEngineTorque);
      if (we > 0.0) {
        EXPECT_GE(we, models::Rpm(1200.0) * (1 - tol)) << cycle << " stage " << k;
        EXPECT_LE(we, models::Rpm(4000.0) * (1 + tol)) << cycle << " stage " << k;
        EXPECT_LE(te, full_load(we) + tol) << cycle << " stage " << k;
      } else {
        EXPECT_EQ(te, 0.0) << cycle << " stage " << k;
      }
      const double w1 = At(t, k, sig::kGeneratorSpeed), t1 = At(t, k, sig::kGeneratorTorque);
      EXPECT_LE(std::abs(w1), models::Rpm(5500.0) * (1 + tol)) << cycle << " stage " << k;
      EXPECT_LE(std::abs(t1), 55.0 + tol) << cycle << " stage " << k;
      EXPECT_LE(std::abs(w1 * t1), 15e3 * (1 + tol)) << cycle << " stage " << k;
      const double w2 = At(t, k, sig::kMotorSpeed), t2 = At(t, k, sig::kMotorTorque);
      EXPECT_LE(std::abs(w2), models::Rpm(6000.0) * (1 + tol)) << cycle << " stage " << k;
      EXPECT_LE(std::abs(t2), 305.0 + tol) << cycle << " stage " << k;
      EXPECT_LE(std::abs(w2 * t2), 30e3 * (1 + tol)) << cycle << " stage " << k;
      EXPECT_LE(std::abs(At(t, k, sig::kBatteryCurrent)), 100.0 + tol) << cycle << " stage " << k;
    }
  }
}

TEST(PowerSplit, BrakesByMg2FirstAndUsesTheFrictionBrakesOnlyBeyondItsLimits) {
  // Up to 80 km/h in 25 s and a hard stop at 2.8 m/s^2: some 70 kW of braking at the start of the
  // stop, more than MG2's 30 kW (the NEDC never asks for more than MG2 can take).
  std::vector<double> time, speed;
  for (int k = 0; k <= 60; ++k) {
    time.push_back(k);
    const double v = k <= 25   ? 22.2 * k / 25.0
                     : k <= 45 ? 22.2
                               : std::max(0.0, 22.2 - 2.8 * (k - 45));
    speed.push_back(v);
  }
  const models::Cycle cycle("hard stop", Eigen::Map<models::Array>(time.data(), 61),
                            Eigen::Map<models::Array>(speed.data(), 61));
  pr::PowerSplitProblem problem;
  const dp::Problem dp_problem = problem.Build(cycle, {});
  dp::Options o = problem.DefaultOptions();
  o.num_threads = 1;
  const dp::Solution solution = dp::Solve(dp_problem, o);
  ASSERT_TRUE(solution.ok()) << solution.message;
  const dp::Trajectory& t = solution.trajectory;
  int braking = 0, friction = 0;
  for (int k = 0; k < t.num_stages(); ++k) {
    if (At(t, k, sig::kWheelTorque) >= 0.0 || At(t, k, sig::kMotorSpeed) == 0.0) continue;
    ++braking;
    const double brake = At(t, k, sig::kBrakePower);
    EXPECT_GE(brake, -1e-9) << "stage " << k;
    const double w2 = At(t, k, sig::kMotorSpeed);
    // MG2's generating limit: min(305 N m, 30 kW / w) (prius_jpn_1998_params.csv).
    const double limit = std::min(305.0, 30e3 / w2);
    if (brake > 1e-6) {
      ++friction;
      EXPECT_NEAR(At(t, k, sig::kMotorTorque), -limit, 1e-9 * limit) << "stage " << k;
    } else {
      EXPECT_GE(At(t, k, sig::kMotorTorque), -limit * (1.0 + 1e-12)) << "stage " << k;
    }
  }
  EXPECT_GE(braking, 7);
  EXPECT_GE(friction, 3);
  // On the NEDC MG2 takes every braking stage alone.
  const Solved& nedc = Reference("nedc");
  ASSERT_TRUE(nedc.solution.ok());
  EXPECT_LT(nedc.solution.trajectory.Column(sig::kBrakePower).maxCoeff(), 1e-6);
}

TEST(PowerSplit, UsesLessFuelThanTheConventionalCarWithTheSameEngineAndMass) {
  for (const std::string cycle : {"nedc", "jp1015"}) {
    const Solved& s = Reference(cycle);
    ASSERT_TRUE(s.solution.ok()) << s.solution.message;
    EXPECT_TRUE(s.summary.final_state_in_box) << cycle;
    EXPECT_GE(s.summary.final_soc, 0.6 - 1e-9) << cycle;
    EXPECT_LE(s.summary.final_soc, 0.75 + 1e-9) << cycle;
    // The same body and the same (Willans-fitted) engine behind a 5-speed manual gearbox with the
    // ratios of the kind sold with this engine family in small Toyotas (3.545, 1.904, 1.310,
    // 1.031, 0.815; final drive 3.72; 95 %), shifted to keep 1400..2800 rpm, start-stop at rest.
    const pr::PowerSplitParams& p = s.problem.params();
    const models::Vehicle vehicle(p.vehicle.params);
    models::GearboxParams gp;
    gp.ratios = {3.545, 1.904, 1.310, 1.031, 0.815};
    gp.final_drive = 3.72;
    gp.efficiency = 0.95;
    const models::Gearbox gearbox(gp);
    const auto engine = p.engine.Make();
    const auto schedule = models::ShiftSchedule::FromEngineSpeedBand(
        gearbox, p.vehicle.params.wheel_radius, models::Rpm(1400.0), models::Rpm(2800.0));
    models::ConventionalOptions start_stop;
    start_stop.start_stop = true;
    const models::ConventionalResult conventional = models::ConventionalFuelConsumption(
        s.cycle, vehicle, gearbox, schedule, *engine, start_stop);
    ASSERT_EQ(conventional.num_infeasible, 0) << cycle;
    // The hybrid's final SOC is at or above its start, so its fuel needs no correction in its
    // favour; it saves well over 10 % (about 22 % on the NEDC).
    EXPECT_LT(s.summary.fuel_kg, 0.85 * conventional.fuel_mass)
        << cycle << ": hybrid " << s.summary.fuel_kg << " kg, conventional "
        << conventional.fuel_mass << " kg";
  }
}

TEST(PowerSplit, EnergyBalanceOfTheSignalsCloses) {
  // wheel = engine + battery (chemical) - auxiliaries - every loss - inertia, stage by stage.
  for (const std::string cycle : {"nedc", "jp1015"}) {
    const Solved& s = Reference(cycle);
    ASSERT_TRUE(s.solution.ok());
    const dp::Trajectory& t = s.solution.trajectory;
    for (int k = 0; k < t.num_stages(); ++k) {
      const double wheel = At(t, k, sig::kWheelPower);
      const double balance = At(t, k, sig::kEnginePower) + At(t, k, sig::kBatteryChemicalPower) -
                             At(t, k, sig::kAuxiliaryPower) - At(t, k, "generator_loss") -
                             At(t, k, "motor_loss") - At(t, k, "battery_loss") -
                             At(t, k, "final_drive_loss") - At(t, k, "inertia_power") -
                             At(t, k, sig::kBrakePower) - wheel;
      ASSERT_NEAR(balance, 0.0, 1e-6 * (1.0 + std::abs(wheel))) << cycle << " stage " << k;
      // The battery terminals carry MG1, MG2 and the accessories.
      ASSERT_NEAR(
          At(t, k, sig::kBatteryPower),
          At(t, k, sig::kGeneratorElectricPower) + At(t, k, sig::kMotorElectricPower) + 700.0,
          1e-9 * (1.0 + std::abs(At(t, k, sig::kBatteryPower))));
    }
    EXPECT_NEAR(s.summary.fuel_kg, s.solution.cost, 1e-12);
  }
}

TEST(PowerSplit, DpIsNoWorseThanAThermostatThatEndsInTheBox) {
  const Solved& s = Reference("nedc");
  ASSERT_TRUE(s.solution.ok());
  int compared = 0;
  for (double threshold : {4e3, 6e3, 8e3, 10e3}) {
    for (const auto& [rpm, torque] : {std::pair{2000.0, 85.0}, std::pair{2500.0, 90.0}}) {
      Thermostat rule(threshold, models::Rpm(rpm), torque);
      const dp::SimulationResult r = dp::Simulate(s.dp_problem, rule);
      if (r.status != dp::Status::kOptimal || !r.final_state_in_box) continue;
      ++compared;
      // The rule runs on the continuous state; allow the grid's own error.
      EXPECT_LE(s.solution.cost, r.cost * 1.002)
          << threshold << " W, " << rpm << " rpm, " << torque << " N m";
    }
  }
  EXPECT_GE(compared, 2) << "too few thermostat settings ended inside the final box";
}

TEST(PowerSplit, EngineStartCostsMakeTheOptimumStartLessOften) {
  pr::PowerSplitParams with_starts;
  with_starts.engine_state = true;
  with_starts.start_fuel = 1e-3;
  const pr::GridSettings coarse{101, 11};
  const auto free = Solve("jp1015", pr::PowerSplitParams(), coarse);
  const auto starts = Solve("jp1015", with_starts, coarse);
  ASSERT_TRUE(free->solution.ok()) << free->solution.message;
  ASSERT_TRUE(starts->solution.ok()) << starts->solution.message;
  EXPECT_LT(starts->summary.engine_starts, free->summary.engine_starts);
  EXPECT_NEAR(starts->solution.cost, starts->summary.fuel_kg + 1e-3 * starts->summary.engine_starts,
              1e-9);
  EXPECT_TRUE(starts->summary.final_state_in_box);
}

TEST(PowerSplit, DefaultsAreThePriusParameterFile) {
  const auto file = models::DataFile("components/prius_jpn_1998_params.csv");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "reference data absent: " << file;
  const pr::PowerSplitParams from_file = pr::PriusJpn1998Params(models::ParameterTable::Read(file));
  const pr::PowerSplitParams d;
  EXPECT_EQ(from_file.transmission.sun_teeth, d.transmission.sun_teeth);
  EXPECT_EQ(from_file.transmission.ring_teeth, d.transmission.ring_teeth);
  EXPECT_EQ(from_file.transmission.final_drive, d.transmission.final_drive);
  EXPECT_EQ(from_file.transmission.ring_inertia, d.transmission.ring_inertia);
  EXPECT_EQ(from_file.vehicle.params.mass, d.vehicle.params.mass);
  EXPECT_EQ(from_file.vehicle.params.wheel_radius, d.vehicle.params.wheel_radius);
  EXPECT_EQ(from_file.vehicle.params.drag_coefficient, d.vehicle.params.drag_coefficient);
  EXPECT_EQ(from_file.vehicle.params.frontal_area, d.vehicle.params.frontal_area);
  EXPECT_EQ(from_file.vehicle.params.rolling_resistance, d.vehicle.params.rolling_resistance);
  EXPECT_EQ(from_file.vehicle.params.air_density, d.vehicle.params.air_density);
  EXPECT_DOUBLE_EQ(from_file.engine.willans.idle_speed, d.engine.willans.idle_speed);
  EXPECT_DOUBLE_EQ(from_file.engine.willans.max_speed, d.engine.willans.max_speed);
  EXPECT_EQ(from_file.engine.willans.inertia, d.engine.willans.inertia);
  EXPECT_EQ(from_file.engine.map_drag_torque, d.engine.map_drag_torque);
  EXPECT_EQ(from_file.generator.inertia, d.generator.inertia);
  EXPECT_EQ(from_file.motor.inertia, d.motor.inertia);
  EXPECT_EQ(from_file.battery.capacity_ah, d.battery.capacity_ah);
  EXPECT_EQ(from_file.battery.coulombic_efficiency, d.battery.coulombic_efficiency);
  EXPECT_EQ(from_file.auxiliary_power, d.auxiliary_power);
}

TEST(PowerSplit, TheWillansFitFollowsThePriusFuelMap) {
  std::string missing;
  if (!HaveFiles({"components/engine_prius_jpn_43kW_fuel_map.csv"}, &missing)) {
    GTEST_SKIP() << "reference data absent: " << missing;
  }
  const models::CsvTable map =
      models::CsvTable::Read(models::DataFile("components/engine_prius_jpn_43kW_fuel_map.csv"));
  const pr::PowerSplitParams p;
  const auto engine = p.engine.Make();
  double sum_sq = 0.0, worst = 0.0;
  int n = 0;
  for (int r = 0; r < map.num_rows(); ++r) {
    if (map.Number(r, "within_max_torque") != 1.0) continue;
    const double w = map.Number(r, "speed_rad_s"), t = map.Number(r, "torque_Nm");
    const double measured = map.Number(r, "fuel_g_s") * 1e-3;
    const models::Array fit =
        engine->FiringFuelRate(models::Array::Constant(1, w), models::Array::Constant(1, t));
    const double e = fit(0) / measured - 1.0;
    sum_sq += e * e;
    worst = std::max(worst, std::abs(e));
    ++n;
  }
  EXPECT_EQ(n, 123);
  EXPECT_LT(std::sqrt(sum_sq / n), 0.01);  // 0.5 % RMS
  EXPECT_LT(worst, 0.025);                 // 2 % at the map's best point
}

TEST(PowerSplit, TheLossPolynomialsFollowThePriusMachineMaps) {
  std::string missing;
  if (!HaveFiles({"components/generator_prius_jpn_mg1_15kW_eff_map.csv",
                  "components/motor_prius_jpn_mg2_30kW_eff_map.csv"},
                 &missing)) {
    GTEST_SKIP() << "reference data absent: " << missing;
  }
  const pr::PowerSplitParams p;
  struct Case {
    const char* file;
    models::ElectricMachine fit;
    double rms_limit;
  };
  for (const Case& c :
       {Case{"components/generator_prius_jpn_mg1_15kW_eff_map.csv", p.generator.Make(), 0.035},
        Case{"components/motor_prius_jpn_mg2_30kW_eff_map.csv", p.motor.Make(), 0.055}}) {
    const models::CsvTable map = models::CsvTable::Read(models::DataFile(c.file));
    double sum_sq = 0.0;
    int n = 0;
    for (int r = 0; r < map.num_rows(); ++r) {
      const double w = map.Number(r, "speed_rad_s"), t = map.Number(r, "torque_Nm");
      const models::Array ws = models::Array::Constant(1, w), ts = models::Array::Constant(1, t);
      // Points that carry power within the limits (the 0 rpm row and 0 N m column hold
      // placeholders; below 3 kW the efficiency of any model swings widely).
      if (std::abs(w * t) < 3e3 || !c.fit.Feasible(ws, ts)(0)) continue;
      const double e = c.fit.Efficiency(ws, ts)(0) - map.Number(r, "efficiency");
      sum_sq += e * e;
      ++n;
    }
    EXPECT_GT(n, 50) << c.file;
    EXPECT_LT(std::sqrt(sum_sq / n), c.rms_limit) << c.file;
  }
}

TEST(PowerSplit, TheMapOptionsAreThePriusLoaders) {
  std::string missing;
  if (!HaveFiles({"components/engine_prius_jpn_43kW_fuel_map.csv",
                  "components/engine_prius_jpn_43kW_max_torque.csv",
                  "components/generator_prius_jpn_mg1_15kW_eff_map.csv",
                  "components/generator_prius_jpn_mg1_15kW_max_torque.csv",
                  "components/motor_prius_jpn_mg2_30kW_eff_map.csv",
                  "components/motor_prius_jpn_mg2_30kW_max_torque.csv",
                  "components/battery_prius_jpn_pack40_ocv_r.csv"},
                 &missing)) {
    GTEST_SKIP() << "reference data absent: " << missing;
  }
  pr::PowerSplitParams p;
  p.engine.model = "map";
  p.generator.model = "map";
  p.motor.model = "map";
  p.battery.model = "table";
  // The configured maps are the files the models' Prius loaders read, read the same way.
  const models::Array w = models::Array::LinSpaced(9, 130.0, 410.0);
  const models::Array t = models::Array::LinSpaced(9, 10.0, 75.0);
  const auto engine = p.engine.Make();
  const models::MapEngine prius_engine = models::LoadPriusJpnEngine();
  EXPECT_TRUE(engine->FiringFuelRate(w, t).isApprox(prius_engine.FiringFuelRate(w, t), 1e-15));
  EXPECT_TRUE(engine->DragTorque(w).isApprox(prius_engine.DragTorque(w), 1e-15));
  const models::Array wm = models::Array::LinSpaced(9, -500.0, 600.0);
  const models::Array tm = models::Array::LinSpaced(9, -40.0, 50.0);
  EXPECT_TRUE(p.generator.Make().ElectricPower(wm, tm).isApprox(
      models::LoadPriusMg1Generator().ElectricPower(wm, tm), 1e-15));
  EXPECT_TRUE(p.motor.Make()
                  .ElectricPower(wm.abs(), 4.0 * tm)
                  .isApprox(models::LoadPriusMg2Motor().ElectricPower(wm.abs(), 4.0 * tm), 1e-15));
  const models::BatteryParameters pack = models::LoadPriusPack40();
  const models::BatteryParameters configured = p.battery.Make().parameters();
  for (double soc : {0.45, 0.6, 0.75}) {
    EXPECT_DOUBLE_EQ(configured.open_circuit_voltage(soc), pack.open_circuit_voltage(soc));
    EXPECT_DOUBLE_EQ(configured.discharge_resistance(soc), pack.discharge_resistance(soc));
  }
  EXPECT_DOUBLE_EQ(configured.capacity, pack.capacity);

  // And the problem solves with them, close to the fits on the same grid.
  const pr::GridSettings coarse{101, 11};
  const auto maps = Solve("jp1015", p, coarse);
  const auto fits = Solve("jp1015", pr::PowerSplitParams(), coarse);
  ASSERT_TRUE(maps->solution.ok()) << maps->solution.message;
  ASSERT_TRUE(fits->solution.ok()) << fits->solution.message;
  EXPECT_TRUE(maps->summary.final_state_in_box);
  EXPECT_NEAR(maps->summary.fuel_kg, fits->summary.fuel_kg, 0.15 * fits->summary.fuel_kg);
}

TEST(PowerSplit, ConfigRoundTripsAndBadValuesAreNamed) {
  pr::PowerSplitProblem problem;
  const std::string toml = problem.ConfigToml();
  pr::PowerSplitProblem again;
  again.Config().LoadString(toml, "info.toml");
  EXPECT_EQ(again.ConfigToml(), toml);
  EXPECT_NE(toml.find("[transmission]"), std::string::npos);
  EXPECT_NE(toml.find("speed_points = 21"), std::string::npos);

  try {
    again.Parameters().LoadString("[transmission]\nsun_teeth = 0\n", "bad.toml");
    FAIL() << "no error";
  } catch (const dpem::base::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("transmission.sun_teeth"), std::string::npos) << e.what();
  }
  pr::PowerSplitParams p;
  p.transmission.ring_teeth = 20.0;
  EXPECT_THROW(pr::PowerSplitProblem(p).Build(models::BuiltinCycle("ece15"), {}),
               dpem::base::ConfigError);
  EXPECT_EQ(pr::MakeProblem("power-split")->name(), "power-split");
}

// The one speed-dependent engine config (CurveEngineConfig) reads the power-split's former
// spelling (EngineCurvesConfig: single numbers, full_load_speeds / full_load_torques beside a
// scalar max_torque) as today's lists, and writes only today's.
TEST(PowerSplit, TheFormerEngineSpellingGivesTheSameProblemAsTodays) {
  const std::string former =
      "[engine]\n"
      "willans_efficiency = 0.43\n"
      "friction_pressure = 200000.0\n"
      "max_torque = 101.971\n"  // ignored beside a full-load curve, as it was
      "friction_pressure_per_speed = -700.0\n"
      "friction_pressure_per_speed_squared = 1.5\n"
      "full_load_speeds = [120.0, 250.0, 420.0]\n"
      "full_load_torques = [80.0, 95.0, 100.0]\n";
  const std::string today =
      "[engine]\n"
      "willans_efficiency = [0.43]\n"
      "friction_pressure = [200000.0]\n"
      "friction_pressure_per_speed = -700.0\n"
      "friction_pressure_per_speed_squared = 1.5\n"
      "speeds = [120.0, 250.0, 420.0]\n"
      "max_torque = [80.0, 95.0, 100.0]\n";
  pr::PowerSplitProblem a, b;
  a.Config().LoadString(former, "former.toml");
  b.Config().LoadString(today, "today.toml");
  EXPECT_EQ(a.ConfigToml(), b.ConfigToml());
  EXPECT_EQ(a.ConfigToml().find("full_load"), std::string::npos);  // written only as today's

  const auto ea = a.params().engine.Make(), eb = b.params().engine.Make();
  const models::Array w = models::Array::LinSpaced(30, 100.0, 440.0);
  const models::Array t = models::Array::Constant(30, 60.0);
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    EXPECT_EQ(ea->MaxTorque(w)(i), eb->MaxTorque(w)(i)) << w(i);
    EXPECT_EQ(ea->FiringFuelRate(w, t)(i), eb->FiringFuelRate(w, t)(i)) << w(i);
  }

  // A file of the former `dpem info` (every default, in the former spelling) is the default.
  pr::PowerSplitProblem defaults, old_info;
  const pr::PowerSplitParams& d = defaults.params();
  old_info.Config().LoadString(
      "[engine]\nmax_torque = 101.971\nfull_load_torques = [77.292, "
      "82.038, 84.75, 86.784, 89.3604, 91.1232, 92.886, 94.6488, "
      "96.4116, 98.1744, 99.9372, 101.971]\n",
      "old_info.toml");
  EXPECT_EQ(old_info.params().engine.max_torque, d.engine.max_torque);
  EXPECT_EQ(old_info.params().engine.speeds, d.engine.speeds);
}
