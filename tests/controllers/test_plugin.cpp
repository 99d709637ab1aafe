// A controller registered from outside controllers/: its own options, its own parameter table
// read from TOML and serialized into the details through the registry, what it needs of a problem,
// and one registration line. The reference: the same controller run directly through
// dp::Simulate gives the same figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "dpem/controllers/compare.hpp"
#include "dpem/problems/signals.hpp"
#include "parallel_fixture.hpp"

namespace dpem::controllers {
namespace {

// Holds the battery at a fixed power: among the feasible grid inputs, the one whose battery
// power comes closest.
struct ConstantPowerOptions {
  double battery_power = 0.0;  // W
};

class ConstantPower final : public dp::Controller {
 public:
  explicit ConstantPower(double power) : power_(power) {}
  std::string name() const override { return "constant-power"; }
  void Reset(const dp::Problem& problem) override {
    problem_ = &problem;
    const auto& names = problem.model->signal_names();
    signal_ = static_cast<int>(
        std::find(names.begin(), names.end(), problems::signals::kBatteryPower) - names.begin());
  }
  bool Decide(const dp::Stage& stage, std::span<const double> x, dp::StageEvaluator& evaluator,
              std::span<double> u) override {
    const dp::StageEvaluation& e = evaluator.EvaluateGrid(stage.k, x);
    int64_t best = -1;
    for (int64_t i = 0; i < e.size; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (!e.feasible[ui]) continue;
      const double gap = std::abs(e.signals[static_cast<std::size_t>(signal_)][ui] - power_);
      const double best_gap =
          best < 0
              ? INFINITY
              : std::abs(
                    e.signals[static_cast<std::size_t>(signal_)][static_cast<std::size_t>(best)] -
                    power_);
      if (gap < best_gap) best = i;
    }
    if (best < 0) return false;
    std::vector<double> values(static_cast<std::size_t>(problem_->inputs.dims()));
    problem_->inputs.CombinationValues(best, values.data());
    for (std::size_t j = 0; j < values.size(); ++j) u[j] = values[j];
    return true;
  }

 private:
  double power_;
  const dp::Problem* problem_ = nullptr;
  int signal_ = -1;
};

void DeclareConstantPower(dpem::base::ParameterSet& s, const std::string& t,
                          ConstantPowerOptions& o) {
  s.Section(t, "A test controller: the battery at a constant power.");
  s.Number(t + ".battery_power", &o.battery_power, -1e5, 1e5, "W", "Battery power held");
}

ControllerEntry ConstantPowerEntry() {
  ControllerEntry e;
  e.name = "constant-power";
  e.description = "the battery at a constant power";
  e.needs.soc = true;
  e.needs.signals = {problems::signals::kBatteryPower};
  e.sections = {MakeSection<ConstantPowerOptions>("constant_power", DeclareConstantPower)};
  e.prepare = [](const ControllerContext& c) {
    PreparedController p;
    const auto& o = c.settings.Get<ConstantPowerOptions>("constant_power");
    p.controller = std::make_unique<ConstantPower>(o.battery_power);
    p.details = c.settings.ToJson("constant_power");
    p.note = "test entry";
    return p;
  };
  return e;
}

TEST(Plugin, AControllerRegisteredOutsideTheLibraryRunsWithItsOwnTable) {
  ControllerRegistry r = BuiltinControllers();
  r.Add(ConstantPowerEntry());  // the one registration line
  const testing::ParallelCase c("ece15", {26, 11});
  EXPECT_EQ(r.NamesFor(c.Capabilities()).back(), "constant-power");
  ControllerSettings settings = r.DefaultSettings();
  EXPECT_NE(settings.ToToml().find("[constant_power]"), std::string::npos);
  settings.LoadString("[constant_power]\nbattery_power = 3000.0\n", "plugin.toml");
  const Comparison cmp = Compare(c.Context(settings), {"dp", "constant-power"}, r);
  const ComparedController& run = *cmp.Find("constant-power");
  ASSERT_TRUE(run.completed()) << run.summary.message;
  EXPECT_EQ(run.note, "test entry");
  EXPECT_EQ(run.details["battery_power"], 3000.0);
  // The same controller through dp::Simulate directly: the same fuel, bit for bit.
  ConstantPower direct(3000.0);
  const dp::SimulationResult sim = dp::Simulate(c.dp_problem, direct);
  ASSERT_EQ(sim.status, dp::Status::kOptimal);
  const problems::Summary s =
      problems::SummarizeSimulation(c.problem, c.cycle, c.dp_problem, sim, "constant-power");
  EXPECT_EQ(run.summary.fuel_kg, s.fuel_kg);
  EXPECT_EQ(run.summary.final_soc, s.final_soc);
  // Discharging at 3 kW ends lower than holding 0 W.
  ConstantPower zero(0.0);
  const dp::SimulationResult held = dp::Simulate(c.dp_problem, zero);
  ASSERT_EQ(held.status, dp::Status::kOptimal);
  EXPECT_LT(s.final_soc, held.trajectory.states(held.trajectory.num_stages(), 0));
  // A problem without a battery SOC is refused with what it lacks.
  ProblemCapabilities none = c.Capabilities();
  none.soc_state = -1;
  EXPECT_NE(r.Check({"constant-power"}, none).find("needs a battery SOC"), std::string::npos);
}

}  // namespace
}  // namespace dpem::controllers
