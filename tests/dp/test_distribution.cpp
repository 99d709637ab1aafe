// A solve over several processes (Options::distribution): the slabs, the refusals, and what
// every process does when the model fails on one, when the problem is infeasible or too large.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "distributed.hpp"
#include "dpem/dp.hpp"
#include "dpem/dp/distribution.hpp"

namespace dp = dpem::dp;

namespace {

// x0' = x0 + h u, x1' = x1 (x1 a parameter the grid spans), cost u^2 + x1; throws at stage
// `throw_stage` where x1 = 1 (the last nodes: the last process's slab).
class LineModel final : public dp::Model {
 public:
  explicit LineModel(int throw_stage = -1) : throw_stage_(throw_stage) {}
  int num_states() const override { return 2; }
  int num_inputs() const override { return 1; }
  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override {
    for (int64_t i = 0; i < p.size; ++i) {
      if (s.k == throw_stage_ && p.x[1][i] == 1.0) throw std::runtime_error("the model failed");
      p.x_next[0][i] = p.x[0][i] + s.h * p.u[0][i];
      p.x_next[1][i] = p.x[1][i];
      p.cost[i] = p.u[0][i] * p.u[0][i] + p.x[1][i];
    }
  }

 private:
  int throw_stage_;
};

dp::Problem Line(int throw_stage = -1, double final_lower = 0.5, int stages = 6) {
  dp::Problem p;
  p.model = std::make_shared<LineModel>(throw_stage);
  p.grid =
      dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 11), dp::Axis::Uniform(0.0, 1.0, 5)}, {"x", "p"});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(0.0, 0.1, 3))});
  p.num_stages = stages;
  p.final_lower = Eigen::Vector2d(final_lower, -INFINITY);
  p.final_upper = Eigen::Vector2d(INFINITY, INFINITY);
  p.initial_state = Eigen::Vector2d(0.2, 0.25);
  return p;
}

}  // namespace

TEST(Distribution, SlabsAreContiguousAndAsEvenAsWholeNodesAllow) {
  EXPECT_EQ(dp::NodeSlabs(10, 1), (std::vector<int64_t>{0, 10}));
  EXPECT_EQ(dp::NodeSlabs(10, 3), (std::vector<int64_t>{0, 4, 7, 10}));
  EXPECT_EQ(dp::NodeSlabs(55, 2), (std::vector<int64_t>{0, 28, 55}));
  EXPECT_EQ(dp::NodeSlabs(2, 3), (std::vector<int64_t>{0, 1, 2, 2}));  // a process may have none
  EXPECT_THROW(dp::NodeSlabs(10, 0), std::invalid_argument);
}

TEST(Distribution, TheSolveOfOneProcessIsKeptAndEveryNodeBelongsToOneSlab) {
  // x0 from 0.2 to at least 0.5 in 6 stages of at most 0.1: u = 0.05 at every stage is the
  // cheapest (a convex cost, a fixed total), 6 * 0.05^2 + 6 * 0.25 (p = 0.25 throughout).
  dp::Options o;
  o.forward = dp::ForwardMode::kReoptimize;
  const dp::Solution one = dp::testing::ExpectDistributedBitwise(Line(), o, {2, 3, 4, 7});
  ASSERT_TRUE(one.ok()) << one.message;
  EXPECT_NEAR(one.cost, 6 * 0.05 * 0.05 + 6 * 0.25, 1e-12);
}

TEST(Distribution, TheForwardRunGathersTheRowsOfManyStagesInBatches) {
  // 150 stages: the rows of a few stages are gathered at once, so the forward run crosses
  // batches, the last one short, for the policy and for the cost-to-go and level set.
  for (auto forward : {dp::ForwardMode::kReoptimize, dp::ForwardMode::kInterpolatePolicy}) {
    for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
      dp::Options o;
      o.forward = forward;
      o.boundary = boundary;
      SCOPED_TRACE(std::string(dp::ToString(forward)) + " " + dp::ToString(boundary));
      const dp::Problem p = Line(-1, 0.5, 150);
      EXPECT_TRUE(dp::testing::ExpectDistributedBitwise(p, o, {2, 3}).ok());
      const dp::testing::DistributedRun run = dp::testing::SolveOverProcesses(p, o, 2);
      // One gather per batch, of 4 stages here ((150 + 1) / (16 x 2 processes)), not per stage:
      // the policy of stages 0 .. 149 in 38 batches, or the J (and V) of stages 1 .. 148 that
      // the re-optimizing run reads before its last 2 stages, enumerated exactly, in 37.
      const auto& d = static_cast<const dp::testing::SharedMemoryDistribution&>(
          *run.solutions[0].options.distribution);
      const int64_t tables = (boundary == dp::Boundary::kLevelSet ? 2 : 1);
      const int64_t forward_gathers = forward == dp::ForwardMode::kReoptimize ? 37 * tables : 38;
      EXPECT_EQ(d.collectives, 150 + 2 + forward_gathers);
    }
  }
}

