// The scalar LQ problem of tests/dp/lq_problems.hpp solved by the C++ model, printed as JSON at
// full precision: the reference python/tests/test_lq.py compares the same model written in
// Python against (and its Riccati value).
//
//   dpem_lq_reference STATE_POINTS INPUT_POINTS [interpolate|reoptimize] [BOUNDARY]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dp/lq_problems.hpp"
#include "dpem/dp.hpp"

namespace dp = dpem::dp;

namespace {

void PrintArray(const char* name, const double* v, Eigen::Index n, bool last = false) {
  std::printf("  \"%s\": [", name);
  for (Eigen::Index i = 0; i < n; ++i) std::printf("%s%.17g", i ? ", " : "", v[i]);
  std::printf("]%s\n", last ? "" : ",");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(
        stderr,
        "usage: %s STATE_POINTS INPUT_POINTS [interpolate|reoptimize] [none|line|levelset]\n",
        argv[0]);
    return 2;
  }
  const dp::testing::ScalarLq lq;
  const dp::Problem problem = lq.Make(std::atoi(argv[1]), std::atoi(argv[2]));
  dp::Options options;
  options.num_threads = 1;
  options.forward = argc > 3 && std::string(argv[3]) == "interpolate"
                        ? dp::ForwardMode::kInterpolatePolicy
                        : dp::ForwardMode::kReoptimize;
  if (argc > 4) {
    const std::string b = argv[4];
    options.boundary = b == "line"       ? dp::Boundary::kLine
                       : b == "levelset" ? dp::Boundary::kLevelSet
                                         : dp::Boundary::kNone;
  }
  const dp::Solution s = dp::Solve(problem, options);
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.message.c_str());
    return 1;
  }
  const dp::Trajectory& t = s.trajectory;
  std::printf("{\n");
  std::printf("  \"a\": %.17g, \"b\": %.17g, \"q\": %.17g, \"r\": %.17g, \"p\": %.17g,\n", lq.a,
              lq.b, lq.q, lq.r, lq.p);
  std::printf("  \"x0\": %.17g, \"stages\": %d,\n", lq.x0, lq.stages);
  std::printf("  \"riccati_cost\": %.17g, \"riccati_first_input\": %.17g,\n", lq.OptimalCost(),
              lq.FirstInput());
  std::printf("  \"cost\": %.17g, \"cost_to_go_initial\": %.17g,\n", s.cost, s.cost_to_go_initial);
  std::printf("  \"terminal_cost\": %.17g,\n", s.cost - t.stage_cost.sum());
  const Eigen::VectorXd x = t.states.col(0), u = t.inputs.col(0);
  PrintArray("states", x.data(), x.size());
  PrintArray("inputs", u.data(), u.size());
  PrintArray("stage_cost", t.stage_cost.data(), t.stage_cost.size(), true);
  std::printf("}\n");
  return 0;
}
