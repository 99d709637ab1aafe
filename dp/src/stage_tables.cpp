#include "detail/stage_tables.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace dpem::dp::detail {

namespace {

std::shared_ptr<CostToGoTables> MakeTables(int stages, int64_t first, int64_t nodes, double fill) {
  auto t = std::make_shared<CostToGoTables>();
  t->num_stages = stages;
  t->first_node = first;
  t->num_nodes = nodes;
  t->values.assign(static_cast<std::size_t>((stages + 1) * nodes), fill);
  return t;
}

std::vector<int64_t> SlabsOf(const Problem& problem, const Options& options) {
  const int ranks = options.distribution ? options.distribution->size() : 1;
  return NodeSlabs(problem.grid.num_nodes(), ranks);
}

// The policy and stored tables of the nodes [first, end) (all of them for one process).
BackwardResult MakeResult(const Problem& problem, const Options& options, bool store, int64_t first,
                          int64_t end) {
  BackwardResult r;
  const int n = problem.num_stages;
  const int64_t nodes = problem.grid.num_nodes();
  const int64_t slab = end - first;
  r.policy = std::make_shared<PolicyTable>(n, slab, problem.inputs.num_combinations());
  if (store) r.tables = MakeTables(n, first, slab, options.infeasible_cost);
  if (store && options.boundary == Boundary::kLevelSet) {
    r.level_tables = MakeTables(n, first, slab, std::numeric_limits<double>::infinity());
  }
  if (options.boundary == Boundary::kLine) {
    auto lines = std::make_shared<BoundaryLines>();
    const auto stages = static_cast<std::size_t>(n + 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    lines->lower.assign(stages, nan);
    lines->upper.assign(stages, nan);
    lines->lower_active.assign(stages, 0);
    lines->upper_active.assign(stages, 0);
    lines->lower_cost.assign(stages, options.infeasible_cost);
    lines->upper_cost.assign(stages, options.infeasible_cost);
    lines->lower_input.assign(static_cast<std::size_t>(n), PolicyTable::kInfeasible);
    lines->upper_input.assign(static_cast<std::size_t>(n), PolicyTable::kInfeasible);
    lines->respaced = options.respace_between_lines;
    lines->num_points = static_cast<int>(nodes);
    // Stage N: the final box within the grid and the bounds of N.
    lines->lower[static_cast<std::size_t>(n)] =
        std::max(problem.LowerBound(n, 0), problem.FinalLower(0));
    lines->upper[static_cast<std::size_t>(n)] =
        std::min(problem.UpperBound(n, 0), problem.FinalUpper(0));
    lines->lower_active[static_cast<std::size_t>(n)] =
        problem.FinalLower(0) > problem.LowerBound(n, 0);
    lines->upper_active[static_cast<std::size_t>(n)] =
        problem.FinalUpper(0) < problem.UpperBound(n, 0);
    r.lines = std::move(lines);
  }
  return r;
}

}  // namespace

StageTables::StageTables(const Problem& problem, const Options& options, bool store_tables)
    : problem_(problem),
      options_(options),
      infeasible_(options.infeasible_cost),
      store_(store_tables),
      level_set_(options.boundary == Boundary::kLevelSet),
      nodes_(problem.grid.num_nodes()),
      distribution_(options.distribution.get()),
      slabs_(SlabsOf(problem, options)),
      first_(distribution_ ? slabs_[static_cast<std::size_t>(distribution_->rank())] : 0),
      end_(distribution_ ? slabs_[static_cast<std::size_t>(distribution_->rank()) + 1] : nodes_),
      rolling_(!store_tables || distribution_ != nullptr),
      result_(MakeResult(problem, options, store_tables, first_, end_)),
      points_(problem, result_.lines.get()) {
  if (rolling_) {
    for (auto& b : buffers_) b.assign(static_cast<std::size_t>(nodes_), infeasible_);
    if (level_set_) {
      for (auto& b : level_buffers_) {
        b.assign(static_cast<std::size_t>(nodes_), std::numeric_limits<double>::infinity());
      }
    }
  }
}

double* StageTables::table(int k) {
  if (!rolling_) return result_.tables->values.data() + static_cast<std::size_t>(k * nodes_);
  return buffers_[k & 1].data();
}

double* StageTables::level(int k) {
  if (!level_set_) return nullptr;
  if (!rolling_) {
    return result_.level_tables->values.data() + static_cast<std::size_t>(k * nodes_);
  }
  return level_buffers_[k & 1].data();
}

int64_t StageTables::ExchangeBytes(const Problem& problem, const Options& options) {
  if (!options.distribution) return 0;
  const int sets = options.boundary == Boundary::kLevelSet ? 2 : 1;
  return (sets * problem.grid.num_nodes() + kExchangeCounters * options.distribution->size()) * 8;
}

void StageTables::Exchange(int k, int64_t* counters) {
  if (distribution_ == nullptr) return;
  const auto t0 = std::chrono::steady_clock::now();
  const int sets = level_set_ ? 2 : 1;
  const int ranks = distribution_->size();
  if (exchange_offsets_.empty()) {
    exchange_offsets_.resize(static_cast<std::size_t>(ranks) + 1);
    for (int r = 0; r <= ranks; ++r) {
      exchange_offsets_[static_cast<std::size_t>(r)] =
          sets * slabs_[static_cast<std::size_t>(r)] + kExchangeCounters * r;
    }
    exchange_.resize(static_cast<std::size_t>(exchange_offsets_.back()));
  }
  // A process's block: its slab of J_k, of V_k, and its counters (exact as doubles below 2^53).
  auto pack = [&](int r, bool in) {
    const int64_t first = slabs_[static_cast<std::size_t>(r)];
    const int64_t size = slabs_[static_cast<std::size_t>(r) + 1] - first;
    double* block = exchange_.data() + exchange_offsets_[static_cast<std::size_t>(r)];
    double* tables[2] = {table(k), level(k)};
    for (int t = 0; t < sets; ++t) {
      double* slab = tables[t] + first;
      if (in) {
        std::copy_n(slab, size, block + t * size);
      } else {
        std::copy_n(block + t * size, size, slab);
      }
    }
    return block + sets * size;
  };
  const int rank = distribution_->rank();
  double* own = pack(rank, true);
  for (int c = 0; c < kExchangeCounters; ++c) own[c] = static_cast<double>(counters[c]);
  distribution_->AllGather(exchange_.data(), exchange_offsets_);
  std::fill_n(counters, kExchangeCounters, int64_t{0});
  for (int r = 0; r < ranks; ++r) {
    const double* theirs = r == rank ? own : pack(r, false);
    for (int c = 0; c < kExchangeCounters; ++c) counters[c] += static_cast<int64_t>(theirs[c]);
  }
  result_.exchange_bytes +=
      (exchange_offsets_.back() - (exchange_offsets_[static_cast<std::size_t>(rank) + 1] -
                                   exchange_offsets_[static_cast<std::size_t>(rank)])) *
      8;
  result_.exchange_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  KeepSlab(k);
}

void StageTables::KeepSlab(int k) {
  if (!store_ || !rolling_) return;
  const auto slab = static_cast<std::size_t>(end_ - first_);
  const auto at = static_cast<std::size_t>(k) * slab;
  std::copy_n(table(k) + first_, slab, result_.tables->values.data() + at);
  if (level_set_) std::copy_n(level(k) + first_, slab, result_.level_tables->values.data() + at);
}

bool StageTables::NodeAllowed(int k, const double* x) const {
  if (problem_.state_lower.size() == 0 && problem_.state_upper.size() == 0) return true;
  const double tol = problem_.bound_tolerance;
  for (int i = 0; i < problem_.grid.dims(); ++i) {
    if (x[i] < problem_.LowerBound(k, i) - tol || x[i] > problem_.UpperBound(k, i) + tol) {
      return false;
    }
  }
  return true;
}

NodeResult StageTables::ApplyRules(int k, int64_t point, const double* x, const NodeResult& r,
                                   const LevelArrival& level) const {
  NodeResult out = r;
  if (level_set_) {
    out.level = std::max(r.level, level.Distance(k, x));
    return out;
  }
  bool allowed;
  if (const BoundaryLines* lines = result_.lines.get()) {
    // Re-spaced points and the lines themselves lie between the lines, and the lines within the
    // bounds; a fixed-grid node outside the lines is infeasible whatever the interpolation says.
    const auto ks = static_cast<std::size_t>(k);
    allowed = lines->respaced || point >= nodes_ ||
              (x[0] >= lines->lower[ks] && x[0] <= lines->upper[ks]);
  } else {
    allowed = NodeAllowed(k, x);
  }
  if (!allowed) out = NodeResult{infeasible_, LevelArrival::kInf, PolicyTable::kInfeasible};
  return out;
}

int StageTables::Commit(int k, int64_t point, const NodeResult& r) {
  const bool has_input = r.combination != PolicyTable::kInfeasible;
  const double j = r.cost_to_go < infeasible_ ? r.cost_to_go : infeasible_;
  if (level_set_) {
    table(k)[point] = j;
    level(k)[point] = r.level;
    if (has_input) result_.policy->Set(k, point - first_, r.combination);
    return (has_input && j < infeasible_ ? kHasInput : 0) | (r.level <= 0.0 ? kFeasible : 0);
  }
  const bool feasible = r.cost_to_go < infeasible_ && has_input;
  const int flags = feasible ? kHasInput | kFeasible : 0;
  BoundaryLines* lines = result_.lines.get();
  if (lines != nullptr && point >= nodes_) {
    const auto ks = static_cast<std::size_t>(k);
    const uint32_t input = feasible ? r.combination : PolicyTable::kInfeasible;
    if (point == nodes_) {
      lines->lower_cost[ks] = feasible ? j : infeasible_;
      lines->lower_input[ks] = input;
    } else {
      lines->upper_cost[ks] = feasible ? j : infeasible_;
      lines->upper_input[ks] = input;
    }
    return flags;
  }
  table(k)[point] = feasible ? j : infeasible_;
  if (feasible) result_.policy->Set(k, point - first_, r.combination);
  if (lines != nullptr && lines->respaced) {
    // Re-spaced, the lines are the first and the last point.
    const auto ks = static_cast<std::size_t>(k);
    if (point == 0) {
      lines->lower_cost[ks] = table(k)[point];
      lines->lower_input[ks] = feasible ? r.combination : PolicyTable::kInfeasible;
    }
    if (point == nodes_ - 1) {
      lines->upper_cost[ks] = table(k)[point];
      lines->upper_input[ks] = feasible ? r.combination : PolicyTable::kInfeasible;
    }
  }
  return flags;
}

void StageTables::FillTerminal(NodeMinimizer& minimizer) {
  const int n = problem_.num_stages;
  const int dims = problem_.grid.dims();
  // J_N and V_N at points are always those of the continuous box: a node table of the final box
  // (FinalConstraint::kNodes) is made of them, and the stored tables hold them.
  Options continuous = options_;
  continuous.final_constraint = FinalConstraint::kContinuous;
  Arrival arrival(problem_, continuous, !level_set_);
  arrival.SetStage(n, nullptr, nullptr);
  std::vector<double> x(static_cast<std::size_t>(dims));
  std::vector<const double*> ptrs(static_cast<std::size_t>(dims));
  for (int i = 0; i < dims; ++i)
    ptrs[static_cast<std::size_t>(i)] = &x[static_cast<std::size_t>(i)];
  if (BoundaryLines* lines = result_.lines.get()) {
    const auto ns = static_cast<std::size_t>(n);
    if (lines->lower[ns] <= lines->upper[ns]) {
      x[0] = lines->lower[ns];
      lines->lower_cost[ns] = arrival.At(ptrs.data(), 0);
      x[0] = lines->upper[ns];
      lines->upper_cost[ns] = arrival.At(ptrs.data(), 0);
    }
  }
  const bool node_final = options_.final_constraint == FinalConstraint::kNodes;
  if (!store_ && !node_final) return;
  double* jn = table(n);
  double* vn = level(n);
  for (int64_t point = 0; point < nodes_; ++point) {
    points_.Values(n, point, x.data());
    jn[point] = arrival.At(ptrs.data(), 0);
    if (vn != nullptr) vn[point] = minimizer.level().Distance(n, x.data());
  }
  KeepSlab(n);  // distributed: every process has computed the whole of J_N
}

BackwardResult StageTables::Finish(int infeasible_stage, int unreachable_stage,
                                   int64_t pairs_evaluated, int64_t workspace_bytes) {
  const double* j0 = table(0);
  result_.initial_table.assign(j0, j0 + nodes_);
  if (level_set_) {
    const double* v0 = level(0);
    result_.initial_level.assign(v0, v0 + nodes_);
  }
  result_.infeasible_stage = infeasible_stage;
  result_.unreachable_stage = unreachable_stage;
  result_.pairs_evaluated = pairs_evaluated;
  result_.workspace_bytes = workspace_bytes;
  return std::move(result_);
}

}  // namespace dpem::dp::detail
