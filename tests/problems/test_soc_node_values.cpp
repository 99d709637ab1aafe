// The SOC problems with a SOC-dependent battery (battery.model = "table") compute its OCV and
// resistances once per stage and state (dp::Model::PrepareNodes); the results are bitwise those
// of the same model computing them per state group itself (a caller that gives no node values).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>

#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/problems/power_split.hpp"
#include "dpem/problems/series_hev.hpp"

namespace dp = dpem::dp;
namespace models = dpem::models;
namespace pr = dpem::problems;

namespace {

// The model with its node values hidden: Evaluate then receives none.
class WithoutNodeValues final : public dp::Model {
 public:
  explicit WithoutNodeValues(std::shared_ptr<const dp::Model> inner) : inner_(std::move(inner)) {}
  int num_states() const override { return inner_->num_states(); }
  int num_inputs() const override { return inner_->num_inputs(); }
  std::vector<std::string> signal_names() const override { return inner_->signal_names(); }
  int num_stage_values() const override { return inner_->num_stage_values(); }
  void PrepareStage(const dp::Stage& s, const dp::InputSet& in, double* v) const override {
    inner_->PrepareStage(s, in, v);
  }
  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override { inner_->Evaluate(s, p); }
  bool InverseState(const dp::Stage& s, const dp::InputSet& in, const double* v, const double* xn,
                    double* const* x) const override {
    return inner_->InverseState(s, in, v, xn, x);
  }
  bool StateIncrement(const dp::Stage& s, const dp::InputSet& in, const double* v, double* inc,
                      double* cost, uint8_t* f) const override {
    return inner_->StateIncrement(s, in, v, inc, cost, f);
  }

 private:
  std::shared_ptr<const dp::Model> inner_;
};

std::filesystem::path ModuleTable() {
  return models::DataFile("components/battery_nimh6_module_ocv_r.csv");
}

// The parallel HEV with the reference data's NiMH module table, 40 modules in series.
pr::ParallelHevParams TableBatteryHev() {
  pr::ParallelHevParams params;
  params.battery.model = "table";
  params.battery.table = ModuleTable().string();
  params.battery.modules_in_series = 40;
  return params;
}

void ExpectIdentical(const dp::Solution& a, const dp::Solution& b) {
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.cost_to_go_initial, b.cost_to_go_initial);
  for (int k = 0; k < a.policy->num_stages(); ++k) {
    for (int64_t n = 0; n < a.policy->num_nodes(); ++n) {
      ASSERT_EQ(a.policy->Get(k, n), b.policy->Get(k, n)) << "stage " << k << " node " << n;
    }
  }
  EXPECT_TRUE(a.trajectory.states == b.trajectory.states);
  EXPECT_TRUE(a.trajectory.signals == b.trajectory.signals);
}

// With and without the node values, 1 and 2 threads, the boundary line and the scalar reference
// on request: one answer.
void CheckProblem(const dp::Problem& with, bool scalar_too) {
  ASSERT_EQ(with.model->num_node_values(), 3);
  dp::Problem without = with;
  without.model = std::make_shared<WithoutNodeValues>(with.model);
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLine}) {
    if (boundary == dp::Boundary::kLine && with.grid.dims() > 1) continue;
    dp::Options o;
    o.boundary = boundary;
    o.forward = dp::ForwardMode::kReoptimize;
    o.num_threads = 1;
    SCOPED_TRACE(dp::ToString(boundary));
    const dp::Solution reference = dp::Solve(without, o);
    ExpectIdentical(reference, dp::Solve(with, o));
    o.num_threads = 2;
    o.min_pairs_per_thread = 0;
    ExpectIdentical(reference, dp::Solve(with, o));
    if (scalar_too) {
      o.implementation = dp::Implementation::kScalar;
      ExpectIdentical(reference, dp::Solve(with, o));
    }
  }
}

}  // namespace

TEST(SocNodeValues, ParallelHevTableBatteryIsBitwiseUnchanged) {
  if (!std::filesystem::exists(ModuleTable())) GTEST_SKIP() << "reference data absent";
  pr::ParallelHevParams params = TableBatteryHev();
  const models::Cycle cycle = models::BuiltinCycle("ece15");
  CheckProblem(pr::ParallelHevProblem(params).Build(cycle, {101, 21}), true);
  params.engine_state = true;  // two states: the node values are the SOC's all the same
  CheckProblem(pr::ParallelHevProblem(params).Build(cycle, {51, 11}), false);
}

