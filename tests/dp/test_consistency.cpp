// The set and scalar implementations, and 1 and 2 threads, give identical results.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

#include "bitwise.hpp"
#include "distributed.hpp"
#include "dpem/dp.hpp"
#include "final_state_problems.hpp"

namespace dp = dpem::dp;

namespace {

// A nonlinear 2-state, 2-input problem with a split model, stage-dependent exogenous values,
// infeasible pairs and ties, so that every code path of the sweep is exercised.
class TwoTankModel final : public dp::Model {
 public:
  int num_states() const override { return 2; }
  int num_inputs() const override { return 2; }
  std::vector<std::string> signal_names() const override { return {"flow"}; }
  int num_stage_values() const override { return 1; }
  void PrepareStage(const dp::Stage& s, const dp::InputSet& in, double* values) const override {
    for (int64_t i = 0; i < in.size; ++i) values[i] = s.w[0] * std::sqrt(in.u[0][i] + 1.0);
  }
  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override {
    for (int64_t i = 0; i < p.size; ++i) {
      const double flow = p.stage_value(0, i);
      const double x0 = p.x[0][i], x1 = p.x[1][i];
      p.x_next[0][i] = x0 + s.h * (flow - 0.3 * std::sqrt(std::max(x0, 0.0)));
      p.x_next[1][i] = x1 + s.h * (0.3 * std::sqrt(std::max(x0, 0.0)) - 0.2 * p.u[1][i]);
      // Rounded to create exact ties between inputs.
      p.cost[i] =
          std::round(4.0 * (p.u[0][i] + 0.5 * p.u[1][i] * p.u[1][i] + (x1 - 0.5) * (x1 - 0.5))) /
          4.0;
      if (p.u[0][i] > 0.8 && x0 > 0.8) p.feasible[i] = 0;
      if (p.signals) p.signals[0][i] = flow;
    }
  }
};

// TwoTankModel with its state-only part, the outflow 0.3 sqrt(x0), in Model::PrepareNodes when
// `hook` is set (the same expression, read back per group): results must be bitwise those of the
// per-pair model.
//
// With `group_states` the model also reads its states once per group (PairSet::group_state) and
// says so (reads_pair_states() false): the backward sweep then passes x = null, counted in
// null_state_calls.
class NodeTankModel final : public dp::Model {
 public:
  explicit NodeTankModel(bool hook, bool group_states = false)
      : hook_(hook), group_states_(group_states) {}
  bool reads_pair_states() const override { return !group_states_; }
  int num_states() const override { return 2; }
  int num_inputs() const override { return 2; }
  std::vector<std::string> signal_names() const override { return inner_.signal_names(); }
  int num_stage_values() const override { return 1; }
  void PrepareStage(const dp::Stage& s, const dp::InputSet& in, double* values) const override {
    inner_.PrepareStage(s, in, values);
  }
  int num_node_values() const override { return hook_ ? 1 : 0; }
  void PrepareNodes(const dp::Stage&, const dp::StateSet& states,
                    double* node_values) const override {
    prepared_states += states.size;
    for (int64_t s = 0; s < states.size; ++s) node_values[s] = Outflow(states.x[0][s]);
  }
  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override {
    if (p.x == nullptr) ++null_state_calls;
    for (int64_t i = 0; i < p.size; ++i) {
      const double flow = p.stage_value(0, i);
      const int64_t group = i / p.num_set_inputs;
      const double x0 = group_states_ ? p.group_state(0, group) : p.x[0][i];
      const double x1 = group_states_ ? p.group_state(1, group) : p.x[1][i];
      const double out = hook_ ? p.node_value(0, group) : Outflow(x0);
      p.x_next[0][i] = x0 + s.h * (flow - out);
      p.x_next[1][i] = x1 + s.h * (out - 0.2 * p.u[1][i]);
      p.cost[i] =
          std::round(4.0 * (p.u[0][i] + 0.5 * p.u[1][i] * p.u[1][i] + (x1 - 0.5) * (x1 - 0.5))) /
          4.0;
      if (p.u[0][i] > 0.8 && x0 > 0.8) p.feasible[i] = 0;
      if (p.signals) p.signals[0][i] = flow;
    }
  }
  mutable std::atomic<int64_t> prepared_states{0};  // by PrepareNodes, from any thread
  mutable std::atomic<int64_t> null_state_calls{0};

