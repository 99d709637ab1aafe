// The stochastic DP in the benchmark comparison: `sdp` runs through controllers::Compare like
// every other controller, and on its training cycle its SOC-corrected fuel lies between DP's and
// the rule-based controller's (issue 8).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "dpem/controllers/compare.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/problems/series_hev.hpp"
#include "dpem/sdp/compare_entry.hpp"

namespace ctl = dpem::controllers;
namespace models = dpem::models;
namespace pr = dpem::problems;
namespace sdp = dpem::sdp;

namespace {

struct NedcComparison {
  pr::ParallelHevProblem problem;
  models::Cycle cycle = models::BuiltinCycle("nedc");
  dpem::dp::Problem dp_problem = problem.Build(cycle, {});
  dpem::dp::Options options = [this] {
    dpem::dp::Options o = problem.DefaultOptions();
    o.num_threads = 1;
    return o;
  }();

  ctl::Comparison Run(const ctl::ControllerRegistry& registry) const {
    const ctl::ControllerContext context =
        ctl::MakeContext(problem, cycle, dp_problem, options, registry.DefaultSettings());
    return ctl::Compare(context, {"dp", "rule", "sdp"}, registry);
  }
};

}  // namespace

TEST(SdpCompare, OnItsTrainingCycleSdpLiesBetweenDpAndTheRuleBasedController) {
  const NedcComparison c;
  // No training cycles: the entry trains on the compared cycle.
  const ctl::Comparison r = c.Run(sdp::ControllersWithSdp());
  ASSERT_TRUE(r.AllCompleted()) << r.Table();
  const double dp = r.Find("dp")->summary.soc_corrected_fuel_kg;
  const double rule = r.Find("rule")->summary.soc_corrected_fuel_kg;
  const ctl::ComparedController* s = r.Find("sdp");
  ASSERT_NE(s, nullptr);
  // DP is optimal on its grid; allow its grid error (0.1 %, as the controllers' tests do).
  EXPECT_GT(s->summary.soc_corrected_fuel_kg, dp * (1.0 - 1e-3)) << r.Table();
  EXPECT_LT(s->summary.soc_corrected_fuel_kg, rule) << r.Table();
  EXPECT_GT(s->gap_to_dp_percent, -0.1);
  EXPECT_GT(s->setup_seconds, 0.0);
  EXPECT_NE(s->note.find("trained on the compared cycle"), std::string::npos) << s->note;
  // summary.json lists it with the keys of every controller.
  const nlohmann::json j = r.ToJson();
  bool listed = false;
  for (const nlohmann::json& e : j.at("controllers")) {
    if (e.at("name") == "sdp") {
      listed = true;
      EXPECT_TRUE(e.contains("gap_to_dp_percent"));
      EXPECT_TRUE(e.contains("soc_corrected_fuel_kg"));
    }
  }
  EXPECT_TRUE(listed);
}

TEST(SdpCompare, TrainedOnOtherCyclesItStillCompletesTheCycle) {
  const NedcComparison c;
  const ctl::Comparison r = c.Run(sdp::ControllersWithSdp(
      {models::BuiltinCycle("jp1015"), models::BuiltinCycle("eudc")}, "jp1015,eudc"));
  ASSERT_TRUE(r.AllCompleted()) << r.Table();
  const ctl::ComparedController* s = r.Find("sdp");
  ASSERT_NE(s, nullptr);
  EXPECT_NE(s->note.find("trained on jp1015,eudc"), std::string::npos) << s->note;
  // A causal controller cannot beat DP on its own cycle (beyond DP's grid error).
  EXPECT_GT(s->summary.soc_corrected_fuel_kg,
            r.Find("dp")->summary.soc_corrected_fuel_kg * (1.0 - 1e-3));
}

TEST(SdpCompare, TheEntryAppliesToTheParallelHevOnly) {
  const ctl::ControllerRegistry registry = sdp::ControllersWithSdp();
  const ctl::ControllerEntry* e = registry.Find("sdp");
  ASSERT_NE(e, nullptr);
  // By capability: the parallel drivetrain's trait, which the series HEV (a genset) lacks.
  const models::Cycle cycle = models::BuiltinCycle("ece15");
  const pr::ParallelHevProblem parallel;
  const pr::SeriesHevProblem series;
  const ctl::ProblemCapabilities p =
      ctl::ProblemCapabilities::Of(parallel, parallel.Build(cycle, {26, 11}));
  const ctl::ProblemCapabilities s =
      ctl::ProblemCapabilities::Of(series, series.Build(cycle, {26, 11}));
  EXPECT_TRUE(e->AppliesTo(p));
  EXPECT_FALSE(e->AppliesTo(s));
  EXPECT_NE(e->Missing(s).find("parallel_drivetrain"), std::string::npos) << e->Missing(s);
  EXPECT_NE(registry.Check({"dp", "sdp"}, s), "");
  EXPECT_EQ(registry.Check({"dp", "sdp"}, p), "");
}
