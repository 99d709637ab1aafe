// The DP core's benchmark: the parallel HEV on the NEDC at growing grids, the variants side by side
// (set vs scalar, linear vs nearest, 1 vs 2 threads, fast path vs general code), the kernel floor,
// the boundary methods on one state, 2- and 3-state problems, and the scaling of time with
// N x Nx x Nu. Prints Markdown tables.
//
//   ./build/release/benchmarks/dp_benchmark [--quick] [--repeat R]
//
// Each figure is the best of R runs (3 by default): the machine is shared, and the minimum is the
// least disturbed measurement.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "dpem/dp.hpp"
#include "dpem/models/builtin_cycles.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/startup/openmp_wait.hpp"
#include "kernel_floor.hpp"
#include "nd_floor.hpp"

namespace dp = dpem::dp;
namespace models = dpem::models;
namespace pr = dpem::problems;

namespace {

int g_repeat = 3;

double PeakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// CPU seconds of the whole process (all threads). On a shared machine the wall time of a
// one-thread run depends on the other load; its CPU time much less.
double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The least CPU seconds of `repeat` calls of f.
template <class F>
double LeastCpu(int repeat, F f) {
  double best = INFINITY;
  for (int r = 0; r < repeat; ++r) {
    const double start = CpuSeconds();
    f();
    best = std::min(best, CpuSeconds() - start);
  }
  return best;
}

struct Run {
  double cpu = INFINITY;  // the least CPU seconds of a solve (all threads)
  double backward = 0.0, forward = 0.0;
  int64_t pairs = 0;
  int64_t table_bytes = 0, workspace_bytes = 0;
  double cost = 0.0;
  int threads = 0;
  double total() const { return backward + forward; }
  double pairs_per_second() const { return static_cast<double>(pairs) / total(); }
};

Run Best(const std::function<dp::Solution()>& solve) {
  Run best;
  best.backward = INFINITY;
  double least_cpu = INFINITY;
  for (int r = 0; r < g_repeat; ++r) {
    const double cpu_start = CpuSeconds();
    const dp::Solution s = solve();
    least_cpu = std::min(least_cpu, CpuSeconds() - cpu_start);
    if (!s.ok()) {
      std::fprintf(stderr, "(a run ended %s: %s)\n", dp::ToString(s.status), s.message.c_str());
    }
    const dp::Statistics& st = s.statistics;
    if (st.total_seconds() < best.total()) {
      best = {INFINITY,
              st.backward_seconds,
              st.forward_seconds,
              st.pairs_evaluated,
              st.table_bytes,
              st.workspace_bytes,
              s.cost,
              st.num_threads};
    }
  }
  best.cpu = least_cpu;
  return best;
}

dp::Problem ParallelHev(int state_points, int input_points, const pr::ParallelHevParams& params) {
  static const models::Cycle nedc = models::BuiltinCycle("nedc");
  return pr::ParallelHevProblem(params).Build(nedc, {state_points, input_points});
}

dp::Options Plain(int threads) {
  dp::Options o;
  o.num_threads = threads;
  o.forward = dp::ForwardMode::kReoptimize;
  return o;
}

std::string Mib(int64_t bytes) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", static_cast<double>(bytes) / (1 << 20));
  return b;
}

