// The numbers behind the README's guide "Trusting a result": for each boundary method and forward
// run, the relative cost error and whether the final box is met, on three problems with known
// answers:
//   - the scalar LQ problem (no final box), against the Riccati recursion;
//   - two separable storages with a final box (tests/dp/test_level_set_convergence.cpp), against
//     the optimum that follows from convexity;
//   - the parallel HEV on the NEDC, SOC box [0.5, 0.6], against the finest default solve.
//
//   ./build/release/examples/final_constraints [--quick | --conventions]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/problems/parallel_hev.hpp"

namespace dp = dpem::dp;

namespace {

struct Variant {
  const char* name;
  dp::Boundary boundary;
  dp::ForwardMode forward;
  int exact_final_stages;
};

const std::vector<Variant> kVariants = {
    {"none, interpolate", dp::Boundary::kNone, dp::ForwardMode::kInterpolatePolicy, 0},
    {"none, reoptimize", dp::Boundary::kNone, dp::ForwardMode::kReoptimize, 0},
    {"none, default", dp::Boundary::kNone, dp::ForwardMode::kReoptimize, 2},
    {"line, interpolate", dp::Boundary::kLine, dp::ForwardMode::kInterpolatePolicy, 0},
    {"line, reoptimize", dp::Boundary::kLine, dp::ForwardMode::kReoptimize, 0},
    {"line, default", dp::Boundary::kLine, dp::ForwardMode::kReoptimize, 2},
    {"levelset, interpolate", dp::Boundary::kLevelSet, dp::ForwardMode::kInterpolatePolicy, 0},
    {"levelset, reoptimize", dp::Boundary::kLevelSet, dp::ForwardMode::kReoptimize, 0},
    {"levelset, default", dp::Boundary::kLevelSet, dp::ForwardMode::kReoptimize, 2},
};

dp::Options OptionsOf(const Variant& v) {
  dp::Options o;
  o.boundary = v.boundary;
  o.forward = v.forward;
  o.exact_final_stages = v.exact_final_stages;
  return o;
}

// "1.2e-03", "out 1.2e-03" when the final box is missed, or the status.
std::string Cell(const dp::Solution& s, double exact) {
  char b[64];
  if (!dp::HasTrajectory(s.status)) return dp::ToString(s.status);
  std::snprintf(b, sizeof b, "%s%.1e", s.ok() ? "" : "out ", std::abs(s.cost - exact) / exact);
  return b;
}

void Header(const char* title, const std::vector<int>& grids, const char* unit) {
  std::printf("\n%s\n\n| variant |", title);
  for (int n : grids) std::printf(" %d%s |", n, unit);
  std::printf("\n|---|");
  for (std::size_t i = 0; i < grids.size(); ++i) std::printf("---:|");
  std::printf("\n");
}

void Lq(const std::vector<int>& grids) {
  // x_k+1 = 0.9 x + 0.5 u, g = x^2 + u^2, G = 2 x^2, x0 = 1, 15 stages.
  const double a = 0.9, b = 0.5, p_final = 2.0;
  double pk = p_final;
  for (int k = 0; k < 15; ++k) {
    const double gain = a * b * pk / (1.0 + b * b * pk);
    pk = 1.0 + a * a * pk - a * b * pk * gain;
  }
  Header("Scalar LQ (no final box): relative error against the Riccati cost", grids, " nodes");
  for (const char* mode : {"interpolate", "reoptimize"}) {
    std::printf("| %s |", mode);
    for (int n : grids) {
      dp::Problem q;
      q.model = dp::MakeModel(1, 1, [=](const dp::Stage&, dp::SetView& v) {
        v.x_next(0) = a * v.x(0) + b * v.u(0);
        v.cost() = v.x(0).square() + v.u(0).square();
      });
      q.grid = dp::StateGrid({dp::Axis::Uniform(-1.5, 1.5, n)});
      q.inputs =
          dp::InputGrid({dp::Input::Continuous("u", dp::Axis::Uniform(-1.5, 1.5, 2 * n - 1))});
      q.num_stages = 15;
      q.terminal_cost = [=](std::span<const double> x) { return p_final * x[0] * x[0]; };
      q.initial_state = Eigen::VectorXd::Constant(1, 1.0);
      dp::Options o;
      o.forward = std::strcmp(mode, "reoptimize") == 0 ? dp::ForwardMode::kReoptimize
                                                       : dp::ForwardMode::kInterpolatePolicy;
      std::printf(" %s |", Cell(dp::Solve(q, o), pk).c_str());
    }
    std::printf("\n");
  }
}

// tests/dp/test_level_set_convergence.cpp's problem: optimum 20 (0.87^2 + 0.725^2).
dp::Problem Storages(int points) {
  constexpr int kStages = 20;
  const int m = (points - 1) / 10 + 1;
  auto d1 = [](int k) { return 0.5 + 0.3 * std::sin(2.0 * M_PI * (k + 0.5) / kStages); };
  auto d2 = [](int k) { return 0.4 + 0.3 * std::cos(2.0 * M_PI * (k + 0.5) / kStages); };
  dp::Problem p;
  p.model = dp::MakeModel(2, 2, [](const dp::Stage& s, dp::SetView& v) {
    v.x_next(0) = v.x(0) + s.h * (v.u(0) - s.w[0]) / 10.0;
    v.x_next(1) = v.x(1) + s.h * (v.u(1) - s.w[1]) / 8.0;
    v.cost() = v.u(0).square() + v.u(1).square();
  });
  p.grid =
      dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, points), dp::Axis::Uniform(0.0, 1.0, points)});
  p.inputs = dp::InputGrid({dp::Input::Continuous("u1", dp::Axis::Uniform(0.0, 1.2, m)),
                            dp::Input::Continuous("u2", dp::Axis::Uniform(0.0, 1.0, m))});
  p.num_stages = kStages;
  p.exogenous = dp::ExogenousTable(kStages, 2);
  double s1 = 0.0, s2 = 0.0;
  for (int k = 0; k < kStages; ++k) {
    p.exogenous(k, 0) = d1(k);
    p.exogenous(k, 1) = d2(k);
    s1 += d1(k);
    s2 += d2(k);
  }
  p.initial_state = Eigen::Vector2d(0.1, 0.1);
  p.final_lower =
      Eigen::Vector2d(0.1 + (kStages * 0.87 - s1) / 10.0, 0.1 + (kStages * 0.725 - s2) / 8.0);
  p.final_upper = p.final_lower + Eigen::Vector2d(0.05, 0.05);
  return p;
}

