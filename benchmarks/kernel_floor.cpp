#include "kernel_floor.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "detail/finite_values.hpp"
#include "detail/uniform_kernel.hpp"  // dp's internal fast-path kernel
#include "dpem/dp/simd_clones.hpp"
#include "grid_inputs.hpp"

namespace dpem::bench {

namespace {

using Vec = double __attribute__((vector_size(32)));
using Index = int32_t __attribute__((vector_size(16)));

inline __attribute__((always_inline)) Vec Splat(double v) { return Vec{v, v, v, v}; }

// One node: min over its inputs of cost + J(x_next), 4 pairs at a time.
DPEM_SIMD_CLONES double NodeMinimum(const double* __restrict x_next, const double* __restrict cost,
                                    int64_t count, const double* __restrict table, double lo,
                                    double inverse_step, int last) {
  const Vec vlo = Splat(lo), vinv = Splat(inverse_step), zero = Splat(0.0);
  const Vec vmax = Splat(last - 1.0);
  Vec best = Splat(__builtin_inf());
  int64_t j = 0;
  for (; j + 4 <= count; j += 4) {
    Vec x, c;
    std::memcpy(&x, x_next + j, sizeof x);
    std::memcpy(&c, cost + j, sizeof c);
    Vec s = (x - vlo) * vinv;
    s = s < zero ? zero : s;
    const Vec s_cell = s > vmax ? vmax : s;
    const Index i = __builtin_convertvector(s_cell, Index);
    const Vec t = s - __builtin_convertvector(i, Vec);
    const Vec j0 = Vec{table[i[0]], table[i[1]], table[i[2]], table[i[3]]};
    const Vec j1 = Vec{table[i[0] + 1], table[i[1] + 1], table[i[2] + 1], table[i[3] + 1]};
    const Vec v = c + j0 + t * (j1 - j0);
    best = v < best ? v : best;
  }
  double m = std::min(std::min(best[0], best[1]), std::min(best[2], best[3]));
  for (; j < count; ++j) {
    const double s = std::clamp((x_next[j] - lo) * inverse_step, 0.0, static_cast<double>(last));
    const int i = std::min(static_cast<int>(s), last - 1);
    const double t = s - i;
    m = std::min(m, cost[j] + table[i] + t * (table[i + 1] - table[i]));
  }
  return m;
}

// One node of the inline-battery floor: the pairs' next SOC from the battery, then the bare
// minimum of cost + J(x_next).
DPEM_SIMD_CLONES double InlineBatteryNodeMinimum(double soc, double ocv, double resistance,
                                                 double h_over_capacity,
                                                 const double* __restrict power,
                                                 const double* __restrict cost, int64_t count,
                                                 const double* __restrict table, double lo,
                                                 double inverse_step, int last) {
  const Vec vlo = Splat(lo), vinv = Splat(inverse_step), zero = Splat(0.0);
  const Vec vmax = Splat(last - 1.0), vtop = Splat(static_cast<double>(last));
  const Vec u = Splat(ocv), u2 = Splat(ocv * ocv), four_r = Splat(4.0 * resistance);
  const Vec inv_two_r = Splat(0.5 / resistance), x = Splat(soc), hq = Splat(h_over_capacity);
  const Vec inf = Splat(__builtin_inf());
  Vec best = inf;
  int64_t j = 0;
  for (; j + 4 <= count; j += 4) {
    Vec p, c;
    std::memcpy(&p, power + j, sizeof p);
    std::memcpy(&c, cost + j, sizeof c);
    const Vec d = u2 - four_r * p;
    Vec root;
    for (int l = 0; l < 4; ++l) root[l] = __builtin_sqrt(d[l] > 0.0 ? d[l] : 0.0);
    const Vec current = (u - root) * inv_two_r;
    const Vec next = x - hq * current;
    Vec s = (next - vlo) * vinv;
    s = s < zero ? zero : s;
    s = s > vtop ? vtop : s;
    const Vec s_cell = s > vmax ? vmax : s;
    const Index i = __builtin_convertvector(s_cell, Index);
    const Vec t = s - __builtin_convertvector(i, Vec);
    const Vec j0 = Vec{table[i[0]], table[i[1]], table[i[2]], table[i[3]]};
    const Vec j1 = Vec{table[i[0] + 1], table[i[1] + 1], table[i[2] + 1], table[i[3] + 1]};
    const Vec v = d < zero ? inf : c + j0 + t * (j1 - j0);
    best = v < best ? v : best;
  }
  double m = std::min(std::min(best[0], best[1]), std::min(best[2], best[3]));
  for (; j < count; ++j) {
    const double d = ocv * ocv - 4.0 * resistance * power[j];
    if (d < 0.0) continue;
    const double next = soc - h_over_capacity * (ocv - std::sqrt(d)) * (0.5 / resistance);
    const double s = std::clamp((next - lo) * inverse_step, 0.0, static_cast<double>(last));
    const int i = std::min(static_cast<int>(s), last - 1);
    const double t = s - i;
    m = std::min(m, cost[j] + table[i] + t * (table[i + 1] - table[i]));
  }
  return m;
}

// The stage of the cycle with the largest wheel torque (exogenous column 3 of the HEV problems;
// the middle stage otherwise): every input matters there.
int HighDemandStage(const dp::Problem& problem) {
  int k = problem.num_stages / 2;
  if (problem.exogenous.cols() > 3) {
    double most = -INFINITY;
    for (int s = 0; s < problem.num_stages; ++s) {
      if (problem.exogenous(s, 3) > most) {
        most = problem.exogenous(s, 3);
        k = s;
      }
    }
  }
  return k;
}

// One stage's pairs, evaluated by the problem's model at a stage of high demand.
struct PrecomputedStage {
  int64_t nodes = 0, nu = 0;
  std::vector<double> x_next, cost;
  std::vector<uint8_t> feasible;
};

PrecomputedStage Precompute(const dp::Problem& problem) {
  const dp::Model& model = *problem.model;
  const dp::Axis& axis = problem.grid.axis(0);
  const int64_t nodes = problem.grid.num_nodes();
  const int64_t nu = problem.inputs.num_combinations();
  const int64_t pairs = nodes * nu;

  const dp::Stage stage = problem.StageAt(HighDemandStage(problem));

  const GridInputs grid_inputs(problem);
  const std::vector<std::vector<double>>& grid_u = grid_inputs.values;
  const dp::InputSet inputs = grid_inputs.set();
  std::vector<double> stage_values(static_cast<std::size_t>(model.num_stage_values() * nu));
  model.PrepareStage(stage, inputs, stage_values.data());
  // The model's state-only part, for a model that has one.
  std::vector<double> node_values(static_cast<std::size_t>(model.num_node_values() * nodes));
  if (!node_values.empty()) {
    const double* points = axis.points().data();
    model.PrepareNodes(stage, dp::StateSet{nodes, &points}, node_values.data());
  }

  const auto sp = static_cast<std::size_t>(pairs);
  std::vector<double> x(sp), x_next(sp), cost(sp);
  std::vector<std::vector<double>> u_pairs(grid_u.size(), std::vector<double>(sp));
  std::vector<int32_t> index(sp);
  std::vector<uint8_t> feasible(sp, 1);
  for (int64_t p = 0; p < pairs; ++p) {
    x[static_cast<std::size_t>(p)] = axis[static_cast<int>(p / nu)];
    index[static_cast<std::size_t>(p)] = static_cast<int32_t>(p % nu);
    for (std::size_t j = 0; j < grid_u.size(); ++j)
      u_pairs[j][static_cast<std::size_t>(p)] = grid_u[j][static_cast<std::size_t>(p % nu)];
  }
  const double* x_ptr = x.data();
  double* x_next_ptr = x_next.data();
  std::vector<const double*> u_ptrs;
  for (auto& v : u_pairs) u_ptrs.push_back(v.data());
  dp::PairSet set;
  set.size = pairs;
  set.num_set_states = nodes;
  set.num_set_inputs = nu;
  set.x = &x_ptr;
  set.u = u_ptrs.data();
  set.input_index = index.data();
  set.stage_values = stage_values.data();
  set.stage_values_stride = nu;
  set.node_values = node_values.empty() ? nullptr : node_values.data();
  set.node_values_stride = nodes;
  set.x_next = &x_next_ptr;
  set.cost = cost.data();
  set.feasible = feasible.data();
  model.Evaluate(stage, set);
  PrecomputedStage out;
  out.nodes = nodes;
  out.nu = nu;
  out.x_next = std::move(x_next);
  out.cost = std::move(cost);
  out.feasible = std::move(feasible);
  return out;
}

}  // namespace

double KernelFloorSeconds(const dp::Problem& problem, int threads) {
  PrecomputedStage pre = Precompute(problem);
  const dp::Axis& axis = problem.grid.axis(0);
  const int64_t nodes = pre.nodes, nu = pre.nu;
  std::vector<double>& x_next = pre.x_next;
  std::vector<double>& cost = pre.cost;
  for (std::size_t p = 0; p < cost.size(); ++p) {
    if (!pre.feasible[p]) cost[p] = INFINITY;  // the floor knows no rules: infeasible costs +inf
  }
  std::vector<double> current(static_cast<std::size_t>(nodes), 0.0),
      next(static_cast<std::size_t>(nodes), 0.0);
  const double lo = axis.lo(), inverse_step = 1.0 / (axis[1] - axis[0]);
  const int last = axis.size() - 1;
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < problem.num_stages; ++s) {
    const double* table = next.data();
    double* out = current.data();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int64_t node = 0; node < nodes; ++node) {
      const double m = NodeMinimum(x_next.data() + node * nu, cost.data() + node * nu, nu, table,
                                   lo, inverse_step, last);
      out[node] = std::isfinite(m) ? m : 0.0;  // keep the tables finite from stage to stage
    }
    std::swap(current, next);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double KernelWithRulesSeconds(const dp::Problem& problem, int threads) {
  const PrecomputedStage pre = Precompute(problem);
  const dp::Axis& axis = problem.grid.axis(0);
  const int64_t nodes = pre.nodes, nu = pre.nu;
  std::vector<double> current(static_cast<std::size_t>(nodes), 0.0),
      next(static_cast<std::size_t>(nodes), 0.0);
  std::vector<double> cell_pairs(2 * static_cast<std::size_t>(axis.size() - 1));
  dp::detail::UniformKernelStage st;
  st.lower = axis.lo() - problem.bound_tolerance;
  st.upper = axis.hi() + problem.bound_tolerance;
  st.lo = axis.lo();
  st.inverse_step = axis.inverse_step();
  st.last = axis.size() - 1;
  st.infeasible = std::numeric_limits<double>::infinity();
  st.cell_pairs = cell_pairs.data();
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < problem.num_stages; ++s) {
    st.table = next.data();
    for (int i = 0; i < st.last; ++i) {  // as the solver interleaves its table once per stage
      cell_pairs[2 * static_cast<std::size_t>(i)] = next[static_cast<std::size_t>(i)];
      cell_pairs[2 * static_cast<std::size_t>(i) + 1] = next[static_cast<std::size_t>(i) + 1];
    }
    // The kernel's variant as the solver chooses it: no weight tests where the table is finite
    // and has no -0 (UniformKernelStage::plain_cells).
    st.plain_cells =
        dp::detail::AllFiniteAndNoNegativeZero(next.data(), static_cast<int64_t>(next.size()));
    double* out = current.data();
#pragma omp parallel num_threads(threads)
    {
      std::vector<double> values(static_cast<std::size_t>(nu));
      std::vector<uint8_t> deferred(static_cast<std::size_t>(nu));
#pragma omp for schedule(static)
      for (int64_t node = 0; node < nodes; ++node) {
        const int64_t first = node * nu;
        const dp::detail::UniformKernelResult r = dp::detail::UniformValues(
            st, pre.x_next.data() + first, pre.cost.data() + first, pre.feasible.data() + first, nu,
            values.data(), deferred.data());
        out[node] = std::isfinite(r.best) ? r.best : 0.0;
      }
    }
    std::swap(current, next);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double InlineBatteryFloorSeconds(const dp::Problem& problem, int threads) {
  const dp::Model& model = *problem.model;
  const dp::Axis& axis = problem.grid.axis(0);
  const int64_t nodes = problem.grid.num_nodes();
  const int64_t nu = problem.inputs.num_combinations();
  const GridInputs grid_inputs(problem);
  const dp::InputSet inputs = grid_inputs.set();
  std::vector<double> stage_values(static_cast<std::size_t>(model.num_stage_values() * nu));
  const dp::Stage stage = problem.StageAt(HighDemandStage(problem));
  model.PrepareStage(stage, inputs, stage_values.data());
  std::vector<double> power(stage_values.begin(), stage_values.begin() + nu);
  std::vector<double> cost(stage_values.begin() + nu, stage_values.begin() + 2 * nu);
  for (int64_t c = 0; c < nu; ++c) {
    const auto i = static_cast<std::size_t>(c);
    if (stage_values[static_cast<std::size_t>(2 * nu + c)] == 0.0) cost[i] = INFINITY;
  }
  // A 40-module NiMH pack, roughly: OCV 290 to 330 V, resistance 1.5 to 0.9 ohm over the SOC.
  std::vector<double> ocv(static_cast<std::size_t>(nodes)), resistance(ocv.size());
  for (int64_t n = 0; n < nodes; ++n) {
    const double soc = axis[static_cast<int>(n)];
    ocv[static_cast<std::size_t>(n)] = 290.0 + 40.0 * soc;
    resistance[static_cast<std::size_t>(n)] = 1.5 - 0.6 * soc;
  }
  const double h_over_capacity = problem.h / (6.5 * 3600.0);
  std::vector<double> current(static_cast<std::size_t>(nodes), 0.0),
      next(static_cast<std::size_t>(nodes), 0.0);
  const double lo = axis.lo(), inverse_step = 1.0 / (axis[1] - axis[0]);
  const int last = axis.size() - 1;
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < problem.num_stages; ++s) {
    const double* table = next.data();
    double* out = current.data();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int64_t node = 0; node < nodes; ++node) {
      const auto n = static_cast<std::size_t>(node);
      const double m = InlineBatteryNodeMinimum(axis[static_cast<int>(node)], ocv[n], resistance[n],
                                                h_over_capacity, power.data(), cost.data(), nu,
                                                table, lo, inverse_step, last);
      out[node] = std::isfinite(m) ? m : 0.0;
    }
    std::swap(current, next);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace dpem::bench
