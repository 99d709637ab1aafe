// The shift fast path with discrete states (Model::StateShift) against the general code: a model
// whose continuous state shifts by an amount that depends on the input and on a discrete mode,
// with the rules' hard cases (a NaN shift, an infinite cost, a next label off the labels, per-stage
// bounds on both kinds of state, exact ties), solved with and without the fast path and on one
// and two threads; the results must be the same bytes.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>

#include "bitwise.hpp"
#include "distributed.hpp"
#include "dpem/dp.hpp"

namespace dp = dpem::dp;

namespace {

// State 0: a level on [0, 1]; state 1: a mode {0, 1, 2}; state 2 (optional): a flag {0, 1}.
// Inputs: u0 on [-1, 1], u1 the next mode.
class ModeShiftModel final : public dp::Model {
 public:
  explicit ModeShiftModel(bool flag) : flag_(flag) {}
  int num_states() const override { return flag_ ? 3 : 2; }
  int num_inputs() const override { return 2; }

  struct Step {
    double increment, mode, flag, cost;
    bool feasible;
  };
  // Everything but the addition to the level: a function of (k, u, mode, flag) alone.
  Step At(const dp::Stage& s, double u0, double u1, double mode, double flag) const {
    Step r;
    r.increment = s.h * (0.3 * u0 - 0.1 * mode + 0.05 * flag);
    r.mode = u1;
    r.flag = u0 > 0.5 ? 1.0 : 0.0;
    double c = u0 * u0 + 0.5 * (mode != u1 ? 1.0 : 0.0) + 0.25 * flag + s.w[0] * 0.1 * mode;
    r.cost = std::round(8.0 * c) / 8.0;  // exact ties between inputs
    r.feasible = !(mode == 2.0 && u0 < -0.5);
    if (u0 == 1.0 && mode == 1.0) r.increment = NAN;
    if (u1 == 2.0 && flag == 1.0 && s.k % 4 == 1) r.cost = INFINITY;
    if (u1 == 1.0 && u0 == 0.0 && s.k == 3) r.mode = 1.5;  // off the labels
    return r;
  }

  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override {
    evaluated_pairs += p.size;
    for (int64_t i = 0; i < p.size; ++i) {
      const double flag = flag_ ? p.x[2][i] : 0.0;
      const Step r = At(s, p.u[0][i], p.u[1][i], p.x[1][i], flag);
      p.x_next[0][i] = p.x[0][i] + r.increment;
      p.x_next[1][i] = r.mode;
      if (flag_) p.x_next[2][i] = r.flag;
      p.cost[i] = r.cost;
      if (!r.feasible) p.feasible[i] = 0;
    }
  }

  bool StateShift(const dp::Stage& s, const dp::InputSet& in, const double*, const double* labels,
                  double* const* next, double* cost, uint8_t* feasible) const override {
    if (!offers || s.k % 3 == 0) return false;  // not at every stage: the two paths mix
    if (s.k % 3 == 1 && labels[1] == declined_mode) return false;  // one combination declines
    EXPECT_TRUE(std::isnan(labels[0]));
    for (int64_t c = 0; c < in.size; ++c) {
      const Step r = At(s, in.u[0][c], in.u[1][c], labels[1], flag_ ? labels[2] : 0.0);
      next[0][c] = r.increment;
      next[1][c] = r.mode;
      if (flag_) next[2][c] = r.flag;
      cost[c] = r.cost;
      feasible[c] = r.feasible ? 1 : 0;
    }
    return true;
  }

  bool offers = true;
  double declined_mode = NAN;  // a mode label whose shifts are declined at k % 3 == 1
  mutable std::atomic<int64_t> evaluated_pairs{0};

