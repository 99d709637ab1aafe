#include "nd_floor.hpp"

// The floor passes vectors only between inlined functions; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "dpem/dp/model.hpp"
#include "dpem/dp/simd_clones.hpp"
#include "grid_inputs.hpp"

namespace dpem::bench {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The constant-shift stand-in of the problem's model: the model evaluated at one node of the
// stage with the largest wheel torque (exogenous column 3 of the HEV problems; the middle stage
// otherwise).
struct Shifts {
  int64_t nu = 0;
  std::vector<std::vector<double>> next;  // per state: the shift (continuous) or the label
  std::vector<double> cost;
};

Shifts ModelShifts(const dp::Problem& problem) {
  const dp::Model& model = *problem.model;
  const int dims = problem.grid.dims();
  const int64_t nu = problem.inputs.num_combinations();
  int k = problem.num_stages / 2;
  if (problem.exogenous.cols() > 3) {
    double most = -kInf;
    for (int s = 0; s < problem.num_stages; ++s) {
      if (problem.exogenous(s, 3) > most) {
        most = problem.exogenous(s, 3);
        k = s;
      }
    }
  }
  const dp::Stage stage = problem.StageAt(k);
  const auto n = static_cast<std::size_t>(nu);
  const GridInputs grid_inputs(problem);
  const dp::InputSet inputs = grid_inputs.set();
  std::vector<double> stage_values(static_cast<std::size_t>(model.num_stage_values()) * n);
  model.PrepareStage(stage, inputs, stage_values.data());
  std::vector<double> node(static_cast<std::size_t>(dims));
  problem.grid.NodeValues(problem.grid.num_nodes() / 2, node.data());
  std::vector<std::vector<double>> x(static_cast<std::size_t>(dims), std::vector<double>(n));
  std::vector<std::vector<double>> x_next = x;
  for (int i = 0; i < dims; ++i) std::fill(x[i].begin(), x[i].end(), node[i]);
  std::vector<int32_t> index(n);
  for (int64_t c = 0; c < nu; ++c) index[static_cast<std::size_t>(c)] = static_cast<int32_t>(c);
  std::vector<const double*> x_ptrs;
  std::vector<double*> x_next_ptrs;
  for (int i = 0; i < dims; ++i) {
    x_ptrs.push_back(x[i].data());
    x_next_ptrs.push_back(x_next[i].data());
  }
  Shifts s;
  s.nu = nu;
  s.cost.resize(n);
  std::vector<uint8_t> feasible(n, 1);
  dp::PairSet set;
  set.size = nu;
  set.num_set_states = 1;
  set.num_set_inputs = nu;
  set.x = x_ptrs.data();
  set.u = grid_inputs.pointers.data();
  set.input_index = index.data();
  set.stage_values = stage_values.data();
  set.stage_values_stride = nu;
  set.x_next = x_next_ptrs.data();
  set.cost = s.cost.data();
  set.feasible = feasible.data();
  model.Evaluate(stage, set);
  for (int i = 0; i < dims; ++i) {
    std::vector<double> next(n);
    for (std::size_t c = 0; c < n; ++c) {
      const double y = x_next[i][c];
      next[c] = problem.grid.axis(i).is_discrete() ? y : y - node[i];
      if (!std::isfinite(next[c])) next[c] = 0.0;
    }
    s.next.push_back(std::move(next));
  }
  for (double& c : s.cost) c = std::isfinite(c) ? c : 1.0;
  return s;
}

struct FloorAxis {
  double lo, inverse_step;
  int last;
  int64_t stride;
};

// The floor's vectors (GCC's vector extensions: AVX2 or AVX-512VL in those clones, SSE2 halves
// otherwise).
using Vec = double __attribute__((vector_size(32)));
using Mask = int64_t __attribute__((vector_size(32)));
using Index = int32_t __attribute__((vector_size(16)));  // converts from Vec in one instruction

inline __attribute__((always_inline)) Vec Splat(double v) { return Vec{v, v, v, v}; }
inline __attribute__((always_inline)) Index SplatIndex(int32_t v) { return Index{v, v, v, v}; }

// One node's least J + g among the inputs with V <= 0 (else the least V's), its V and input.
struct NodeFloor {
  double j, v;
  uint32_t u;
};

// One node of the floor: C continuous (uniform) states at x, the discrete ones folded into a
// per-input offset; four inputs per step, each lane locating its cell, weighting its 2^C corners
// of J and V in one pass and keeping its own first least value, the lanes merged at the end (the
// first input among equal values, as one input at a time would). The tail one input at a time
// with the same operations.
template <int C>
inline __attribute__((always_inline)) NodeFloor FloorNodeBody(
    const FloorAxis* axes, const double* x, const double* const* shift, const int32_t* offset,
    const double* cost, int64_t nu, const double* __restrict j_next,
    const double* __restrict v_next) {
  const Vec zero = Splat(0.0), one = Splat(1.0), inf = Splat(kInf);
  Vec at[C], lo[C], inverse_step[C], top[C];
  Index last_cell[C], stride[C];
  for (int i = 0; i < C; ++i) {
    at[i] = Splat(x[i]);
    lo[i] = Splat(axes[i].lo);
    inverse_step[i] = Splat(axes[i].inverse_step);
    top[i] = Splat(static_cast<double>(axes[i].last));
    last_cell[i] = SplatIndex(axes[i].last - 1);
    stride[i] = SplatIndex(static_cast<int32_t>(axes[i].stride));
  }
  Vec best = inf, best_u = Splat(-1.0), least_v = inf, least_value = inf, least_u = Splat(-1.0);
  Vec lane_u = Vec{0.0, 1.0, 2.0, 3.0};
  int64_t u = 0;
  for (; u + 4 <= nu; u += 4) {
    Index base;
    std::memcpy(&base, offset + u, sizeof base);
    Vec t[C];
    for (int i = 0; i < C; ++i) {
      Vec d;
      std::memcpy(&d, shift[i] + u, sizeof d);
      Vec s = (at[i] + d - lo[i]) * inverse_step[i];
      s = s < zero ? zero : s;
      s = s > top[i] ? top[i] : s;
      Index cell = __builtin_convertvector(s, Index);
      cell = cell > last_cell[i] ? last_cell[i] : cell;
      t[i] = s - __builtin_convertvector(cell, Vec);
      base += cell * stride[i];
    }
    Vec j = zero, v = zero;
    for (int c = 0; c < (1 << C); ++c) {
      Vec w = one;
      Index corner = base;
      for (int i = 0; i < C; ++i) {
        const bool up = (c >> i) & 1;
        w *= up ? t[i] : one - t[i];
        if (up) corner += stride[i];
      }
      const Vec jc =
          Vec{j_next[corner[0]], j_next[corner[1]], j_next[corner[2]], j_next[corner[3]]};
      const Vec vc =
          Vec{v_next[corner[0]], v_next[corner[1]], v_next[corner[2]], v_next[corner[3]]};
      j += w * jc;
      v += w * vc;
    }
    Vec g;
    std::memcpy(&g, cost + u, sizeof g);
    const Vec value = g + j;
    const Mask better = (v <= zero) & (value < best);
    best = better ? value : best;
    best_u = better ? lane_u : best_u;
    const Mask lower = v < least_v;
    least_v = lower ? v : least_v;
    least_value = lower ? value : least_value;
    least_u = lower ? lane_u : least_u;
    lane_u += Splat(4.0);
  }
  double b = kInf, lv = kInf, lval = kInf;
  int64_t bu = -1, lu = -1;
  for (int l = 0; l < 4; ++l) {
    const auto lb = static_cast<int64_t>(best_u[l]), ll = static_cast<int64_t>(least_u[l]);
    if (lb >= 0 && (best[l] < b || (best[l] == b && lb < bu))) {
      b = best[l];
      bu = lb;
    }
    if (ll >= 0 && (least_v[l] < lv || (least_v[l] == lv && ll < lu))) {
      lv = least_v[l];
      lval = least_value[l];
      lu = ll;
    }
  }
  for (; u < nu; ++u) {
    int64_t base = offset[u];
    double t[C];
    for (int i = 0; i < C; ++i) {
      double s = (x[i] + shift[i][u] - axes[i].lo) * axes[i].inverse_step;
      s = s < 0.0 ? 0.0 : s;
      s = s > axes[i].last ? axes[i].last : s;
      const int cell = std::min(static_cast<int>(s), axes[i].last - 1);
      t[i] = s - cell;
      base += cell * axes[i].stride;
    }
    double j = 0.0, v = 0.0;
    for (int c = 0; c < (1 << C); ++c) {
      double w = 1.0;
      int64_t corner = base;
      for (int i = 0; i < C; ++i) {
        const bool up = (c >> i) & 1;
        w *= up ? t[i] : 1.0 - t[i];
        if (up) corner += axes[i].stride;
      }
      j += w * j_next[corner];
      v += w * v_next[corner];
    }
    const double value = cost[u] + j;
    if (v <= 0.0 && value < b) {
      b = value;
      bu = u;
    }
    if (v < lv) {
      lv = v;
      lval = value;
      lu = u;
    }
  }
  return {bu >= 0 ? b : lval, lv, static_cast<uint32_t>(bu >= 0 ? bu : lu)};
}

#define DPEM_FLOOR_NODE(NAME, C)                                                                 \
  DPEM_SIMD_CLONES NodeFloor NAME(                                                               \
      const FloorAxis* axes, const double* x, const double* const* shift, const int32_t* offset, \
      const double* cost, int64_t nu, const double* j_next, const double* v_next) {              \
    return FloorNodeBody<C>(axes, x, shift, offset, cost, nu, j_next, v_next);                   \
  }
DPEM_FLOOR_NODE(FloorNode1, 1)
DPEM_FLOOR_NODE(FloorNode2, 2)
#undef DPEM_FLOOR_NODE

// One stage of the floor over nodes [0, nodes), the nodes shared by the threads statically.
void FloorStage(const FloorAxis* axes, int continuous, const double* const* node_values,
                int64_t nodes, const double* const* shift, const int32_t* offset,
                const double* cost, int64_t nu, const double* j_next, const double* v_next,
                double* j_out, double* v_out, uint32_t* policy, int threads) {
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int64_t n = 0; n < nodes; ++n) {
    double x[2];
    for (int i = 0; i < continuous; ++i) x[i] = node_values[i][n];
    const NodeFloor r = continuous == 1
                            ? FloorNode1(axes, x, shift, offset, cost, nu, j_next, v_next)
                            : FloorNode2(axes, x, shift, offset, cost, nu, j_next, v_next);
    j_out[n] = r.j;
    v_out[n] = r.v;
    policy[n] = r.u;
  }
}

}  // namespace