 private:
  static double Outflow(double x0) { return 0.3 * std::sqrt(std::max(x0, 0.0)); }
  bool hook_;
  bool group_states_;
  TwoTankModel inner_;
};

// A state of charge whose discharge depends on the SOC (an efficiency (1 + (x - 0.5)^2), say):
// x_k+1 = x_k - h (d_k - u_k) e(x_k) / Q, cost u^2, on a uniform axis so that the one-state fast
// path applies; e(x) in Model::PrepareNodes when `hook` is set.
class NodeSocModel final : public dp::Model {
 public:
  explicit NodeSocModel(bool hook) : hook_(hook) {}
  int num_states() const override { return 1; }
  int num_inputs() const override { return 1; }
  int num_node_values() const override { return hook_ ? 1 : 0; }
  void PrepareNodes(const dp::Stage&, const dp::StateSet& states,
                    double* node_values) const override {
    prepared_states += states.size;
    for (int64_t s = 0; s < states.size; ++s) node_values[s] = Factor(states.x[0][s]);
  }
  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override {
    for (int64_t i = 0; i < p.size; ++i) {
      const double e = hook_ ? p.node_value(0, i / p.num_set_inputs) : Factor(p.x[0][i]);
      p.x_next[0][i] = p.x[0][i] - s.h * (s.w[0] - p.u[0][i]) * e;
      p.cost[i] = p.u[0][i] * p.u[0][i];
    }
  }
  mutable std::atomic<int64_t> prepared_states{0};

 private:
  static double Factor(double x) { return (1.0 + (x - 0.5) * (x - 0.5)) / 20.0; }
  bool hook_;
};

dp::Problem NodeSoc(bool hook) {
  dp::testing::SocProblem soc;
  soc.box_width = 0.05;
  dp::Problem p = soc.Make(41);
  p.model = std::make_shared<NodeSocModel>(hook);
  return p;
}

dp::Problem TwoTanks() {
  dp::Problem p;
  p.model = std::make_shared<TwoTankModel>();
  p.grid =
      dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 41), dp::Axis::Points({0.0, 0.1, 0.3, 0.6, 1.0})},
                    {"level1", "level2"});
  p.inputs = dp::InputGrid({dp::Input::Continuous("valve", dp::Axis::Uniform(0.0, 1.0, 11)),
                            dp::Input::Discrete("pump", {0.0, 1.0, 2.0})});
  p.num_stages = 12;
  p.h = 0.5;
  p.exogenous = dp::ExogenousTable(12, 1);
  for (int k = 0; k < 12; ++k) p.exogenous(k, 0) = 0.1 + 0.02 * (k % 4);
  p.final_lower = Eigen::Vector2d(0.2, 0.0);
  p.final_upper = Eigen::Vector2d(0.8, 1.0);
  p.initial_state = Eigen::Vector2d(0.37, 0.42);
  return p;
}

void ExpectIdentical(const dp::Solution& a, const dp::Solution& b) {
  ASSERT_TRUE(a.ok()) << a.message;
  ASSERT_TRUE(b.ok()) << b.message;
  ASSERT_TRUE(a.cost_to_go && b.cost_to_go);
  EXPECT_EQ(a.cost_to_go->values, b.cost_to_go->values);
  for (int k = 0; k < a.policy->num_stages(); ++k) {
    for (int64_t n = 0; n < a.policy->num_nodes(); ++n) {
      ASSERT_EQ(a.policy->Get(k, n), b.policy->Get(k, n)) << "stage " << k << " node " << n;
    }
  }
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.cost_to_go_initial, b.cost_to_go_initial);
  EXPECT_TRUE(a.trajectory.states == b.trajectory.states);
  EXPECT_TRUE(a.trajectory.inputs == b.trajectory.inputs);
}