 private:
  bool flag_;
};

constexpr int kStages = 12;

dp::Problem ModeShift(bool flag, bool offers) {
  dp::Problem p;
  auto model = std::make_shared<ModeShiftModel>(flag);
  model->offers = offers;
  p.model = model;
  std::vector<dp::Axis> axes = {dp::Axis::Uniform(0.0, 1.0, 21),
                                dp::Axis::Discrete({0.0, 1.0, 2.0})};
  if (flag) axes.push_back(dp::Axis::Discrete({0.0, 1.0}));
  const int n = static_cast<int>(axes.size());
  p.grid = dp::StateGrid(axes);
  p.inputs = dp::InputGrid({dp::Input::Continuous("u0", dp::Axis::Uniform(-1.0, 1.0, 9)),
                            dp::Input::Discrete("u1", {0.0, 1.0, 2.0})});
  p.num_stages = kStages;
  p.h = 0.5;
  p.exogenous = dp::ExogenousTable(kStages, 1);
  for (int k = 0; k < kStages; ++k) p.exogenous(k, 0) = 1.0 + 0.5 * (k % 3);
  p.final_lower = Eigen::VectorXd::Constant(n, -INFINITY);
  p.final_upper = Eigen::VectorXd::Constant(n, INFINITY);
  p.final_lower(0) = 0.55;
  p.final_upper(0) = 0.65;
  p.state_lower = Eigen::MatrixXd::Constant(kStages + 1, n, -INFINITY);
  p.state_upper = Eigen::MatrixXd::Constant(kStages + 1, n, INFINITY);
  p.state_upper(5, 0) = 0.7;  // per-stage bounds on the level and on the mode
  p.state_lower(7, 0) = 0.2;
  p.state_upper(6, 1) = 1.0;
  p.initial_state = Eigen::VectorXd::Constant(n, 0.3);
  p.initial_state(1) = 1.0;
  if (flag) p.initial_state(2) = 0.0;
  return p;
}

// The general code's options: one thread, the tables kept for the comparison.
dp::Options GeneralOptions(dp::Boundary boundary) {
  dp::Options o;
  o.boundary = boundary;
  o.store_cost_to_go = true;
  o.fast_paths = false;
  o.num_threads = 1;
  return o;
}

// The same on the fast path with `threads` threads, in chunks of 3 nodes (block_pairs / 27
// inputs), however few pairs a thread gets.
dp::Options FastOptions(const dp::Options& general, int threads) {
  dp::Options fast = general;
  fast.fast_paths = true;
  fast.num_threads = threads;
  fast.min_pairs_per_thread = 0;
  fast.block_pairs = 100;
  return fast;
}

}  // namespace