void GridTable(const std::vector<std::pair<int, int>>& grids) {
  std::printf(
      "\n### Parallel HEV on the NEDC (1180 stages), boundary none, re-optimizing forward run\n\n");
  std::printf(
      "| SOC x split | threads | backward s | forward s | total s | (x, u) pairs/s | tables MiB | "
      "workspace MiB | peak RSS MiB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  const pr::ParallelHevParams params;
  for (const auto& [nx, nu] : grids) {
    for (int threads : {1, 2}) {
      const dp::Problem p = ParallelHev(nx, nu, params);
      const Run r = Best([&] { return dp::Solve(p, Plain(threads)); });
      std::printf("| %d x %d | %d | %.3f | %.3f | %.3f | %.3g | %s | %s | %.0f |\n", nx, nu,
                  r.threads, r.backward, r.forward, r.total(), r.pairs_per_second(),
                  Mib(r.table_bytes).c_str(), Mib(r.workspace_bytes).c_str(), PeakRssMiB());
      std::fflush(stdout);
    }
  }
}

void VariantTable(int nx, int nu, bool with_scalar) {
  std::printf("\n### Variants side by side, parallel HEV %d x %d\n\n", nx, nu);
  std::printf("| variant | total s | (x, u) pairs/s | ratio |\n|---|---|---|---|\n");
  const dp::Problem p = ParallelHev(nx, nu, pr::ParallelHevParams());
  const Run base = Best([&] { return dp::Solve(p, Plain(1)); });
  auto row = [&](const char* name, const Run& r, double ratio, const char* what) {
    std::printf("| %s | %.3f | %.3g | %.2f %s |\n", name, r.total(), r.pairs_per_second(), ratio,
                what);
    std::fflush(stdout);
  };
  row("set, linear, 1 thread (reference)", base, 1.0, "");
  if (with_scalar) {
    dp::Options o = Plain(1);
    o.implementation = dp::Implementation::kScalar;
    const Run scalar = Best([&] { return dp::Solve(p, o); });
    row("scalar reference (one pair at a time)", scalar, scalar.total() / base.total(),
        "(scalar / set)");
  }
  {
    dp::Options o = Plain(1);
    o.fast_paths = false;
    const Run general = Best([&] { return dp::Solve(p, o); });
    row("general code (fast path off)", general, general.total() / base.total(),
        "(general / fast)");
  }
  {
    dp::Options o = Plain(1);
    o.interpolation = dp::Interpolation::kNearest;
    const Run nearest = Best([&] { return dp::Solve(p, o); });
    row("nearest neighbour", nearest, base.total() / nearest.total(), "(linear / nearest)");
  }
  {
    dp::Options o = Plain(2);
    const Run two = Best([&] { return dp::Solve(p, o); });
    row("2 threads", two, base.total() / two.total(), "(1 thread / 2 threads)");
  }
  for (int64_t block : {2048, 32768}) {
    dp::Options o = Plain(1);
    o.block_pairs = block;
    const Run r = Best([&] { return dp::Solve(p, o); });
    const std::string name = "blocks of " + std::to_string(block) + " pairs (default " +
                             std::to_string(dp::Options().block_pairs) + ")";
    row(name.c_str(), r, r.total() / base.total(), "(this / default)");
  }
  {
    dp::Options o = Plain(1);
    o.boundary = dp::Boundary::kLine;
    const Run line = Best([&] { return dp::Solve(p, o); });
    row("boundary line", line, line.total() / base.total(), "(line / none)");
  }
}

void FloorTable(const std::vector<std::pair<int, int>>& grids) {
  std::printf(
      "\n### Kernel floor: interpolate, add, minimize over precomputed next states and costs\n\n"
      "bare: no rules at all; with rules: the solver's own fast-path kernel (feasibility mask, "
      "bounds, NaN, cell-edge snapping, first-index ties) over the same arrays.\n\n");
  std::printf(
      "| SOC x split | threads | bare floor s | floor with rules s | full backward s | full / bare "
      "| full / with rules |\n|---|---|---|---|---|---|---|\n");
  for (const auto& [nx, nu] : grids) {
    const dp::Problem p = ParallelHev(nx, nu, pr::ParallelHevParams());
    for (int threads : {1, 2}) {
      double bare = INFINITY, rules = INFINITY;
      for (int r = 0; r < g_repeat; ++r) {
        bare = std::min(bare, dpem::bench::KernelFloorSeconds(p, threads));
        rules = std::min(rules, dpem::bench::KernelWithRulesSeconds(p, threads));
      }
      const Run full = Best([&] { return dp::Solve(p, Plain(threads)); });
      std::printf("| %d x %d | %d | %.3f | %.3f | %.3f | %.2f | %.2f |\n", nx, nu, threads, bare,
                  rules, full.backward, full.backward / bare, full.backward / rules);
      std::fflush(stdout);
    }
  }
}

// The parallel HEV with the SOC-dependent battery (battery.model = "table": the NiMH module
// table of the reference data, 40 modules in series) beside the floor with an inline
// SOC-dependent battery.
// The parallel HEV's battery with constant parameters, or the NiMH module's SOC tables.
pr::ParallelHevParams HevParams(bool soc_tables) {
  pr::ParallelHevParams params;
  if (soc_tables) {
    params.battery.model = "table";
    params.battery.table = models::DataFile("components/battery_nimh6_module_ocv_r.csv").string();
    params.battery.modules_in_series = 40;
  }
  return params;
}

// The boundary methods' price on the 1-state problems: the backward sweep with the boundary
// line and with the level set against none, on the same grid, same run.
void BoundaryTable(bool quick) {
  const int nx = quick ? 401 : 1001, nu = quick ? 101 : 201;
  std::printf(
      "\n### Boundary methods, parallel HEV %d x %d, NEDC: backward sweep against none\n\n"
      "| battery | threads | none s | line s | level set s | line / none | level set / none | "
      "fuel cost: none, line, level set |\n|---|---|---|---|---|---|---|---|\n",
      nx, nu);
  for (bool soc_tables : {false, true}) {
    const dp::Problem p = ParallelHev(nx, nu, HevParams(soc_tables));
    for (int threads : {1, 2}) {
      Run runs[3];
      const dp::Boundary methods[3] = {dp::Boundary::kNone, dp::Boundary::kLine,
                                       dp::Boundary::kLevelSet};
      for (int m = 0; m < 3; ++m) {
        dp::Options o = Plain(threads);
        o.boundary = methods[m];
        runs[m] = Best([&] { return dp::Solve(p, o); });
      }
      std::printf("| %s | %d | %.3f | %.3f | %.3f | %.2f | %.2f | %.5f, %.5f, %.5f |\n",
                  soc_tables ? "SOC tables" : "constant", runs[0].threads, runs[0].backward,
                  runs[1].backward, runs[2].backward, runs[1].backward / runs[0].backward,
                  runs[2].backward / runs[0].backward, runs[0].cost, runs[1].cost, runs[2].cost);
      std::fflush(stdout);
    }
  }
}

void SocTablesTable(bool quick) {
  const int nx = quick ? 401 : 1001, nu = quick ? 101 : 201;
  std::printf(
      "\n### 1 state with SOC tables: parallel HEV, battery.model = \"table\" (NiMH module x 40), "
      "%d x %d, boundary none\n\n",
      nx, nu);
  std::printf(
      "| threads | backward s | total s | (x, u) pairs/s | peak RSS MiB | inline-battery floor s | "
      "backward / floor | cost |\n|---|---|---|---|---|---|---|---|\n");
  const dp::Problem p = ParallelHev(nx, nu, HevParams(true));
  for (int threads : {1, 2}) {
    const Run r = Best([&] { return dp::Solve(p, Plain(threads)); });
    double floor = INFINITY;
    for (int k = 0; k < g_repeat; ++k)
      floor = std::min(floor, dpem::bench::InlineBatteryFloorSeconds(p, threads));
    std::printf("| %d | %.3f | %.3f | %.3g | %.0f | %.3f | %.2f | %.17g |\n", r.threads, r.backward,
                r.total(), r.pairs_per_second(), PeakRssMiB(), floor, r.backward / floor, r.cost);
    std::fflush(stdout);
  }
}

void StatesTable(bool quick) {
  std::printf(
      "\n### More states: parallel HEV with the engine state and the previous gear (discrete "
      "states)\n\n"
      "Backward sweep only (the forward run is not part of the comparison). floor: the bare "
      "multi-state sweep of the same class (nd_floor.hpp: interpolation along SOC, the discrete "
      "states indexed, J and V in one pass, the level-set choice) over the model's shifts at one "
      "node.\n\n");
  std::printf(
      "| problem | nodes x combinations | threads | level set s | (x, u) pairs/s | none s | "
      "level set / none | floor s | level set / floor | CPU s: level set, none, floor | tables "
      "+ workspace MiB |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  struct Case {
    const char* name;
    bool engine, gear;
    int nx, nu;
  };
  std::vector<Case> cases = {{"2 states: SOC x engine on/off", true, false, 401, 41},
                             {"3 states: SOC x engine x previous gear", true, true, 201, 21}};
  if (quick)
    cases = {{"2 states: SOC x engine on/off", true, false, 101, 21},
             {"3 states: SOC x engine x previous gear", true, true, 51, 11}};
  for (const Case& c : cases) {
    pr::ParallelHevParams params;
    params.engine_state = c.engine;
    params.gear_state = c.gear;
    if (c.gear) params.gearbox.choice = "dp";
    const dp::Problem p = ParallelHev(c.nx, c.nu, params);
    for (int threads : {1, 2}) {
      dp::Options o = Plain(threads);
      o.forward = dp::ForwardMode::kInterpolatePolicy;
      o.boundary = dp::Boundary::kLevelSet;
      const Run level = Best([&] { return dp::Solve(p, o); });
      o.boundary = dp::Boundary::kNone;
      const Run none = Best([&] { return dp::Solve(p, o); });
      double floor = INFINITY;
      const double floor_cpu = LeastCpu(g_repeat, [&] {
        floor = std::min(floor, dpem::bench::MultiStateFloorSeconds(p, threads));
      });
      std::printf(
          "| %s | %lld x %lld | %d | %.3f | %.3g | %.3f | %.2f | %.3f | %.2f | %.2f, %.2f, %.2f | "
          "%s |\n",
          c.name, static_cast<long long>(p.grid.num_nodes()),
          static_cast<long long>(p.inputs.num_combinations()), level.threads, level.backward,
          static_cast<double>(level.pairs) / level.backward, none.backward,
          level.backward / none.backward, floor, level.backward / floor, level.cpu, none.cpu,
          floor_cpu, Mib(level.table_bytes + level.workspace_bytes).c_str());
      std::fflush(stdout);
    }
  }
}

// The generic 2-state problem with a final box (nd_floor.hpp) against the naive nested loop and
// the class floor, measured in the same run.
void GenericTable(const std::vector<int>& node_counts, int stages) {
  std::printf(
      "\n### Generic 2-state problem with a final box, level set, 21 x 21 inputs, %d stages\n\n"
      "naive: a plain nested loop (nd_floor.cpp, ~50 lines, bilinear interpolation, level-set "
      "rule, 1 thread, no SIMD); floor: the bare 2-state sweep (interpolate J and V, add, "
      "choose) over constant shifts.\n\n",
      stages);
  std::printf(
      "| nodes | threads | dpem level set s | (x, u) pairs/s | dpem none s | level set / none | "
      "naive s | naive / dpem | floor s | dpem / floor | J_0(x0) dpem - naive | tables + "
      "workspace MiB | peak RSS MiB | CPU s: dpem level set, naive, floor |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int nodes : node_counts) {
    dpem::bench::GenericTwoState g;
    g.nodes = nodes;
    g.stages = stages;
    const dp::Problem p = g.Make();
    dpem::bench::NaiveResult naive;
    naive.seconds = INFINITY;
    const double naive_cpu = LeastCpu(g_repeat, [&] {
      const dpem::bench::NaiveResult n = dpem::bench::NaiveGenericSolve(g);
      if (n.seconds < naive.seconds) naive = n;
    });
    for (int threads : {1, 2}) {
      dp::Options o;
      o.num_threads = threads;
      o.boundary = dp::Boundary::kLevelSet;
      double j0 = NAN;
      const Run level = Best([&] {
        dp::Solution s = dp::Solve(p, o);
        j0 = s.cost_to_go_initial;
        return s;
      });
      o.boundary = dp::Boundary::kNone;
      const Run none = Best([&] { return dp::Solve(p, o); });
      double floor = INFINITY;
      const double floor_cpu = LeastCpu(g_repeat, [&] {
        floor = std::min(floor, dpem::bench::MultiStateFloorSeconds(p, threads));
      });
      std::printf(
          "| %d^2 | %d | %.3f | %.3g | %.3f | %.2f | %.3f | %.2f | %.3f | %.2f | %.2g | %s | %.0f "
          "| %.2f, %.2f, %.2f |\n",
          nodes, level.threads, level.backward, static_cast<double>(level.pairs) / level.backward,
          none.backward, level.backward / none.backward, naive.seconds,
          naive.seconds / level.backward, floor, level.backward / floor,
          j0 - naive.cost_to_go_initial, Mib(level.table_bytes + level.workspace_bytes).c_str(),
          PeakRssMiB(), level.cpu, naive_cpu, floor_cpu);
      std::fflush(stdout);
    }
  }
}

void ScalingTable(bool quick) {
  std::printf("\n### Scaling of the backward time with N x Nx x Nu (1 thread)\n\n");
  std::printf("| N | Nx | Nu | N Nx Nu | backward s |\n|---|---|---|---|---|\n");
  std::vector<std::pair<int, int>> grids = {{101, 21}, {201, 41}, {401, 81}, {801, 161}};
  if (quick) grids = {{51, 11}, {101, 21}, {201, 41}, {401, 81}};
  std::vector<double> log_size, log_time;
  for (const auto& [nx, nu] : grids) {
    const dp::Problem p = ParallelHev(nx, nu, pr::ParallelHevParams());
    const Run r = Best([&] { return dp::Solve(p, Plain(1)); });
    const double size = static_cast<double>(p.num_stages) * nx * nu;
    std::printf("| %d | %d | %d | %.3g | %.4f |\n", p.num_stages, nx, nu, size, r.backward);
    std::fflush(stdout);
    log_size.push_back(std::log(size));
    log_time.push_back(std::log(r.backward));
  }
  // Least-squares slope of log(time) over log(size).
  const double n = static_cast<double>(log_size.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < log_size.size(); ++i) {
    sx += log_size[i];
    sy += log_time[i];
    sxx += log_size[i] * log_size[i];
    sxy += log_size[i] * log_time[i];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("\nFitted exponent: time ~ (N Nx Nu)^%.3f\n", slope);
}

}  // namespace

// One rank of a distributed solve of R ranks, alone: its collectives do nothing, so it computes
// its slab of every stage (1/R of the nodes) and whatever every rank does whole (the stage's
// preparation), with no exchange and no wait. Its tables are wrong outside its slab, so the
// figure is a time, not a solution: the compute part of the scaling model (RESULTS.md, "Scale:
// one problem over ranks") for more ranks than this machine has cores.
class AloneRank final : public dp::Distribution {
 public:
  explicit AloneRank(int ranks) : ranks_(ranks) {}
  int rank() const override { return 0; }
  int size() const override { return ranks_; }
  void AllGather(double*, std::span<const int64_t>) override {}
  void AllGather(uint8_t*, int, std::span<const int64_t>) override {}
  void Sum(int64_t*, int) override {}

 private:
  int ranks_;
};

void RanksTable(bool quick) {
  const int nx = quick ? 101 : 201;
  pr::ParallelHevParams params;
  params.engine_state = params.gear_state = true;
  params.gearbox.choice = "dp";
  const dp::Problem p = ParallelHev(nx, 21, params);
  std::printf(
      "\n### One rank's compute alone: 3 states (%lld nodes x %lld inputs), level set, 1 thread\n\n"
      "| ranks R | rank 0 backward s | floor T1/R s | ratio | serial share f | table + workspace "
      "MiB |\n|---|---|---|---|---|---|\n",
      static_cast<long long>(p.grid.num_nodes()),
      static_cast<long long>(p.inputs.num_combinations()));
  double t1 = 0.0;
  for (int ranks : {1, 2, 4, 8, 16, 32, 64}) {
    dp::Options o = Plain(1);
    o.forward = dp::ForwardMode::kInterpolatePolicy;
    o.boundary = dp::Boundary::kLevelSet;
    if (ranks > 1) o.distribution = std::make_shared<AloneRank>(ranks);
    const Run r = Best([&] { return dp::Solve(p, o); });
    if (ranks == 1) t1 = r.backward;
    // T_R = T1 ((1 - f) / R + f)
    const double f = ranks > 1 ? (r.backward / t1 - 1.0 / ranks) / (1.0 - 1.0 / ranks) : 0.0;
    std::printf("| %d | %.4f | %.4f | %.2f | %.3f | %s |\n", ranks, r.backward, t1 / ranks,
                r.backward / (t1 / ranks), f, Mib(r.table_bytes + r.workspace_bytes).c_str());
    std::fflush(stdout);
  }
}

int main(int argc, char** argv) {
  dpem::startup::PreferShortOpenMpSpinning(argv);
  bool quick = false;
  // One table: grids, variants, floor, boundary, soc-tables, states, generic, scaling or ranks.
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      g_repeat = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: dp_benchmark [--quick] [--repeat R] "
                   "[--only grids|variants|floor|boundary|soc-tables|states|generic|scaling|"
                   "ranks]\n");
      return 2;
    }
  }
  auto want = [&](const char* table) { return only.empty() || only == table; };
  std::printf("## DP core benchmark%s (best of %d runs)\n", quick ? " (quick)" : "", g_repeat);
  if (quick) {
    if (want("grids")) GridTable({{101, 21}, {401, 101}});
    if (want("variants")) VariantTable(101, 21, true);
    if (want("floor")) FloorTable({{101, 21}, {401, 101}});
  } else {
    if (want("grids")) GridTable({{101, 21}, {401, 101}, {1001, 201}, {2001, 401}});
    if (want("variants")) {
      VariantTable(401, 101, true);
      VariantTable(1001, 201, false);
    }
    if (want("floor")) FloorTable({{101, 21}, {401, 101}, {1001, 201}, {2001, 401}});
  }
  if (want("boundary")) BoundaryTable(quick);
  if (want("soc-tables")) SocTablesTable(quick);
  if (want("states")) StatesTable(quick);
  if (want("generic"))
    GenericTable(quick ? std::vector<int>{51} : std::vector<int>{51, 101}, quick ? 50 : 200);
  if (want("scaling")) ScalingTable(quick);
  if (want("ranks")) RanksTable(quick);
  return 0;
}