// Calls f with the options of every implementation, thread count, block size and boundary method
// of the sweep (the cost-to-go stored and the re-optimizing forward run, for ExpectIdentical).
template <typename F>
void ForEachSweepVariant(F&& f) {
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
    for (auto implementation : {dp::Implementation::kSet, dp::Implementation::kScalar}) {
      for (int threads : {1, 2}) {
        for (int64_t block : {1, 33, 8192}) {
          dp::Options o;
          o.store_cost_to_go = true;
          o.boundary = boundary;
          o.implementation = implementation;
          o.num_threads = threads;
          o.min_pairs_per_thread = 0;
          o.block_pairs = block;
          o.forward = dp::ForwardMode::kReoptimize;
          SCOPED_TRACE(std::string(dp::ToString(boundary)) + " " + dp::ToString(implementation) +
                       " threads " + std::to_string(threads) + " block " + std::to_string(block));
          f(o);
        }
      }
    }
  }
}

}  // namespace

TEST(Consistency, SetAndScalarAreIdentical) {
  for (auto interpolation : {dp::Interpolation::kLinear, dp::Interpolation::kNearest}) {
    dp::Options set, scalar;
    set.store_cost_to_go = scalar.store_cost_to_go = true;
    set.interpolation = scalar.interpolation = interpolation;
    scalar.implementation = dp::Implementation::kScalar;
    ExpectIdentical(dp::Solve(TwoTanks(), set), dp::Solve(TwoTanks(), scalar));
  }
}

TEST(Consistency, OneAndTwoThreadsAreIdentical) {
  for (int64_t block : {1, 33, 8192}) {  // blocks of one state, odd sizes, whole grid
    dp::Options one, two;
    one.store_cost_to_go = two.store_cost_to_go = true;
    one.num_threads = 1;
    two.num_threads = 2;
    two.min_pairs_per_thread = 0;  // two threads even on this small problem
    one.block_pairs = two.block_pairs = block;
    ExpectIdentical(dp::Solve(TwoTanks(), one), dp::Solve(TwoTanks(), two));
  }
}

TEST(Consistency, SignalsAreRecorded) {
  const dp::Solution s = dp::Solve(TwoTanks());
  ASSERT_TRUE(s.ok()) << s.message;
  const Eigen::VectorXd flow = s.trajectory.Column("flow");
  ASSERT_EQ(flow.size(), 12);
  // flow = w_k sqrt(valve + 1), from the recorded valve input.
  for (int k = 0; k < 12; ++k) {
    const double w = 0.1 + 0.02 * (k % 4);
    EXPECT_DOUBLE_EQ(flow(k), w * std::sqrt(s.trajectory.inputs(k, 0) + 1.0));
  }
  // The recorded stage costs add up to the reported cost (no terminal cost here).
  EXPECT_DOUBLE_EQ(s.trajectory.stage_cost.sum(), s.cost);
  EXPECT_TRUE(s.final_state_in_box);
}

TEST(Consistency, StoredTablesAgreeWithTheInitialCostToGo) {
  dp::Options o;
  o.store_cost_to_go = true;
  o.forward = dp::ForwardMode::kInterpolatePolicy;  // the policy alone needs no stored tables
  const dp::Solution with = dp::Solve(TwoTanks(), o);
  o.store_cost_to_go = false;
  const dp::Solution without = dp::Solve(TwoTanks(), o);
  EXPECT_EQ(with.cost_to_go_initial, without.cost_to_go_initial);
  EXPECT_FALSE(without.cost_to_go);
  EXPECT_LT(without.statistics.table_bytes, with.statistics.table_bytes);
}

