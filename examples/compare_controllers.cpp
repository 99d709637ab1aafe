// The comparison of DP with the causal controllers from C++, and one controller by hand: ECMS
// with its equivalence factor shot on the cycle (Guzzella & Sciarretta, ch. 7).
//
//   ./build/release/examples/compare_controllers [cycle]
#include <cstdio>
#include <string>

#include "dpem/controllers/compare.hpp"
#include "dpem/controllers/ecms.hpp"
#include "dpem/controllers/shooting.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/problems/parallel_hev.hpp"

namespace ctl = dpem::controllers;

int main(int argc, char** argv) {
  const std::string cycle_name = argc > 1 ? argv[1] : "nedc";
  dpem::problems::ParallelHevProblem problem;
  const dpem::models::Cycle cycle = dpem::models::BuiltinCycle(cycle_name);
  const dpem::dp::Problem dp_problem = problem.Build(cycle, {});

  const ctl::ControllerContext context =
      ctl::MakeContext(problem, cycle, dp_problem, problem.DefaultOptions(),
                       ctl::BuiltinControllers().DefaultSettings());
  const ctl::Comparison c = ctl::Compare(context, {"dp", "ecms", "aecms", "pmp", "rule"});
  std::printf("%s\n", c.Table().c_str());

  const ctl::Plant plant = ctl::MakePlant(problem, dp_problem);
  const ctl::ShootingResult shot = ctl::ShootFinalSoc(dp_problem, plant, [&](double s) {
    return std::make_unique<ctl::EcmsController>(plant, ctl::EcmsOptions{.equivalence_factor = s});
  });
  std::printf("ECMS shooting on %s:\n%s", cycle_name.c_str(), shot.Report().c_str());
  return c.AllCompleted() ? 0 : 3;
}