double MultiStateFloorSeconds(const dp::Problem& problem, int threads) {
  const Shifts s = ModelShifts(problem);
  const dp::StateGrid& grid = problem.grid;
  const int64_t nodes = grid.num_nodes();
  std::vector<FloorAxis> axes;
  std::vector<const double*> shift;
  std::vector<std::vector<double>> node_values;
  std::vector<int64_t> label_offset(static_cast<std::size_t>(s.nu), 0);
  for (int i = 0; i < grid.dims(); ++i) {
    const dp::Axis& a = grid.axis(i);
    if (a.is_discrete()) {
      for (int64_t u = 0; u < s.nu; ++u) {
        const int node = std::max(0, a.Nearest(s.next[i][static_cast<std::size_t>(u)]));
        label_offset[static_cast<std::size_t>(u)] += node * grid.stride(i);
      }
      continue;
    }
    const double step = (a.hi() - a.lo()) / (a.size() - 1);
    axes.push_back({a.lo(), 1.0 / step, a.size() - 1, grid.stride(i)});
    shift.push_back(s.next[i].data());
    std::vector<double> values(static_cast<std::size_t>(nodes));
    for (int64_t n = 0; n < nodes; ++n) values[static_cast<std::size_t>(n)] = a[grid.Index(n, i)];
    node_values.push_back(std::move(values));
  }
  if (axes.empty() || axes.size() > 2) return NAN;  // the floor has 1 or 2 continuous states
  std::vector<const double*> node_ptrs;
  for (auto& v : node_values) node_ptrs.push_back(v.data());
  const std::vector<int32_t> offsets(label_offset.begin(), label_offset.end());
  const auto sn = static_cast<std::size_t>(nodes);
  std::vector<double> j[2] = {std::vector<double>(sn, 0.0), std::vector<double>(sn, 0.0)};
  std::vector<double> v[2] = {std::vector<double>(sn, -1.0), std::vector<double>(sn, -1.0)};
  std::vector<uint32_t> policy(sn * static_cast<std::size_t>(problem.num_stages));
  const auto start = std::chrono::steady_clock::now();
  for (int k = problem.num_stages - 1; k >= 0; --k) {
    const int in = k & 1, out = in ^ 1;
    uint32_t* p = policy.data() + static_cast<std::size_t>(k) * sn;
    FloorStage(axes.data(), static_cast<int>(axes.size()), node_ptrs.data(), nodes, shift.data(),
               offsets.data(), s.cost.data(), s.nu, j[in].data(), v[in].data(), j[out].data(),
               v[out].data(), p, threads);
  }
  return Seconds(start);
}