namespace {

// Solves `problem` with every variant of the rules (each of `boundaries`, linear and nearest,
// +inf and a penalty; the cost-to-go stored, the re-optimizing forward run) and holds the fast
// paths to the general code and to two threads over many small chunks.
void ExpectEveryRuleBitwise(const dp::Problem& problem,
                            std::initializer_list<dp::Boundary> boundaries) {
  for (auto boundary : boundaries) {
    for (auto interpolation : {dp::Interpolation::kLinear, dp::Interpolation::kNearest}) {
      for (double infeasible : {static_cast<double>(INFINITY), 50.0}) {
        SCOPED_TRACE(std::string(dp::ToString(boundary)) + " " + dp::ToString(interpolation) + " " +
                     std::to_string(infeasible));
        dp::Options fast;
        fast.boundary = boundary;
        fast.interpolation = interpolation;
        fast.infeasible_cost = infeasible;
        fast.store_cost_to_go = true;
        fast.forward = dp::ForwardMode::kReoptimize;
        const dp::Solution a = dp::testing::ExpectFastPathBitwise(problem, fast);
        EXPECT_TRUE(a.ok()) << a.message;
      }
    }
  }
}

// The SOC problem on 41 points with a tighter bound at half time.
dp::Problem BoundedSocProblem(bool offers_increment) {
  dp::testing::SocProblem soc;
  soc.box_width = 0.05;  // wide enough for the plain method on 41 points
  soc.offers_increment = offers_increment;
  dp::Problem p = soc.Make(41);
  p.state_upper = Eigen::MatrixXd::Constant(soc.stages + 1, 1, 0.8);
  p.state_upper(soc.stages / 2, 0) = 0.62;
  return p;
}

}  // namespace

TEST(Consistency, FastPathEqualsTheGeneralCodeBitwise) {
  // One state on a uniform axis takes the specialized kernels; fast_paths = false the general
  // code. Every variant of the rules, per-stage bounds. With a shift model
  // (Model::StateIncrement), the fast paths compute the next states themselves: the 1-state
  // kernel, and with the level set the discrete-shift path (no labels); at the stages it does not
  // offer them, the level set takes the one-state level-set kernel.
  for (bool shift : {false, true}) {
    SCOPED_TRACE(shift ? "shift" : "evaluated");
    ExpectEveryRuleBitwise(BoundedSocProblem(shift),
                           {dp::Boundary::kNone, dp::Boundary::kLine, dp::Boundary::kLevelSet});
  }
}

namespace {

// x_next = x + u with the states, inputs and sums binary fractions (steps of 1/8): every next
// state lies exactly on a node, so the interpolation's other corner has weight 0, and at the
// edge of the feasible set that corner's cost-to-go is +inf (its product with the weight, NaN).
class OnTheNodesModel final : public dp::Model {
 public:
  int num_states() const override { return 1; }
  int num_inputs() const override { return 1; }
  void Evaluate(const dp::Stage&, const dp::PairSet& p) const override {
    for (int64_t i = 0; i < p.size; ++i) {
      p.x_next[0][i] = p.x[0][i] + p.u[0][i];
      p.cost[i] = (p.u[0][i] - 0.25) * (p.u[0][i] - 0.25);
    }
  }
};

}  // namespace