void TwoStates(const std::vector<int>& grids) {
  const double exact = 20 * (0.87 * 0.87 + 0.725 * 0.725);
  Header("Two storages with a final box: relative error against the optimum (out: box missed)",
         grids, "^2");
  for (const Variant& v : kVariants) {
    if (v.boundary == dp::Boundary::kLine) continue;  // one state only
    std::printf("| %s |", v.name);
    for (int n : grids)
      std::printf(" %s |", Cell(dp::Solve(Storages(n), OptionsOf(v)), exact).c_str());
    std::printf("\n");
  }
}

void Hev(const std::vector<int>& grids, int reference_points) {
  const dpem::problems::ParallelHevProblem hev;
  const dpem::models::Cycle cycle = dpem::models::BuiltinCycle("nedc");
  dp::Options reference_options = hev.DefaultOptions();
  reference_options.boundary = dp::Boundary::kLine;
  const dp::Solution reference =
      dp::Solve(hev.Build(cycle, {reference_points, 0}), reference_options);
  char title[160];
  std::snprintf(title, sizeof title,
                "Parallel HEV, NEDC, SOC box [0.5, 0.6]: fuel against the line's default solve on "
                "%d points (out: box missed)",
                reference_points);
  Header(title, grids, "");
  for (const Variant& v : kVariants) {
    std::printf("| %s |", v.name);
    for (int n : grids) {
      dp::Options o = hev.DefaultOptions();
      o.boundary = v.boundary;
      o.forward = v.forward;
      o.exact_final_stages = v.exact_final_stages;
      std::printf(" %s |", Cell(dp::Solve(hev.Build(cycle, {n, 0}), o), reference.cost).c_str());
    }
    std::printf("\n");
  }
}

// DPM's conventions against the defaults, on the two storages (41^2) and the HEV (201 points).
void Conventions() {
  struct Convention {
    const char* name;
    dp::Boundary boundary;
    dp::FinalConstraint final_constraint;
    double infeasible_cost;
    dp::ForwardMode forward;
    int exact_final_stages;
  };
  const double inf = INFINITY;
  const std::vector<Convention> conventions = {
      {"levelset, default", dp::Boundary::kLevelSet, dp::FinalConstraint::kContinuous, inf,
       dp::ForwardMode::kReoptimize, 2},
      {"levelset, box on the nodes", dp::Boundary::kLevelSet, dp::FinalConstraint::kNodes, inf,
       dp::ForwardMode::kReoptimize, 2},
      {"levelset, box on the nodes, DPM's forward run", dp::Boundary::kLevelSet,
       dp::FinalConstraint::kNodes, inf, dp::ForwardMode::kInterpolatePolicy, 0},
      {"none, default", dp::Boundary::kNone, dp::FinalConstraint::kContinuous, inf,
       dp::ForwardMode::kReoptimize, 2},
      {"none, box on the nodes, MyInf 1e3, DPM's forward run", dp::Boundary::kNone,
       dp::FinalConstraint::kNodes, 1e3, dp::ForwardMode::kInterpolatePolicy, 0},
  };
  const dpem::problems::ParallelHevProblem hev;
  const dpem::models::Cycle cycle = dpem::models::BuiltinCycle("nedc");
  const dp::Problem hev_problem = hev.Build(cycle, {201, 0});
  const dp::Problem storages = Storages(41);
  const double exact = 20 * (0.87 * 0.87 + 0.725 * 0.725);
  std::printf(
      "\nDPM's conventions: cost, relative error (two storages, 41^2) and fuel (HEV, 201 "
      "points)\n\n| convention | storages: cost | error | HEV: fuel kg | final SOC |\n"
      "|---|---:|---:|---:|---:|\n");
  for (const Convention& c : conventions) {
    dp::Options o = hev.DefaultOptions();
    o.boundary = c.boundary;
    o.final_constraint = c.final_constraint;
    o.infeasible_cost = c.infeasible_cost;
    o.forward = c.forward;
    o.exact_final_stages = c.exact_final_stages;
    const dp::Solution a = dp::Solve(storages, o);
    const dp::Solution b = dp::Solve(hev_problem, o);
    std::printf("| %s | %.5f%s | %s | %.5f%s | %.5f |\n", c.name, a.cost, a.ok() ? "" : " (out)",
                Cell(a, exact).c_str(), b.cost, b.ok() ? "" : " (out)",
                b.final_state.size() > 0 ? b.final_state(0) : NAN);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--conventions") == 0) {
    Conventions();
    return 0;
  }
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  Lq(quick ? std::vector<int>{51, 201} : std::vector<int>{51, 201, 801});
  TwoStates(quick ? std::vector<int>{21, 41} : std::vector<int>{21, 41, 81, 121});
  Hev(quick ? std::vector<int>{61, 201} : std::vector<int>{61, 201, 1001, 4001},
      quick ? 401 : 8001);
  Conventions();
  return 0;
}
