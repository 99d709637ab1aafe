// The internal-resistance battery: the power-to-current solution against hand calculations, its
// infeasible case, current and SOC limits, the SOC update with coulombic efficiency, packs, and
// the NiMH tables of ../shared/data/components (ADVISOR ESS_NIMH6).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "dpem/models/battery.hpp"
#include "dpem/models/battery_data.hpp"
#include "dpem/models/csv_table.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/models/data_error.hpp"
#include "models/component_test_helpers.hpp"

namespace dpem::models {
namespace {

using testing::ExpectThrowsWith;
using testing::Values;

BatteryParameters Constant(double ocv, double r) {
  BatteryParameters p;
  p.open_circuit_voltage = Curve::Constant(ocv);
  p.discharge_resistance = Curve::Constant(r);
  p.charge_resistance = Curve::Constant(r);
  p.max_discharge_current = kInfinity;
  p.max_charge_current = kInfinity;
  return p;
}

TEST(Battery, CurrentFromPowerByHand) {
  const Battery b(Constant(250.0, 0.3));
  Array current(1);
  Mask feasible(1);
  b.Current(250.0, 0.3, 0.3, Values({10000.0}), current, feasible);
  // (250 - sqrt(250^2 - 4 * 0.3 * 10000)) / (2 * 0.3) = (250 - sqrt(50500)) / 0.6
  // = (250 - 224.7221) / 0.6 = 42.1299 A. (The example quotes 41.0 A; the formula it
  // gives yields 42.13 A, and the check P = U I - R I^2 = 10532.48 - 532.48 = 10000 W holds.)
  EXPECT_NEAR(current(0), 42.129916, 1e-6);
  EXPECT_TRUE(feasible(0));

  // Energy terms at that point: chemical power U_oc I = 10532.48 W = P_b + R I^2, losses
  // R I^2 = 0.3 * 42.1299^2 = 532.48 W, terminal voltage 250 - 0.3 * 42.1299 = 237.361 V.
  Array r = Values({0.3}), ocv = Values({250.0}), u(1), losses(1), chemical(1);
  Battery::TerminalVoltage(ocv, r, current, u);
  Battery::InternalLosses(r, current, losses);
  Battery::ChemicalPower(ocv, current, chemical);
  EXPECT_NEAR(u(0), 237.361025, 1e-6);
  EXPECT_NEAR(losses(0), 532.478941, 1e-6);
  EXPECT_NEAR(chemical(0), 10532.478941, 1e-6);
  EXPECT_NEAR(u(0) * current(0), 10000.0, 1e-8);
}

TEST(Battery, MidSizeHevReferenceSet) {
  // Defaults: 300 V, 0.65 ohm, 6.5 Ah, |I| <= 200 A.
  const Battery b;
  const Array power = Values({20000.0, -20000.0, 0.0, 34000.0, 34100.0, 35000.0});
  Array current(power.size());
  Mask feasible(power.size());
  b.Current(300.0, 0.65, 0.65, power, current, feasible);
  // 20 kW: (300 - sqrt(90000 - 52000)) / 1.3 = (300 - 194.936) / 1.3 = 80.8185 A.
  EXPECT_NEAR(current(0), 80.818549, 1e-6);
  // -20 kW (regeneration): (300 - sqrt(90000 + 52000)) / 1.3 = (300 - 376.829) / 1.3 = -59.0991 A.
  EXPECT_NEAR(current(1), -59.099134, 1e-6);
  EXPECT_EQ(current(2), 0.0);
  // 34 kW: sqrt(90000 - 88400) = 40, I = 260 / 1.3 = 200 A, exactly the limit (inclusive).
  EXPECT_NEAR(current(3), 200.0, 1e-9);
  EXPECT_TRUE(feasible.head(4).all());
  // 34.1 kW still has a solution (below U^2 / 4R = 34615 W) but exceeds 200 A.
  EXPECT_GT(current(4), 200.0);
  EXPECT_FALSE(feasible(4));
  // 35 kW > 90000 / 2.6 = 34615.4 W: no real current. The current is then U / 2R = 230.77 A.
  EXPECT_FALSE(feasible(5));
  EXPECT_NEAR(current(5), 300.0 / 1.3, 1e-9);
}

TEST(Battery, ChargeCurrentLimit) {
  BatteryParameters p;  // 300 V, 0.65 ohm
  p.max_charge_current = 50.0;
  const Battery b(p);
  Array current(2);
  Mask feasible(2);
  // -20 kW draws -59.1 A, beyond 50 A of charge; -10 kW: (300 - sqrt(90000 + 26000)) / 1.3
  // = (300 - 340.5877) / 1.3 = -31.2213 A, within.
  b.Current(300.0, 0.65, 0.65, Values({-20000.0, -10000.0}), current, feasible);
  EXPECT_FALSE(feasible(0));
  EXPECT_NEAR(current(1), -31.221329, 1e-6);
  EXPECT_TRUE(feasible(1));
}

TEST(Battery, ResistanceChosenBySignOfPower) {
  // The Prius pack at SOC 0.5: U_oc 307.636 V, R_dis 1.072 ohm, R_chg 0.784 ohm.
  const Battery b(Constant(307.636, 1.0));
  const Array ocv = Values({307.636, 307.636});
  const Array r_dis = Values({1.072, 1.072});
  const Array r_chg = Values({0.784, 0.784});
  const Array power = Values({10000.0, -10000.0});
  Array current(2), r(2);
  Mask feasible(2);
  b.Current(ocv, r_dis, r_chg, power, current, feasible);
  // Discharging uses R_dis: (307.636 - sqrt(307.636^2 - 4 * 1.072 * 1e4)) / 2.144 = 37.3731 A.
  EXPECT_NEAR(current(0), 37.373115, 1e-6);
  // Charging uses R_chg: (307.636 - sqrt(307.636^2 + 4 * 0.784 * 1e4)) / 1.568 = -30.1841 A.
  EXPECT_NEAR(current(1), -30.184093, 1e-6);
  Battery::Resistance(r_dis, r_chg, power, r);
  EXPECT_EQ(r(0), 1.072);
  EXPECT_EQ(r(1), 0.784);
}

TEST(Battery, ZeroResistanceIsIdealSource) {
  const Battery b(Constant(200.0, 0.0));
  Array current(2);
  Mask feasible(2);
  b.Current(200.0, 0.0, 0.0, Values({1e5, -4e4}), current, feasible);
  EXPECT_DOUBLE_EQ(current(0), 500.0);  // P / U
  EXPECT_DOUBLE_EQ(current(1), -200.0);
  EXPECT_TRUE(feasible.all());
}

TEST(Battery, SmallPowersKeepTheCurrentToAbsolutePrecision) {
  // The current is computed in the book's form, (U - sqrt(U^2 - 4 R P)) / (2 R), which cancels at
  // small |P|: the absolute error stays near ulp(U) / (2 R). Reference: the same root in the form
  // without cancellation, 2 P / (U + sqrt(U^2 - 4 R P)), in long double.
  const double ocv = 300.0, r = 0.65;
  const Battery b(Constant(ocv, r));
  const Array power = Values({0.0, 1e-6, 1e-3, 1.0, -1.0, 1e3, -1e3, 3e4});
  Array current(power.size());
  Mask feasible(power.size());
  b.Current(ocv, r, r, power, current, feasible);
  EXPECT_EQ(current(0), 0.0);  // sqrt(U * U) == U exactly
  for (Eigen::Index i = 0; i < power.size(); ++i) {
    const long double p = power(i);
    const long double reference = 2.0L * p / (ocv + std::sqrt(ocv * 1.0L * ocv - 4.0L * r * p));
    EXPECT_NEAR(current(i), static_cast<double>(reference), 1e-12) << "P = " << power(i);
    EXPECT_TRUE(feasible(i));
  }
}

TEST(Battery, SocUpdateAppliesCoulombicEfficiencyWhenCharging) {
  BatteryParameters p = Constant(300.0, 0.65);
  p.capacity = AmpereHours(6.0);  // 21600 A s
  p.coulombic_efficiency = 0.905;
  const Battery b(p);
  Array next(2), rate(2);
  const Array current = Values({80.0, -59.0});
  b.NextSoc(Values({0.6, 0.6}), current, 1.0, next);
  // Discharging: 0.6 - 1 * 80 / 21600 = 0.596296; charging: 0.6 + 59 * 0.905 / 21600 = 0.602472.
  EXPECT_NEAR(next(0), 0.6 - 80.0 / 21600.0, 1e-15);
  EXPECT_NEAR(next(0), 0.596296296, 1e-9);
  EXPECT_NEAR(next(1), 0.602471991, 1e-9);
  b.SocRate(current, rate);
  EXPECT_NEAR(rate(0), -80.0 / 21600.0, 1e-15);
  EXPECT_NEAR(rate(1), 59.0 * 0.905 / 21600.0, 1e-15);
}

TEST(Battery, EvaluateChecksTheSocWindow) {
  BatteryParameters p;  // mid-size set, 23400 A s
  p.min_soc = 0.4;
  p.max_soc = 0.6;
  const Battery b(p);
  // 20 kW for 10 s: 80.8185 A * 10 s / 23400 A s = 0.034538 of SOC.
  const Battery::Step s =
      b.Evaluate(Values({0.5, 0.42, 0.59}), Values({20000.0, 20000.0, -20000.0}), 10.0);
  EXPECT_NEAR(s.next_soc(0), 0.5 - 808.18549 / 23400.0, 1e-9);
  EXPECT_TRUE(s.feasible(0));
  EXPECT_FALSE(s.feasible(1));  // 0.42 - 0.0345 < 0.4
  // Charging at -59.0991 A for 10 s: 0.59 + 590.991 / 23400 = 0.61526 > 0.6.
  EXPECT_NEAR(s.next_soc(2), 0.59 + 590.9913356 / 23400.0, 1e-9);
  EXPECT_FALSE(s.feasible(2));
  EXPECT_EQ(s.resistance(0), 0.65);
  Mask within(2);
  b.WithinSocWindow(Values({0.4, 0.61}), within);
  EXPECT_TRUE(within(0));
  EXPECT_FALSE(within(1));
}

TEST(Battery, SocTermsInterpolateTheCurves) {
  BatteryParameters p;
  p.open_circuit_voltage = Curve({0.0, 1.0}, {200.0, 250.0});
  p.discharge_resistance = Curve({0.0, 0.5, 1.0}, {0.4, 0.3, 0.35});
  p.charge_resistance = Curve::Constant(0.25);
  const Battery b(p);
  const BatterySocTerms t = b.EvaluateSoc(Values({0.25, 0.75}));
  EXPECT_DOUBLE_EQ(t.open_circuit_voltage(0), 212.5);  // 200 + 0.25 * 50
  EXPECT_DOUBLE_EQ(t.discharge_resistance(0), 0.35);   // halfway from 0.4 to 0.3
  EXPECT_DOUBLE_EQ(t.discharge_resistance(1), 0.325);  // halfway from 0.3 to 0.35
  EXPECT_DOUBLE_EQ(t.charge_resistance(1), 0.25);
}

TEST(Battery, ValidationNamesTheField) {
  BatteryParameters p;
  p.capacity = -1.0;
  ExpectThrowsWith([&] { Battery{p}; }, {"BatteryParameters.capacity", "-1", "(0, inf)"});
  p = {};
  p.coulombic_efficiency = 1.2;
  ExpectThrowsWith([&] { Battery{p}; }, {"BatteryParameters.coulombic_efficiency", "(0, 1]"});
  p = {};
  p.min_soc = 0.7;
  p.max_soc = 0.6;
  ExpectThrowsWith([&] { Battery{p}; }, {"BatteryParameters.max_soc", "0.6", "(0.7, 1]"});
  p = {};
  p.charge_resistance = Curve({0.0, 1.0}, {0.1, -0.1});
  ExpectThrowsWith([&] { Battery{p}; }, {"BatteryParameters.charge_resistance", "SOC 1"});
  p = {};
  p.open_circuit_voltage = Curve::Constant(0.0);
  ExpectThrowsWith([&] { Battery{p}; }, {"BatteryParameters.open_circuit_voltage"});
  ExpectThrowsWith([] { SeriesParallelPack(BatteryParameters{}, 0, 1); }, {"in_series"});
}

TEST(BatteryPack, SeriesAndParallelScaling) {
  BatteryParameters module = Constant(7.2, 0.03);
  module.capacity = AmpereHours(6.0);
  module.max_discharge_current = 100.0;
  const BatteryParameters pack = SeriesParallelPack(module, 40, 2);
  // 40 in series: 288 V; resistance 40 / 2 * 0.03 = 0.6 ohm; two strings: 12 Ah, 200 A.
  EXPECT_DOUBLE_EQ(pack.open_circuit_voltage(0.5), 288.0);
  EXPECT_DOUBLE_EQ(pack.discharge_resistance(0.5), 0.6);
  EXPECT_DOUBLE_EQ(pack.capacity, AmpereHours(12.0));
  EXPECT_DOUBLE_EQ(pack.max_discharge_current, 200.0);
  // The pack delivers 80 times one module's power at the same module current: a module at
  // 10 A gives 7.2 * 10 - 0.03 * 100 = 69 W; the pack at 20 A gives 288 * 20 - 0.6 * 400 = 5520 W.
  const Battery b(pack);
  Array current(1);
  Mask feasible(1);
  b.Current(288.0, 0.6, 0.6, Values({5520.0}), current, feasible);
  EXPECT_NEAR(current(0), 20.0, 1e-9);
}

TEST(BatteryData, Nimh6ModuleAndPrius40PackMatchTheFiles) {
  const auto module_file = DataFile("components/battery_nimh6_module_ocv_r.csv");
  const auto pack_file = DataFile("components/battery_prius_jpn_pack40_ocv_r.csv");
  if (!std::filesystem::exists(module_file) || !std::filesystem::exists(pack_file)) {
    GTEST_SKIP() << "data files absent: " << module_file << ", " << pack_file;
  }
  const BatteryParameters module = LoadNimh6Module();
  EXPECT_DOUBLE_EQ(module.capacity, 6.0 * 3600.0);
  EXPECT_DOUBLE_EQ(module.coulombic_efficiency, 0.905);
  // The curves reproduce the file at its rows (read here independently of the loader).
  const CsvTable m = CsvTable::Read(module_file);
  const auto soc = m.Numbers("soc"), ocv = m.Numbers("ocv_V");
  const auto r_dis = m.Numbers("r_discharge_ohm"), r_chg = m.Numbers("r_charge_ohm");
  ASSERT_EQ(soc.size(), 11u);
  for (std::size_t i = 0; i < soc.size(); ++i) {
    EXPECT_DOUBLE_EQ(module.open_circuit_voltage(soc[i]), ocv[i]);
    EXPECT_DOUBLE_EQ(module.discharge_resistance(soc[i]), r_dis[i]);
    EXPECT_DOUBLE_EQ(module.charge_resistance(soc[i]), r_chg[i]);
  }
  // Between rows: at SOC 0.55 the OCV is (7.6909 + 7.7294) / 2 = 7.71015 V.
  EXPECT_NEAR(module.open_circuit_voltage(0.55), 7.71015, 1e-12);

  // 40 modules in series reproduce the pack file (the file is 40 x the module, to its digits).
  const BatteryParameters built = SeriesParallelPack(module, 40, 1);
  const BatteryParameters pack = LoadPriusPack40();
  const CsvTable p = CsvTable::Read(pack_file);
  const auto pack_soc = p.Numbers("soc"), pack_ocv = p.Numbers("ocv_V");
  const auto pack_rdis = p.Numbers("r_discharge_ohm"), pack_rchg = p.Numbers("r_charge_ohm");
  for (std::size_t i = 0; i < pack_soc.size(); ++i) {
    EXPECT_NEAR(built.open_circuit_voltage(pack_soc[i]), pack_ocv[i], 1e-9);
    EXPECT_NEAR(built.discharge_resistance(pack_soc[i]), pack_rdis[i], 1e-9);
    EXPECT_NEAR(built.charge_resistance(pack_soc[i]), pack_rchg[i], 1e-9);
    EXPECT_DOUBLE_EQ(pack.open_circuit_voltage(pack_soc[i]), pack_ocv[i]);
  }
  // A 10 kW discharge of the pack at SOC 0.5 (307.636 V, 1.072 ohm): 37.3731 A (by hand above).
  const Battery battery(pack);
  const Battery::Step s = battery.Evaluate(Values({0.5}), Values({10000.0}), 1.0);
  EXPECT_NEAR(s.current(0), 37.373115, 1e-6);
  EXPECT_NEAR(s.next_soc(0), 0.5 - 37.373115 / 21600.0, 1e-9);
}

TEST(BatteryData, BadTablesNameFileLineAndColumn) {
  ExpectThrowsWith(
      [] {
        BatteryFromTable(CsvTable::Parse("soc,ocv_V,r_discharge_ohm,r_charge_ohm\n"
                                         "0,7.2,0.03,0.02\n"
                                         "0.5,seven,0.03,0.02\n",
                                         "text.csv"),
                         3600.0, 1.0);
      },
      {"text.csv:3:", "'ocv_V'", "'seven'"});
  ExpectThrowsWith(
      [] {
        BatteryFromTable(CsvTable::Parse("soc,ocv_V,r_discharge_ohm\n0,7.2,0.03\n", "no_rc.csv"),
                         3600.0, 1.0);
      },
      {"no_rc.csv", "missing column 'r_charge_ohm'"});
  ExpectThrowsWith(
      [] {
        BatteryFromTable(CsvTable::Parse("soc,ocv_V,r_discharge_ohm,r_charge_ohm\n"
                                         "0.5,7.2,0.03,0.02\n"
                                         "0.4,7.3,0.03,0.02\n",
                                         "order.csv"),
                         3600.0, 1.0);
      },
      {"order.csv:3:", "'soc'", "does not increase"});
  ExpectThrowsWith(
      [] {
        BatteryFromTable(CsvTable::Parse("soc,ocv_V,r_discharge_ohm,r_charge_ohm\n"
                                         "0,7.2,-0.03,0.02\n",
                                         "negative.csv"),
                         3600.0, 1.0);
      },
      {"negative.csv:2:", "'r_discharge_ohm'", "-0.03"});
  ExpectThrowsWith(
      [] { LoadNimh6Module(std::filesystem::temp_directory_path() / "dpem_test_no_such_battery"); },
      {"battery_nimh6_module_ocv_r.csv", "cannot open"});
}

}  // namespace
}  // namespace dpem::models