// The kernels leave a corner's weight untested only where the tables are finite; with +inf in
// them, a node whose every input lands on the last feasible node is feasible, as in the general
// code (the +50 penalty runs the untested variant).
TEST(Consistency, AnInfiniteCornerOfZeroWeightStaysOutOfTheFastPath) {
  dp::Problem p;
  p.model = std::make_shared<OnTheNodesModel>();
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, 9)}, {"x"});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(-0.25, 0.25, 5))});
  p.num_stages = 4;
  p.h = 1.0;
  p.final_lower = Eigen::VectorXd::Constant(1, 0.5);
  p.final_upper = Eigen::VectorXd::Constant(1, 0.5);
  p.initial_state = Eigen::VectorXd::Constant(1, 1.0);
  for (double infeasible : {static_cast<double>(INFINITY), 50.0}) {
    SCOPED_TRACE(infeasible);
    dp::Options fast;
    fast.infeasible_cost = infeasible;
    fast.store_cost_to_go = true;
    fast.forward = dp::ForwardMode::kReoptimize;
    const dp::Solution a = dp::testing::ExpectFastPathBitwise(p, fast);
    ASSERT_TRUE(a.ok()) << a.message;
    // From x = 1 (node 8) at stage 2, u = -0.25 is the one input to a finite node of J_3, its
    // last, 0.75; then u = -0.25 to 0.5: (-0.25 - 0.25)^2 twice.
    EXPECT_EQ(a.cost_to_go->stage(2)[8], 0.5);
  }
}

namespace {

// x_next = x + u, cost u^2 (the QuadraticTransfer problem), offering its increments: next to the
// lower boundary line, a node's cheapest pairs are its lowest, whose cells touch the line.
class TransferShiftModel final : public dp::Model {
 public:
  int num_states() const override { return 1; }
  int num_inputs() const override { return 1; }
  void Evaluate(const dp::Stage&, const dp::PairSet& p) const override {
    for (int64_t i = 0; i < p.size; ++i) {
      p.x_next[0][i] = p.x[0][i] + p.u[0][i];
      p.cost[i] = p.u[0][i] * p.u[0][i];
    }
  }
  bool StateIncrement(const dp::Stage&, const dp::InputSet& inputs, const double*,
                      double* increment, double* cost, uint8_t* feasible) const override {
    for (int64_t c = 0; c < inputs.size; ++c) {
      increment[c] = inputs.u[0][c];
      cost[c] = inputs.u[0][c] * inputs.u[0][c];
      feasible[c] = 1;
    }
    return true;
  }
};

}  // namespace

// The 1-state kernel leaves out the boundary line's tests at a node only where none of its pairs'
// cells can touch a line. Grids of every size from 12 to 40 points put the lines at every place
// in a cell, and short increments (a few cells) put many nodes' pairs just beside a line.
TEST(Consistency, TheLineKernelIsLeftOutOnlyWhereNoPairTouchesALine) {
  for (int points = 12; points <= 40; ++points) {
    SCOPED_TRACE(points);
    dp::testing::QuadraticTransfer q;
    q.u_max = 0.15;
    q.input_points = 31;
    dp::Problem p = q.Make(points);
    p.model = std::make_shared<TransferShiftModel>();
    dp::Options fast;
    fast.boundary = dp::Boundary::kLine;
    fast.store_cost_to_go = true;
    fast.forward = dp::ForwardMode::kReoptimize;
    const dp::Solution a = dp::testing::ExpectFastPathBitwise(p, fast);
    EXPECT_TRUE(a.ok()) << a.message;
  }
}

TEST(Consistency, OneStateOnAnUnevenAxisTakesTheNdKernelBitwise) {
  // A non-uniform axis is not the 1-state kernels': the N-dimensional kernel serves it.
  dp::Problem p = BoundedSocProblem(false);
  std::vector<double> points;
  for (int n = 0; n < 41; ++n) {
    const double r = n / 40.0;
    points.push_back(0.3 + 0.5 * r * (0.5 + 0.5 * r));  // finer toward the lower end
  }
  p.grid = dp::StateGrid({dp::Axis::Points(points)}, {"soc"});
  ExpectEveryRuleBitwise(p, {dp::Boundary::kNone, dp::Boundary::kLevelSet});
}

