// The causal controllers of the book's other systems, each through `dpem compare`'s Compare on
// its ready-made problem: the frequency split of the battery-supercapacitor EV, the hysteresis of
// the flywheel hybrid, and constant-speed cruising of eco-driving. References: the problems' own
// baselines computed by other code (the supercapacitor unused; cruising by the exact force of the
// step's equation), the definition of each rule checked stage by stage, and DP no worse than any.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dpem/controllers/compare.hpp"
#include "dpem/controllers/cruise.hpp"
#include "dpem/controllers/hysteresis.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/problems/eco_driving.hpp"
#include "dpem/problems/flywheel_hybrid.hpp"
#include "dpem/problems/signals.hpp"
#include "dpem/problems/supercap_ev.hpp"

namespace dpem::controllers {
namespace {

namespace pr = problems;

struct Case {
  const pr::PowertrainProblem& problem;
  models::Cycle cycle;
  dp::Problem dp_problem;
  Comparison result;

  Case(const pr::PowertrainProblem& p, models::Cycle c, const std::vector<std::string>& names,
       const std::string& config = "")
      : problem(p), cycle(std::move(c)), dp_problem(p.Build(cycle, {})) {
    dp::Options options = p.DefaultOptions();
    options.num_threads = 1;
    ControllerSettings settings = BuiltinControllers().DefaultSettings();
    if (!config.empty()) settings.LoadString(config, "test.toml");
    const ControllerContext context = MakeContext(p, cycle, dp_problem, options, settings);
    result = Compare(context, names);
  }

  double Figure(const std::string& controller, const std::string& name) const {
    for (const pr::Figure& f : result.Find(controller)->summary.figures) {
      if (f.name == name) return f.value;
    }
    return NAN;
  }
};

TEST(BookControllers, TheDefaultsApplyByWhatEachProblemOffers) {
  const ControllerRegistry r = BuiltinControllers();
  const models::Cycle cycle = models::Ece15Cycle();
  auto names = [&](const pr::PowertrainProblem& p) {
    return r.NamesFor(ProblemCapabilities::Of(p, p.Build(cycle, {})));
  };
  EXPECT_EQ(names(pr::SupercapEvProblem()), (std::vector<std::string>{"dp", "filter"}));
  EXPECT_EQ(names(pr::FlywheelHybridProblem()), (std::vector<std::string>{"dp", "hysteresis"}));
  EXPECT_EQ(names(pr::EcoDrivingProblem()), (std::vector<std::string>{"dp", "cruise"}));
}

TEST(BookControllers, TheFilterShavesTheBatteryBetweenDpAndTheBatteryAlone) {
  const pr::SupercapEvProblem problem;
  const Case c(problem, models::Ece15Cycle(), {"dp", "filter"});
  const ComparedController& filter = *c.result.Find("filter");
  ASSERT_TRUE(filter.completed()) << filter.summary.message;
  ASSERT_TRUE(c.result.Find("dp")->completed());
  // The costs are the battery losses (J): DP <= the filter < the supercapacitor unused, which
  // the problem computes by its own run with the DC/DC off.
  const double dp_losses = c.Figure("dp", "battery_losses_kj");
  const double filter_losses = c.Figure("filter", "battery_losses_kj");
  const double alone = c.Figure("filter", "alone_losses_kj");
  EXPECT_NEAR(filter.summary.cost / 1e3, filter_losses, 1e-9 * filter_losses);
  EXPECT_LE(dp_losses, filter_losses * (1.0 + 1e-3));
  EXPECT_LT(filter_losses, 0.9 * alone) << "the filter should shave the battery's peaks";
  EXPECT_LT(c.Figure("filter", "battery_peak_current_a"),
            c.Figure("filter", "alone_peak_current_a"));
  EXPECT_TRUE(std::isfinite(filter.gap_to_dp_percent));
  // A slower filter leaves more to the store: the battery's peak current falls further.
  const Case slow(problem, models::Ece15Cycle(), {"filter"}, "[filter]\ntime_constant = 200.0\n");
  EXPECT_LE(slow.Figure("filter", "battery_peak_current_a"),
            c.Figure("filter", "battery_peak_current_a") + 1e-9);
  EXPECT_EQ(slow.result.Find("filter")->details["time_constant"], 200.0);
  EXPECT_NE(c.result.Table().find("battery losses kJ"), std::string::npos) << c.result.Table();
}

TEST(BookControllers, TheHysteresisSwitchesAtItsLevelsAndDpBeatsIt) {
  const pr::FlywheelHybridProblem problem;
  const Case c(problem, models::Ece15Cycle(), {"dp", "hysteresis"});
  const ComparedController& h = *c.result.Find("hysteresis");
  ASSERT_TRUE(h.completed()) << h.summary.message;
  ASSERT_TRUE(c.result.Find("dp")->completed());
  // The rule, stage by stage: on below the on level, off above the off level, otherwise as
  // before (unless the chosen state is infeasible, which this cycle never makes it).
  const double on = h.details["store_on"], off = h.details["store_off"];
  ASSERT_LT(on, off);
  const dp::Trajectory& t = h.trajectory;
  const int engine = t.SignalIndex(pr::signals::kEngineOn);
  bool running = false;
  int switches = 0;
  for (int k = 0; k < t.num_stages(); ++k) {
    const double x = t.states(k, 0);
    const bool was = running;
    if (x < on) running = true;
    if (x > off) running = false;
    EXPECT_EQ(t.signals(k, engine) > 0.5, running) << "stage " << k << ", speed " << x;
    switches += running != was ? 1 : 0;
  }
  EXPECT_GE(switches, 1);
  // DP is optimal on its grid: no worse than the rule once the final energies are valued.
  EXPECT_GE(h.gap_to_dp_percent, -0.5);
  EXPECT_GT(c.result.store_value_per_unit, 0.0) << "energy in the flywheel saves fuel";
}

TEST(BookControllers, CruisingMatchesTheProblemsConstantSpeedBaseline) {
  const pr::EcoDrivingProblem problem;
  const models::Cycle cycle = models::Ece15Cycle();
  const Case c(problem, cycle, {"dp", "cruise"});
  const ComparedController& cruise = *c.result.Find("cruise");
  ASSERT_TRUE(cruise.completed()) << cruise.summary.message;
  ASSERT_TRUE(c.result.Find("dp")->completed());
  const dp::Trajectory& t = cruise.trajectory;
  const double arrival = t.states(t.num_stages(), 1);
  // Aimed at 0.9 of the 30 s window that ends at the cycle's duration.
  EXPECT_NEAR(arrival, cycle.Duration() - 3.0, 0.05);
  // The problem's baseline solves each step's equation for the force; the controller bisects
  // the model itself: the same speed and energy.
  const pr::EcoDrivingResult base = problem.ConstantSpeedBaseline(cycle, arrival);
  EXPECT_NEAR(cruise.details["cruise_speed_kmh"].get<double>(), base.cruise_speed * 3.6, 1e-3);
  EXPECT_NEAR(cruise.summary.cost / 1e3, base.energy_kj, 1e-4 * base.energy_kj);
  EXPECT_GE(cruise.gap_to_dp_percent, -1.0);
  EXPECT_TRUE(cruise.summary.final_state_in_box);
}

}  // namespace
}  // namespace dpem::controllers
