// The benchmark comparison on the parallel HEV: DP is the yardstick, and nothing beats it by more
// than its own grid error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dpem/controllers/compare.hpp"
#include "dpem/controllers/ecms.hpp"
#include "dpem/controllers/shooting.hpp"
#include "dpem/controllers/soc_value.hpp"
#include "dpem/dp.hpp"
#include "dpem/dp/solver.hpp"
#include "parallel_fixture.hpp"

namespace dpem::controllers {
namespace {

using testing::ParallelCase;

const std::vector<std::string> kAll = {"dp", "ecms", "aecms", "pmp", "rule"};

// DP's grid error on a cycle: the change of the optimum from the default SOC grid to one twice as
// fine, times the safety factor 3 of Roache's grid convergence index for two grids, but at least
// 0.1 %: DP converges unevenly (on the NEDC 201 and 401 points differ by 2e-5, while ECMS, optimal
// in theory here, lies 1e-4 below DP at 201 points and 3e-5 at 801).
double GridTolerance(const std::string& cycle) {
  ParallelCase coarse(cycle), fine(cycle, {401, 0});
  const double a = dp::Solve(coarse.dp_problem, coarse.options).cost;
  const double b = dp::Solve(fine.dp_problem, fine.options).cost;
  return std::max(3.0 * std::abs(a - b) / b, 1e-3);
}

TEST(Compare, DpIsNoWorseThanAnyControllersSocCorrectedFuel) {
  for (const std::string cycle : {"nedc", "jp1015"}) {
    const ParallelCase c(cycle);
    const Comparison r = Compare(c.Context(), kAll);
    ASSERT_EQ(r.controllers.size(), kAll.size());
    ASSERT_TRUE(r.AllCompleted()) << r.Table();
    EXPECT_EQ(r.soc_valuation, "dp");
    const double tolerance = GridTolerance(cycle);
    const double dp_fuel = r.Find("dp")->summary.soc_corrected_fuel_kg;
    for (const ComparedController& cc : r.controllers) {
      EXPECT_GE(cc.summary.soc_corrected_fuel_kg, dp_fuel * (1.0 - tolerance))
          << cycle << ", " << cc.name << ", grid tolerance " << tolerance << "\n"
          << r.Table();
      EXPECT_NEAR(cc.gap_to_dp_percent,
                  100.0 * (cc.summary.soc_corrected_fuel_kg - dp_fuel) / dp_fuel, 1e-9);
    }
    EXPECT_EQ(r.Find("dp")->gap_to_dp_percent, 0.0);
    // The heuristic is clearly worse: a test that could not tell them apart would be no test.
    EXPECT_GT(r.Find("rule")->gap_to_dp_percent, 2.0) << r.Table();
  }
}

TEST(Compare, TheShotEcmsFactorIsDpsMarginalValueOfCharge) {
  // DP's -dJ_0/dSOC and ECMS's shot s price the same thing (book 7.3: s is the co-state).
  const ParallelCase c("nedc");
  const Comparison r = Compare(c.Context(), {"dp", "ecms"});
  ASSERT_TRUE(r.AllCompleted());
  const double s_dp = r.Find("dp")->details["marginal_equivalence_factor"].get<double>();
  const double s_ecms = r.Find("ecms")->details["equivalence_factor"].get<double>();
  EXPECT_NEAR(s_ecms, s_dp, 0.01 * s_dp);
  EXPECT_NEAR(
      r.soc_value_kg_per_soc * c.plant.fuel_lower_heating_value / c.plant.battery_energy_per_soc,
      s_dp, 1e-9 * s_dp);
}

// What Ctrl-C does (the CLI's signal flag, Python's PyErr_CheckSignals): the shooting of ECMS and
// PMP asks before every simulation run, and a throw there ends the comparison at once.
TEST(Compare, TheShootingAsksTheInterruptHookBeforeEveryRunAndStopsWhenItThrows) {
  struct Interrupted {};
  for (const std::string name : {"ecms", "pmp"}) {
    const ParallelCase c("ece15");
    ControllerContext context = c.Context();
    int asked = 0;
    context.check_interrupt = [&asked] { ++asked; };
    CompareOptions fixed;
    fixed.soc_valuation = SocValuation::kFixed;  // no DP solve: only the shooting asks
    const Comparison r = Compare(context, {name}, BuiltinControllers(), fixed);
    ASSERT_TRUE(r.AllCompleted()) << r.Table();
    const int runs = r.Find(name)->details["shooting"]["runs"].get<int>();
    EXPECT_GE(asked, runs) << name;
    EXPECT_GE(runs, 3) << name;
    int left = 2;
    context.check_interrupt = [&left] {
      if (left-- == 0) throw Interrupted{};
    };
    EXPECT_THROW(Compare(context, {name}, BuiltinControllers(), fixed), Interrupted) << name;
    EXPECT_EQ(left, -1) << name;  // asked three times: two runs, then the throw
  }
}

TEST(Compare, TheFixedValuationIsThatOfDpemSolve) {
  const ParallelCase c("ece15", {51, 21});
  CompareOptions fixed;
  fixed.soc_valuation = SocValuation::kFixed;
  const Comparison r = Compare(c.Context(), {"dp", "rule"}, BuiltinControllers(), fixed);
  ASSERT_TRUE(r.AllCompleted());
  EXPECT_EQ(r.soc_valuation, "fixed");
  const ComparedController& rule = *r.Find("rule");
  const problems::Summary direct =
      problems::Summarize(c.problem, c.cycle, c.dp_problem, rule.trajectory);
  EXPECT_DOUBLE_EQ(rule.summary.soc_corrected_fuel_kg, direct.soc_corrected_fuel_kg);
  EXPECT_DOUBLE_EQ(rule.summary.soc_correction_efficiency,
                   c.problem.params().soc_correction_efficiency);
}

TEST(Compare, EveryEntryCarriesTheSummaryKeysAndItsOwnColumns) {
  const ParallelCase c("ece15", {51, 21});
  const Comparison r = Compare(c.Context(), kAll);
  ASSERT_TRUE(r.AllCompleted());
  const nlohmann::json j = r.ToJson();
  ASSERT_EQ(j["controllers"].size(), kAll.size());
  for (const nlohmann::json& e : j["controllers"]) {
    for (const char* key :
         {"name", "gap_to_dp_percent", "status", "problem", "cycle", "fuel_kg", "fuel_l_per_100km",
          "final_soc", "soc_corrected_fuel_kg", "electric_energy_kj", "engine_starts",
          "distance_km", "solve_time_s", "pairs_evaluated", "peak_bytes", "options"}) {
      EXPECT_TRUE(e.contains(key)) << e["name"] << ": " << key;
    }
    // Only DP's result is an optimum; a causal controller's run is complete.
    EXPECT_EQ(e["status"], e["name"] == "dp" ? "optimal" : "completed") << e["name"];
  }
  // ECMS, adaptive ECMS and PMP record their factor stage by stage, PMP its co-state.
  for (const char* name : {"ecms", "aecms", "pmp"}) {
    EXPECT_GE(r.Find(name)->trajectory.SignalIndex("equivalence_factor"), 0) << name;
  }
  EXPECT_GE(r.Find("pmp")->trajectory.SignalIndex("costate"), 0);
  EXPECT_GT(r.Find("ecms")->details["shooting"]["runs"].get<int>(), 1);
  // The table names every controller and the valuation.
  const std::string table = r.Table();
  for (const std::string& name : kAll) EXPECT_NE(table.find(name), std::string::npos) << name;
  EXPECT_NE(table.find("marginal value"), std::string::npos);
}

TEST(Compare, AnInfeasibleProblemIsAStatusNotAnError) {
  // Charging limited to 1 A: the SOC cannot climb from 0.41 into [0.59, 0.6] on the ECE-15.
  problems::ParallelHevParams p;
  p.battery.max_charge_current = 1.0;
  p.soc.initial = 0.41;
  p.soc.final_min = 0.59;
  p.soc.final_max = 0.6;
  const ParallelCase c("ece15", {26, 11}, p);
  const Comparison r = Compare(c.Context(), {"dp", "rule"});
  EXPECT_FALSE(r.AllCompleted());
  EXPECT_EQ(r.Find("dp")->summary.status, dp::Status::kInfeasible);
  EXPECT_FALSE(r.Find("dp")->summary.message.empty());
  // The rule still runs; it ends outside the box, and no gap is given without DP.
  EXPECT_TRUE(r.Find("rule")->completed());
  EXPECT_FALSE(r.Find("rule")->summary.final_state_in_box);
  EXPECT_TRUE(std::isnan(r.Find("rule")->gap_to_dp_percent));
}

TEST(Compare, RefusesUnknownDuplicateAndInapplicableNames) {
  const ParallelCase c("ece15", {26, 11});
  EXPECT_THROW(Compare(c.Context(), {"dp", "fuzzy"}), std::invalid_argument);
  EXPECT_THROW(Compare(c.Context(), {"dp", "dp"}), std::invalid_argument);
  EXPECT_THROW(Compare(c.Context(), {"thermostat"}), std::invalid_argument);
  EXPECT_THROW(Compare(c.Context(), {}), std::invalid_argument);
  ControllerSettings bad = BuiltinControllers().DefaultSettings();
  bad.Get<ShootingOptions>("shooting").upper = 0.1;  // below lower
  EXPECT_THROW(Compare(c.Context(bad), {"ecms"}), std::invalid_argument);
}

TEST(Registry, ChecksNamesAndAppliesByCapability) {
  ControllerRegistry r = BuiltinControllers();
  EXPECT_EQ(r.Names(), (std::vector<std::string>{"dp", "ecms", "aecms", "pmp", "rule", "thermostat",
                                                 "filter", "hysteresis", "cruise"}));
  const ParallelCase c("ece15", {26, 11});
  const ProblemCapabilities parallel = c.Capabilities();
  EXPECT_EQ(r.NamesFor(parallel), (std::vector<std::string>{"dp", "ecms", "aecms", "pmp", "rule"}));
  EXPECT_EQ(r.Check({"dp", "ecms"}, parallel), "");
  EXPECT_NE(r.Check({"dp", "nope"}, parallel).find("unknown controller 'nope'"), std::string::npos);
  // The thermostat needs a genset; the message says so.
  const std::string thermostat = r.Check({"thermostat"}, parallel);
  EXPECT_NE(thermostat.find("does not apply"), std::string::npos) << thermostat;
  EXPECT_NE(thermostat.find("'genset'"), std::string::npos) << thermostat;
  EXPECT_NE(r.Check({"ecms", "ecms"}, parallel).find("twice"), std::string::npos);
  // Without the parallel trait the parallel rule does not apply, whatever the name.
  ProblemCapabilities other = parallel;
  other.problem = "other";
  other.traits.clear();
  EXPECT_EQ(r.NamesFor(other), (std::vector<std::string>{"dp", "ecms", "aecms", "pmp"}));
  // With a genset's trait "rule" is the power follower, and the thermostat applies.
  other.traits = {"genset"};
  EXPECT_EQ(r.NamesFor(other),
            (std::vector<std::string>{"dp", "ecms", "aecms", "pmp", "rule", "thermostat"}));
  EXPECT_EQ(r.Find("rule", other)->sections[0]->table(), "follower");
  EXPECT_EQ(r.Find("rule", parallel)->sections[0]->table(), "rule");
  EXPECT_THROW(r.Add({"a,b", "", {}, {}, r.Find("dp")->prepare}), std::invalid_argument);
  EXPECT_THROW(r.Add({"x", "", {}, {}, nullptr}), std::invalid_argument);
  EXPECT_EQ(SplitNames(" dp, ecms,,pmp "), (std::vector<std::string>{"dp", "ecms", "pmp"}));
}

TEST(Registry, DefaultSettingsHoldEveryTableOnceAndReadTomlBack) {
  ControllerSettings s = BuiltinControllers().DefaultSettings();
  EXPECT_EQ(s.Tables(),
            (std::vector<std::string>{"ecms", "shooting", "aecms", "pmp", "rule", "follower",
                                      "thermostat", "filter", "hysteresis", "cruise"}));
  s.LoadString("[shooting]\nupper = 5.0\n[ecms]\nshoot = false\n", "test.toml");
  EXPECT_EQ(s.Get<ShootingOptions>("shooting").upper, 5.0);
  EXPECT_FALSE(s.Get<EcmsOptions>("ecms").shoot);
  // What ToToml writes reads back to the same values (the registry serializes them).
  ControllerSettings t = BuiltinControllers().DefaultSettings();
  t.LoadString(s.ToToml(), "written.toml");
  EXPECT_EQ(t.ToJson("shooting"), s.ToJson("shooting"));
  EXPECT_EQ(t.ToJson("ecms")["shoot"], false);
  EXPECT_THROW(s.LoadString("[ecms]\nequivalence = 2\n", "bad.toml"), dpem::base::ConfigError);
  EXPECT_THROW(s.Get<EcmsOptions>("shooting"), std::logic_error);
  // A shared table has one set of values: ECMS and PMP shoot with the same bracket.
  s.Get<ShootingOptions>("shooting").lower = 5.0;
  EXPECT_NE(s.Validate().find("[shooting]"), std::string::npos) << s.Validate();
}

TEST(SocValue, IsTheSlopeOfTheInitialCostToGo) {
  // On a problem with a known cost-to-go: x_k+1 = x_k - u_k h, cost u_k^2, x_N = 0 free of charge
  // elsewhere: J_0(x) = x^2 / N, so -dJ_0/dx at x0 = -2 x0 / N.
  dp::Problem p;
  p.model = dp::MakeModel(1, 1, [](const dp::Stage& s, dp::SetView& v) {
    v.x_next(0) = v.x(0) - s.h * v.u(0);
    v.cost() = v.u(0).square();
  });
  p.grid = dp::StateGrid({dp::Axis::Uniform(-1.0, 2.0, 301)});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(-0.5, 0.5, 401))});
  p.num_stages = 10;
  p.terminal_cost = [](std::span<const double> x) { return 100.0 * x[0] * x[0]; };
  p.initial_state = Eigen::VectorXd::Constant(1, 0.6);
  dp::Options o;
  o.store_cost_to_go = true;
  o.num_threads = 1;
  const dp::Solution s = dp::Solve(p, o);
  ASSERT_TRUE(s.ok());
  // With the terminal weight 100 the exact J_0(x) = x^2 / (N + 1/100).
  const double exact = -2.0 * 0.6 / (10.0 + 0.01);
  EXPECT_NEAR(MarginalSocValue(p, s, 0, 0.05), exact, 0.01 * std::abs(exact));
  // No tables, no value.
  o.store_cost_to_go = false;
  EXPECT_TRUE(std::isnan(MarginalSocValue(p, dp::Solve(p, o), 0)));
}

}  // namespace
}  // namespace dpem::controllers