TEST(Consistency, AShiftModelIsNotEvaluatedWhereItOffersItsIncrements) {
  // Where the model offers its increments the backward sweep does not call Evaluate: at a third
  // of the stages it does not offer them, and the last stage (toward the terminal cost) and the
  // forward run always evaluate.
  dp::testing::SocProblem soc;
  soc.box_width = 0.05;
  // The same with the level set, whose shift stages take the discrete-shift path.
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
    SCOPED_TRACE(dp::ToString(boundary));
    auto evaluated = [&](bool shift) {
      soc.offers_increment = shift;
      const dp::Problem p = soc.Make(41);
      dp::Options o;
      o.num_threads = 1;
      o.boundary = boundary;
      EXPECT_TRUE(dp::Solve(p, o).ok());
      return static_cast<const dp::testing::SocModel&>(*p.model).evaluated_pairs.load();
    };
    const int64_t all = evaluated(false), some = evaluated(true);
    const int64_t per_stage = 41 * soc.input_points;
    const int64_t offered = (soc.stages - 1) - (soc.stages - 1 + 2) / 3;  // k = 0..N-2, k % 3 != 0
    EXPECT_EQ(all - some, offered * per_stage);
  }
}

TEST(Consistency, NodeValuesGiveTheResultsOfPerPairWorkBitwise) {
  // The state-only part once per stage and state (Model::PrepareNodes) against the same
  // expression per pair: every implementation, thread count, block size and boundary method.
  auto two_tanks = [](bool hook) {
    dp::Problem p = TwoTanks();
    p.model = std::make_shared<NodeTankModel>(hook);
    return p;
  };
  ForEachSweepVariant([&](const dp::Options& o) {
    ExpectIdentical(dp::Solve(two_tanks(false), o), dp::Solve(two_tanks(true), o));
  });
  // One state on a uniform axis (the fast path), with and without it, and the boundary line.
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLine, dp::Boundary::kLevelSet}) {
    for (bool fast : {true, false}) {
      for (int threads : {1, 2}) {
        dp::Options o;
        o.store_cost_to_go = true;
        o.boundary = boundary;
        o.fast_paths = fast;
        o.num_threads = threads;
        o.min_pairs_per_thread = 0;
        o.block_pairs = 500;
        o.forward = dp::ForwardMode::kReoptimize;
        SCOPED_TRACE(std::string(dp::ToString(boundary)) + (fast ? " fast" : " general") +
                     " threads " + std::to_string(threads));
        const dp::Solution without = dp::Solve(NodeSoc(false), o);
        ExpectIdentical(without, dp::Solve(NodeSoc(true), o));
        dp::Options scalar = o;
        scalar.implementation = dp::Implementation::kScalar;
        ExpectIdentical(without, dp::Solve(NodeSoc(true), scalar));
      }
    }
  }
}

TEST(Consistency, GroupStatesGiveTheResultsOfPairStatesBitwise) {
  // A model that reads its states once per group, and says so, gets no per-pair states from the
  // backward sweep (and its states from every other caller): the results are bitwise those of
  // the same model reading x per pair, on every implementation, thread count, block size and
  // boundary method, with and without node values.
  for (bool hook : {false, true}) {
    SCOPED_TRACE(hook ? "node values" : "no node values");
    ForEachSweepVariant([&](const dp::Options& o) {
      dp::Problem per_pair = TwoTanks(), per_group = TwoTanks();
      per_pair.model = std::make_shared<NodeTankModel>(hook, false);
      auto group_model = std::make_shared<NodeTankModel>(hook, true);
      per_group.model = group_model;
      ExpectIdentical(dp::Solve(per_pair, o), dp::Solve(per_group, o));
      // The set implementation's sweep is where the per-pair states are left out.
      if (o.implementation == dp::Implementation::kSet) {
        EXPECT_GT(group_model->null_state_calls.load(), 0);
      } else {
        EXPECT_EQ(group_model->null_state_calls.load(), 0);
      }
    });
  }
}

