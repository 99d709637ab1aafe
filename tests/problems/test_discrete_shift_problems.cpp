// The ready-made problems with discrete states (the engine on/off flag, the previous gear) take
// the discrete-shift fast path (dp::Model::StateShift): their results must be the bytes of the
// general code (fast_paths = false, which evaluates every pair) and of the same grid with the
// discrete states declared as ordinary interpolated axes, for the plain rule and the level set.
#include <gtest/gtest.h>

#include <string>

#include "dp/bitwise.hpp"
#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/problems/power_split.hpp"
#include "dpem/problems/series_hev.hpp"

namespace dp = dpem::dp;
namespace pr = dpem::problems;
namespace models = dpem::models;

namespace {

// The same problem with every discrete axis replaced by an interpolated one on the same points.
dp::Problem Interpolated(const dp::Problem& p) {
  dp::Problem q = p;
  std::vector<dp::Axis> axes;
  for (int i = 0; i < p.grid.dims(); ++i) {
    const dp::Axis& a = p.grid.axis(i);
    axes.push_back(a.is_discrete() ? dp::Axis::Points({a.points().begin(), a.points().end()}) : a);
  }
  q.grid = dp::StateGrid(axes, p.grid.names());
  return q;
}

void CheckProblem(const std::string& name, const dp::Problem& p) {
  int discrete = 0;
  for (int i = 0; i < p.grid.dims(); ++i) discrete += p.grid.axis(i).is_discrete() ? 1 : 0;
  ASSERT_GT(discrete, 0) << name;
  int solved = 0;
  for (auto boundary : {dp::Boundary::kNone, dp::Boundary::kLevelSet}) {
    SCOPED_TRACE(name + " " + dp::ToString(boundary));
    dp::Options fast;
    fast.boundary = boundary;
    fast.store_cost_to_go = true;
    const dp::Solution a = dp::testing::ExpectFastPathBitwise(p, fast);
    dp::testing::ExpectBitwise(a, dp::Solve(Interpolated(p), fast));
    // The level set solves them all; on these coarse grids the plain rule finds no way into the
    // box for the series and power-split engine states (an infeasible status, compared too).
    if (boundary == dp::Boundary::kLevelSet) {
      EXPECT_TRUE(a.ok()) << a.message;
    }
    solved += a.ok() ? 1 : 0;
  }
  EXPECT_GE(solved, 1) << name;
}

}  // namespace

TEST(DiscreteShiftProblems, ParallelHevEngineAndGearStates) {
  pr::ParallelHevParams params;
  params.engine_state = true;
  params.start_fuel = 1e-3;
  CheckProblem("parallel, engine",
               pr::ParallelHevProblem(params).Build(models::BuiltinCycle("ece15"), {31, 7}));
  params.gear_state = true;
  params.gearbox.choice = "dp";
  CheckProblem("parallel, engine and gear",
               pr::ParallelHevProblem(params).Build(models::BuiltinCycle("ece15"), {31, 7}));
}

TEST(DiscreteShiftProblems, SeriesHevEngineState) {
  pr::SeriesHevParams params;
  params.engine_state = true;
  CheckProblem("series, engine",
               pr::SeriesHevProblem(params).Build(models::BuiltinCycle("ece15"), {31, 9}));
}

TEST(DiscreteShiftProblems, PowerSplitEngineState) {
  pr::PowerSplitParams params;
  params.engine_state = true;
  CheckProblem("power split, engine",
               pr::PowerSplitProblem(params).Build(models::BuiltinCycle("ece15"), {31, 5}));
}