namespace {

// The model's loop, a free function (a virtual function cannot be cloned) whose pointers are
// parameters (GCC honours __restrict on parameters, not on local pointers).
DPEM_SIMD_CLONES void GenericPairs(double h, const double* __restrict x0,
                                   const double* __restrict x1, const double* __restrict u0,
                                   const double* __restrict u1, double* __restrict y0,
                                   double* __restrict y1, double* __restrict c, int64_t n) {
  for (int64_t i = 0; i < n; ++i) {
    y0[i] = x0[i] + h * (0.5 * x1[i] + 0.5 * u0[i]);
    y1[i] = x1[i] + h * (u1[i] - 0.4 * x1[i] * x0[i]);
    const double d = x0[i] - 0.3;
    c[i] = h * (u0[i] * u0[i] + u1[i] * u1[i] + d * d);
  }
}

class GenericModel final : public dp::Model {
 public:
  int num_states() const override { return 2; }
  int num_inputs() const override { return 2; }
  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override {
    GenericPairs(s.h, p.x[0], p.x[1], p.u[0], p.u[1], p.x_next[0], p.x_next[1], p.cost, p.size);
  }
};

constexpr double kBoxLo[2] = {0.70, 0.20}, kBoxHi[2] = {0.72, 0.25};

}  // namespace