TEST(Consistency, NodeValuesArePreparedOncePerStageAndState) {
  // The backward sweep prepares every node of every stage once, in blocks; the forward run
  // (interpolating the policy) twice per stage at the state it reaches: the policy's check of its
  // input, and the step.
  const dp::Problem p = NodeSoc(true);
  dp::Options o;
  o.num_threads = 2;
  o.min_pairs_per_thread = 0;
  o.block_pairs = 7 * p.inputs.num_combinations();  // blocks of 7 states: 41 = 5 x 7 + 6
  o.forward = dp::ForwardMode::kInterpolatePolicy;
  o.exact_final_stages = 0;
  const dp::Solution s = dp::Solve(p, o);
  ASSERT_TRUE(s.ok()) << s.message;
  const auto& model = static_cast<const NodeSocModel&>(*p.model);
  EXPECT_EQ(model.prepared_states.load(), p.num_stages * 41 + 2 * p.num_stages);
}

namespace {

// An n-state problem (2 to 4 states) for the N-dimensional fast path: coupled dynamics with
// next states off and on the nodes (input 0 at 0 leaves state 0 on its node), rounded costs for
// exact ties, an infeasible region, pairs broken by NaN and by an infinite cost, optionally a
// discrete last state (a mode) whose next value is the discrete input.
class CoupledModel final : public dp::Model {
 public:
  CoupledModel(int states, bool discrete_mode) : n_(states), mode_(discrete_mode) {}
  int num_states() const override { return n_; }
  int num_inputs() const override { return 2; }
  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override {
    for (int64_t i = 0; i < p.size; ++i) {
      const double u0 = p.u[0][i], u1 = p.u[1][i];
      const int continuous = mode_ ? n_ - 1 : n_;
      for (int d = 0; d < continuous; ++d) {
        const double x = p.x[d][i];
        const double coupling = d == 0 ? 0.0 : 0.25 * (p.x[d - 1][i] - x);
        p.x_next[d][i] =
            x + s.h * ((d == 0 ? u0 : 0.3 * (u0 - 0.5) + coupling) - (d == 0 ? 0.0 : 0.1 * u1));
      }
      double c = u0 * u0 + 0.25 * u1 + s.w[0] * (p.x[0][i] - 0.4) * (p.x[0][i] - 0.4);
      if (mode_) {
        p.x_next[n_ - 1][i] = u1;
        c += p.x[n_ - 1][i] != u1 ? 0.5 : 0.0;  // a mode change
      }
      p.cost[i] = std::round(8.0 * c) / 8.0;
      if (u0 > 0.7 && p.x[0][i] > 0.75) p.feasible[i] = 0;
      if (u0 > 0.9 && p.x[1][i] < 0.1) p.x_next[1][i] = NAN;
      if (u0 == 0.0 && u1 == 2.0 && p.x[0][i] > 0.9) p.cost[i] = INFINITY;
    }
  }

 private:
  int n_;
  bool mode_;
};

dp::Problem Coupled(int states, bool uniform, bool discrete_mode) {
  dp::Problem p;
  p.model = std::make_shared<CoupledModel>(states, discrete_mode);
  std::vector<dp::Axis> axes;
  const int nodes[] = {13, 9, 7, 5};
  for (int d = 0; d < states; ++d) {
    if (discrete_mode && d == states - 1) {
      axes.push_back(dp::Axis::Discrete({0.0, 1.0, 2.0}));
    } else if (uniform || d == 1) {
      axes.push_back(dp::Axis::Uniform(0.0, 1.0, nodes[d]));
    } else {
      std::vector<double> points;
      for (int j = 0; j < nodes[d]; ++j) {
        const double f = static_cast<double>(j) / (nodes[d] - 1);
        points.push_back(f * f * (3.0 - 2.0 * f));  // denser at both ends
      }
      axes.push_back(dp::Axis::Points(points));
    }
  }
  p.grid = dp::StateGrid(axes);
  p.inputs = dp::InputGrid({dp::Input::Continuous("u0", dp::Axis::Uniform(0.0, 1.0, 9)),
                            dp::Input::Discrete("u1", {0.0, 1.0, 2.0})});
  p.num_stages = 10;
  p.h = 0.1;
  p.exogenous = dp::ExogenousTable(10, 1);
  for (int k = 0; k < 10; ++k) p.exogenous(k, 0) = 1.0 + 0.5 * (k % 3);
  p.final_lower = Eigen::VectorXd::Constant(states, -INFINITY);
  p.final_upper = Eigen::VectorXd::Constant(states, INFINITY);
  p.final_lower(0) = 0.55;
  p.final_upper(0) = 0.65;
  p.state_lower = Eigen::MatrixXd::Constant(11, states, -INFINITY);
  p.state_upper = Eigen::MatrixXd::Constant(11, states, INFINITY);
  p.state_upper(5, 0) = 0.7;  // a per-stage bound
  p.state_lower(3, 1) = 0.05;
  p.initial_state = Eigen::VectorXd::Constant(states, 0.3);
  if (discrete_mode) p.initial_state(states - 1) = 1.0;
  return p;
}

}  // namespace