TEST(Distribution, AProcessHoldsItsSlabAndCountsWhatItReceives) {
  const dp::Problem p = Line();
  dp::Options o;
  o.forward = dp::ForwardMode::kInterpolatePolicy;
  o.exact_final_stages = 0;  // the run reads each stage's policy row once
  const dp::Solution one = dp::Solve(p, o);
  const dp::testing::DistributedRun run = dp::testing::SolveOverProcesses(p, o, 3);
  const int64_t nodes = 55, stages = 6;
  const std::vector<int64_t> slabs = {0, 19, 37, 55};
  for (int r = 0; r < 3; ++r) {
    const dp::Solution& s = run.solutions[static_cast<std::size_t>(r)];
    ASSERT_TRUE(s.ok()) << s.message;
    EXPECT_EQ(s.node_slabs, slabs);
    EXPECT_EQ(s.statistics.num_processes, 3);
    const int64_t others = nodes - (slabs[r + 1] - slabs[r]);
    // J_k of stages N-1 .. 0 (8 bytes) with the 3 counters of the 2 other processes, and the
    // forward run's policy row of every stage (3 inputs: 1 byte per node).
    EXPECT_EQ(s.statistics.exchange_bytes, stages * (others * 8 + 2 * 3 * 8) + stages * others * 1);
    // The policy of its slab only (1 byte per node and stage) and the same J tables as one
    // process, with the exchange's buffer (J of every node and 3 counters of each process) and
    // the forward run's batch of policy rows (of one stage, for 7 stages over 3 processes, and
    // its scratch).
    EXPECT_EQ(one.statistics.table_bytes - s.statistics.table_bytes,
              stages * others - (nodes + 3 * 3) * 8 - 2 * nodes);
  }
}

TEST(Distribution, AModelThatFailsOnOneProcessStopsEveryProcess) {
  dp::Options o;
  const dp::testing::DistributedRun run = dp::testing::SolveOverProcesses(Line(3), o, 3);
  for (int r = 0; r < 3; ++r) {
    ASSERT_TRUE(run.errors[static_cast<std::size_t>(r)]) << "process " << r << " went on";
    try {
      std::rethrow_exception(run.errors[static_cast<std::size_t>(r)]);
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      if (r == 2) {  // the slab where p = 1
        EXPECT_EQ(message, "the model failed");
      } else {
        EXPECT_EQ(message, "process " + std::to_string(r) +
                               " stopped at stage 3, where another process's evaluation failed");
      }
    }
  }
}

TEST(Distribution, EveryProcessGivesTheSameVerdictOnAnInfeasibleOrTooLargeProblem) {
  // x0 cannot rise from 0.2 to 0.9 by 6 * 0.1: no grid state of stage 0 reaches the box.
  dp::Options o;
  const dp::Solution one = dp::testing::ExpectDistributedBitwise(Line(-1, 0.9), o);
  EXPECT_EQ(one.status, dp::Status::kInfeasible);
  // The memory check, which one process alone could fail, is every process's.
  o.memory_limit_bytes = 1;
  const dp::testing::DistributedRun run = dp::testing::SolveOverProcesses(Line(), o, 2);
  for (const dp::Solution& s : run.solutions) EXPECT_EQ(s.status, dp::Status::kTooLarge);
}

TEST(Distribution, WhatOneProcessDoesAloneIsRefusedByName) {
  dp::Options o;
  o.distribution = std::make_shared<dp::testing::SharedMemoryDistribution>(
      std::make_shared<dp::testing::SharedMemoryHub>(1), 0);
  o.implementation = dp::Implementation::kScalar;
  EXPECT_NE(o.Validate().find("Options.distribution"), std::string::npos) << o.Validate();
  o.implementation = dp::Implementation::kSet;
  o.boundary = dp::Boundary::kLine;
  EXPECT_NE(o.Validate().find("Options.distribution"), std::string::npos) << o.Validate();
  o.boundary = dp::Boundary::kNone;
  o.checkpoint.path = "sweep.ckpt";
  EXPECT_NE(o.Validate().find("Options.checkpoint"), std::string::npos) << o.Validate();
  o.checkpoint.path.clear();
  EXPECT_EQ(o.Validate(), "");
}