TEST(SocNodeValues, SeriesAndPowerSplitTableBatteriesAreBitwiseUnchanged) {
  if (!std::filesystem::exists(ModuleTable())) GTEST_SKIP() << "reference data absent";
  const models::Cycle cycle = models::BuiltinCycle("ece15");
  pr::SeriesHevParams series;
  series.battery.model = "table";
  series.battery.table = ModuleTable().string();
  series.battery.capacity_ah = 6.0;
  series.battery.modules_in_series = 80;
  series.battery.strings_in_parallel = 14;
  series.soc.final_min = 0.5;  // a short cycle: any final SOC in the window
  CheckProblem(pr::SeriesHevProblem(series).Build(cycle, {101, 21}), false);
  pr::PowerSplitParams split;
  split.battery.model = "table";
  split.battery.table = ModuleTable().string();
  split.battery.modules_in_series = 40;
  CheckProblem(pr::PowerSplitProblem(split).Build(models::BuiltinCycle("jp1015"), {101, 11}),
               false);
}

// The table battery's pairs are answered four at a time (problems/src/soc_group.cpp, in SIMD
// lanes) and, alone, one at a time (its scalar form): with current limits tight enough that
// neighbouring inputs differ in feasibility, each pair's answer must be the same bytes both ways.
TEST(SocNodeValues, TheTableBatteryAnswersAPairInAGroupAsItAnswersItAlone) {
  if (!std::filesystem::exists(ModuleTable())) GTEST_SKIP() << "reference data absent";
  pr::ParallelHevParams params = TableBatteryHev();
  params.battery.max_discharge_current = 40.0;
  params.battery.max_charge_current = 25.0;
  const dp::Problem p =
      pr::ParallelHevProblem(params).Build(models::BuiltinCycle("ece15"), {101, 61});
  const dp::Model& model = *p.model;
  const int64_t nu = p.inputs.num_combinations();
  const auto n = static_cast<std::size_t>(nu);
  std::vector<std::vector<double>> u(static_cast<std::size_t>(p.inputs.dims()),
                                     std::vector<double>(n));
  std::vector<const double*> u_all;
  for (int64_t c = 0; c < nu; ++c) {
    std::vector<double> values(u.size());
    p.inputs.CombinationValues(c, values.data());
    for (std::size_t j = 0; j < u.size(); ++j) u[j][static_cast<std::size_t>(c)] = values[j];
  }
  for (const auto& column : u) u_all.push_back(column.data());
  std::vector<int32_t> index(n);
  for (std::size_t c = 0; c < n; ++c) index[c] = static_cast<int32_t>(c);
  std::vector<double> stage_values(static_cast<std::size_t>(model.num_stage_values()) * n);
  int mixed_groups = 0;
  for (int k = 0; k < p.num_stages; k += 7) {
    const dp::Stage stage = p.StageAt(k);
    model.PrepareStage(stage, dp::InputSet{nu, u_all.data()}, stage_values.data());
    for (double soc : {0.45, 0.6, 0.71}) {
      // All inputs as one group of pairs.
      std::vector<double> x(n, soc), next(n), cost(n);
      std::vector<uint8_t> feasible(n, 1);
      const double* x_ptr = x.data();
      double* next_ptr = next.data();
      dp::PairSet all;
      all.size = nu;
      all.num_set_states = 1;
      all.num_set_inputs = nu;
      all.x = &x_ptr;
      all.u = u_all.data();
      all.input_index = index.data();
      all.stage_values = stage_values.data();
      all.stage_values_stride = nu;
      all.x_next = &next_ptr;
      all.cost = cost.data();
      all.feasible = feasible.data();
      model.Evaluate(stage, all);
      for (std::size_t g = 0; g + 4 <= n; g += 4) {
        const int on = feasible[g] + feasible[g + 1] + feasible[g + 2] + feasible[g + 3];
        mixed_groups += on > 0 && on < 4 ? 1 : 0;
      }
      // Each input alone.
      for (int64_t c = 0; c < nu; ++c) {
        const auto i = static_cast<std::size_t>(c);
        std::vector<const double*> u_one;
        for (const auto& column : u) u_one.push_back(column.data() + i);
        double one_next = 0.0, one_cost = 0.0;
        double* one_next_ptr = &one_next;
        uint8_t one_feasible = 1;
        dp::PairSet one = all;
        one.size = 1;
        one.num_set_inputs = 1;
        one.u = u_one.data();
        one.input_index = index.data() + i;
        one.x_next = &one_next_ptr;
        one.cost = &one_cost;
        one.feasible = &one_feasible;
        model.Evaluate(stage, one);
        ASSERT_EQ(one_feasible, feasible[i]) << "stage " << k << ", SOC " << soc << ", input " << c;
        if (one_feasible == 0) continue;
        ASSERT_EQ(std::memcmp(&one_next, &next[i], sizeof one_next), 0)
            << "stage " << k << ", SOC " << soc << ", input " << c;
        ASSERT_EQ(std::memcmp(&one_cost, &cost[i], sizeof one_cost), 0)
            << "stage " << k << ", SOC " << soc << ", input " << c;
      }
    }
  }
  EXPECT_GT(mixed_groups, 10);  // groups whose lanes differ: the lanes' order is tested
}