TEST(Consistency, NdFastPathEqualsTheGeneralCodeBitwise) {
  int checked = 0, variants = 0;
#if defined(__SANITIZE_ADDRESS__)
  const int state_counts[] = {2, 3};  // 4 states take most of a minute; the release build runs it
#else
  const int state_counts[] = {2, 3, 4};
#endif
  for (int states : state_counts) {
    for (bool uniform : {true, false}) {
      for (bool mode : {false, true}) {
        for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
          for (auto interpolation : {dp::Interpolation::kLinear, dp::Interpolation::kNearest}) {
            for (double infeasible : {static_cast<double>(INFINITY), 40.0}) {
              const dp::Problem p = Coupled(states, uniform, mode);
              dp::Options fast;
              fast.boundary = boundary;
              fast.interpolation = interpolation;
              fast.infeasible_cost = infeasible;
              fast.store_cost_to_go = true;
              fast.forward = dp::ForwardMode::kReoptimize;
              SCOPED_TRACE(std::to_string(states) + " states" + (uniform ? " uniform" : "") +
                           (mode ? " mode" : "") + " " + dp::ToString(boundary) + " " +
                           dp::ToString(interpolation) + " " + std::to_string(infeasible));
              const dp::Solution a = dp::testing::ExpectFastPathBitwise(p, fast);
              checked += a.ok() ? 1 : 0;
              ++variants;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(checked, variants / 2);  // most reach the box: the comparisons are not vacuous
}

// Options::distribution: each process sweeps its slab of the nodes and the tables are exchanged
// after every stage; every process's solution is that of one process, over 2 processes and 3
// (whose slabs differ in size), for both forward modes, both boundary methods and the block
// path, the fast multi-state path and both forward runs.
TEST(Consistency, DistributedSolvesGiveTheBytesOfOneProcess) {
  int reached = 0, variants = 0;
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
    for (auto forward : {dp::ForwardMode::kReoptimize, dp::ForwardMode::kInterpolatePolicy}) {
      for (bool store : {false, true}) {
        dp::Options o;
        o.boundary = boundary;
        o.forward = forward;
        o.store_cost_to_go = store;
        o.num_threads = 2;
        o.min_pairs_per_thread = 0;
        o.block_pairs = 100;  // several blocks per process and stage
        SCOPED_TRACE(std::string(dp::ToString(boundary)) + " " + dp::ToString(forward) +
                     (store ? " stored" : ""));
        for (const dp::Problem& p :
             {TwoTanks(), Coupled(3, true, true), Coupled(2, false, false)}) {
          reached += dp::testing::ExpectDistributedBitwise(p, o).ok() ? 1 : 0;
          ++variants;
        }
      }
    }
  }
  EXPECT_GT(reached, variants / 2);  // most reach the box: the trajectories are compared
}