TEST(DiscreteShift, TheFastPathGivesTheGeneralCodesResultsBitwise) {
  int reached = 0;
  for (bool flag : {false, true}) {
    for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
      for (auto interpolation : {dp::Interpolation::kLinear, dp::Interpolation::kNearest}) {
        for (double infeasible : {static_cast<double>(INFINITY), 40.0}) {
          const dp::Problem p = ModeShift(flag, true);
          dp::Options fast;
          fast.boundary = boundary;
          fast.interpolation = interpolation;
          fast.infeasible_cost = infeasible;
          fast.store_cost_to_go = true;
          SCOPED_TRACE(std::string(flag ? "flag " : "") + dp::ToString(boundary) + " " +
                       dp::ToString(interpolation) + " " + std::to_string(infeasible));
          const dp::Solution a = dp::testing::ExpectFastPathBitwise(p, fast);
          // Against the model without the hook: the fast path must change nothing.
          dp::testing::ExpectBitwise(a, dp::Solve(ModeShift(flag, false), fast));
          reached += a.ok() ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GE(reached, 12);  // most variants reach the box: the comparisons are not vacuous
}

TEST(DiscreteShift, TheModelIsNotEvaluatedWhereItOffersItsShifts) {
  // At the stages k = 0 .. N - 2 with k % 3 != 0 the backward sweep asks StateShift instead of
  // Evaluate; the last stage and the forward run evaluate.
  auto evaluated = [](bool offers) {
    const dp::Problem p = ModeShift(true, offers);
    dp::Options o;
    o.num_threads = 1;
    o.boundary = dp::Boundary::kLevelSet;
    EXPECT_TRUE(dp::Solve(p, o).ok());
    return static_cast<const ModeShiftModel&>(*p.model).evaluated_pairs.load();
  };
  const int64_t all = evaluated(false), some = evaluated(true);
  int offered = 0;
  for (int k = 0; k + 1 < kStages; ++k) offered += k % 3 != 0 ? 1 : 0;
  EXPECT_EQ(all - some, int64_t{offered} * 21 * 3 * 2 * 9 * 3);
}

TEST(DiscreteShift, ThreadsSharingTheStagePreparationGiveTheSameBytes) {
  // The threads of a stage share its preparation (the settling of the 6 label combinations and
  // the interleaving of the tables) and then its nodes in chunks of 3: 1, 2 and 3 threads, more
  // threads than parts or than cores, give the general code's bytes.
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
    const dp::Problem p = ModeShift(true, true);
    const dp::Options o = GeneralOptions(boundary);
    const dp::Solution general = dp::Solve(p, o);
    SCOPED_TRACE(dp::ToString(boundary));
    EXPECT_TRUE(general.ok());
    for (int threads : {1, 2, 3, 7}) {
      SCOPED_TRACE(threads);
      dp::testing::ExpectBitwise(general, dp::Solve(p, FastOptions(o, threads)));
    }
  }
}

TEST(DiscreteShift, OneCombinationDecliningSendsItsWholeStageThroughEvaluate) {
  // Where one of the 6 label combinations declines its shifts (mode 2 at k % 3 == 1) and the
  // others give them, the stage's nodes are all evaluated, as where every combination declines,
  // and the bytes are the general code's for any number of threads.
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
    SCOPED_TRACE(dp::ToString(boundary));
    const dp::Options o = GeneralOptions(boundary);
    const dp::Solution general = dp::Solve(ModeShift(true, true), o);
    EXPECT_TRUE(general.ok());
    int64_t evaluated_by_one_thread = -1;
    for (int threads : {1, 2, 3, 7}) {
      SCOPED_TRACE(threads);
      dp::Problem p = ModeShift(true, true);
      static_cast<ModeShiftModel&>(*std::const_pointer_cast<dp::Model>(p.model)).declined_mode =
          2.0;
      dp::testing::ExpectBitwise(general, dp::Solve(p, FastOptions(o, threads)));
      const int64_t evaluated = static_cast<const ModeShiftModel&>(*p.model).evaluated_pairs;
      if (evaluated_by_one_thread < 0) evaluated_by_one_thread = evaluated;
      EXPECT_EQ(evaluated, evaluated_by_one_thread);
    }
    // Against the model that offers every combination: the stages k = 1, 4, 7 (k % 3 == 1,
    // below N - 1) are evaluated whole, 21 x 3 x 2 states by 9 x 3 inputs each.
    const dp::Problem offering = ModeShift(true, true);
    dp::Options one = o;
    one.fast_paths = true;
    dp::Solve(offering, one);
    const int64_t offered = static_cast<const ModeShiftModel&>(*offering.model).evaluated_pairs;
    int declined_stages = 0;
    for (int k = 0; k + 1 < kStages; ++k) declined_stages += k % 3 == 1 ? 1 : 0;
    EXPECT_EQ(evaluated_by_one_thread - offered, int64_t{declined_stages} * 21 * 3 * 2 * 9 * 3);
  }
}

TEST(DiscreteShift, ADistributedSolveGivesTheBytesOfOneProcess) {
  // The shifted stages' nodes in chunks of each process's slab, the stage preparation done by
  // every process, the tables exchanged: over 2 and 3 processes as on one.
  int reached = 0;
  for (bool flag : {false, true}) {
    for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
      dp::Options o;
      o.boundary = boundary;
      o.num_threads = 2;
      o.min_pairs_per_thread = 0;
      o.block_pairs = 81;  // chunks of 3 nodes
      SCOPED_TRACE(std::string(flag ? "flag " : "") + dp::ToString(boundary));
      reached += dp::testing::ExpectDistributedBitwise(ModeShift(flag, true), o).ok() ? 1 : 0;
    }
  }
  EXPECT_GE(reached, 2);
}