dp::Problem GenericTwoState::Make() const {
  dp::Problem p;
  p.model = std::make_shared<GenericModel>();
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.0, 1.0, nodes), dp::Axis::Uniform(0.0, 1.0, nodes)},
                         {"x0", "x1"});
  p.inputs =
      dp::InputGrid({dp::Input::Continuous("u0", dp::Axis::Uniform(-1.0, 1.0, input_points)),
                     dp::Input::Continuous("u1", dp::Axis::Uniform(-1.0, 1.0, input_points))});
  p.num_stages = stages;
  p.h = h;
  p.final_lower = Eigen::Vector2d(kBoxLo[0], kBoxLo[1]);
  p.final_upper = Eigen::Vector2d(kBoxHi[0], kBoxHi[1]);
  p.initial_state = Eigen::Vector2d(0.2, 0.5);
  return p;
}

NaiveResult NaiveGenericSolve(const GenericTwoState& g) {
  // The whole solver: tables, the sweep, the level-set rule, a look-up of J_0.
  const int n = g.nodes, m = g.input_points;
  const double dx = 1.0 / (n - 1), du = 2.0 / (m - 1), tol = 1e-9;
  std::vector<double> J(static_cast<std::size_t>(n * n), 0.0), V(J.size()), Jn(J.size()),
      Vn(J.size());
  auto box_distance = [&](double a, double b) {
    return std::max(
        {kBoxLo[0] - tol - a, a - kBoxHi[0] - tol, kBoxLo[1] - tol - b, b - kBoxHi[1] - tol});
  };
  auto bilinear = [&](const std::vector<double>& T, double a, double b) {
    const double sa = std::clamp(a, 0.0, 1.0) / dx, sb = std::clamp(b, 0.0, 1.0) / dx;
    const int ia = std::min(static_cast<int>(sa), n - 2),
              ib = std::min(static_cast<int>(sb), n - 2);
    const double ta = sa - ia, tb = sb - ib;
    const double* r0 = &T[static_cast<std::size_t>(ib * n + ia)];
    const double* r1 = r0 + n;
    return (1 - tb) * ((1 - ta) * r0[0] + ta * r0[1]) + tb * ((1 - ta) * r1[0] + ta * r1[1]);
  };
  const auto start = std::chrono::steady_clock::now();
  for (int k = g.stages - 1; k >= 0; --k) {
    const bool last = k == g.stages - 1;
    for (int i1 = 0; i1 < n; ++i1) {
      for (int i0 = 0; i0 < n; ++i0) {
        const double x0 = i0 * dx, x1 = i1 * dx;
        double best = kInf, least_v = kInf, least_value = kInf;
        for (int a = 0; a < m; ++a) {
          for (int b = 0; b < m; ++b) {
            const double u0 = -1.0 + b * du, u1 = -1.0 + a * du;
            const double y0 = x0 + g.h * (0.5 * x1 + 0.5 * u0);
            const double y1 = x1 + g.h * (u1 - 0.4 * x1 * x0);
            const double d = x0 - 0.3;
            const double c = g.h * (u0 * u0 + u1 * u1 + d * d);
            const double off = std::max({-y0, y0 - 1.0, -y1, y1 - 1.0});
            double v = last ? box_distance(y0, y1) : bilinear(V, y0, y1);
            if (off > 0.0) v = std::max(v, off);
            const double value = c + (last ? 0.0 : bilinear(J, y0, y1));
            if (v <= 0.0 && value < best) best = value;
            if (v < least_v) {
              least_v = v;
              least_value = value;
            }
          }
        }
        const auto node = static_cast<std::size_t>(i1 * n + i0);
        Jn[node] = best < kInf ? best : least_value;
        Vn[node] = least_v;
      }
    }
    J.swap(Jn);
    V.swap(Vn);
  }
  NaiveResult r;
  r.seconds = Seconds(start);
  r.cost_to_go_initial = bilinear(J, 0.2, 0.5);
  return r;
}

}  // namespace dpem::bench
