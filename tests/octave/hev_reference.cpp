// The C++ side of the Octave front end's comparison: octave/bench/hev_model.hpp solved by
// dp::Solve with the options dpm derives from DPM's defaults, printed for tests/octave/test_hev.m
// (and timed for octave/bench/hev_share.m). The cycle is printed too, so that the Octave side
// uses exactly these numbers.
//
//   dpem_octave_hev_reference BOUNDARY SOC_POINTS TORQUE_POINTS STAGES [THREADS]
//
// BOUNDARY is none, line or levelset. Output: one line per item, "name value value ...".
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "hev_model.hpp"

namespace {

void PrintRow(const char* name, const double* v, Eigen::Index n, Eigen::Index stride = 1) {
  std::printf("%s", name);
  for (Eigen::Index i = 0; i < n; ++i) std::printf(" %.17g", v[i * stride]);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  namespace dp = dpem::dp;
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s BOUNDARY SOC_POINTS TORQUE_POINTS STAGES [THREADS]\n", argv[0]);
    return 2;
  }
  const std::optional<dp::Boundary> boundary = dp::FromString<dp::Boundary>(argv[1]);
  if (!boundary) {
    std::fprintf(stderr, "BOUNDARY: expected %s\n", dp::Choices<dp::Boundary>().c_str());
    return 2;
  }
  const int soc_points = std::atoi(argv[2]), torque_points = std::atoi(argv[3]);
  const int stages = std::atoi(argv[4]);
  const dp::Problem p = dpem::dpm::bench::HevProblem(stages, soc_points, torque_points);
  dp::Options o = dpem::dpm::bench::DpmDefaultOptions(*boundary);
  if (argc > 5) o.num_threads = std::atoi(argv[5]);
  const auto start = std::chrono::steady_clock::now();
  const dp::Solution s = dp::Solve(p, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const dp::Trajectory& t = s.trajectory;
  std::printf("stages %d\n", stages);
  PrintRow("w1", p.exogenous.data(), stages, 2);
  PrintRow("w2", p.exogenous.data() + 1, stages, 2);
  std::printf("status %s\n", dp::ToString(s.status));
  std::printf("cost %.17g\n", s.cost);
  if (dp::HasTrajectory(s.status)) {
    PrintRow("x", t.states.data(), t.states.rows());
    PrintRow("u", t.inputs.data(), t.inputs.rows());
    PrintRow("c", t.stage_cost.data(), t.stage_cost.size());
  }
  std::printf("seconds %.6f\n", seconds);
  std::printf("threads %d\n", s.statistics.num_threads);
  return 0;
}
