#include "detail/stage_rows.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace dpem::dp::detail {

namespace {

// A batch's rows of one table take at most this many bytes (and at least one stage).
constexpr int64_t kBatchBytes = int64_t{1} << 20;
constexpr int kMostBatchStages = 64;

// Stages per batch: within kBatchBytes, and at most a sixteenth of the stages per process, so
// that a batch's rows and scratch (2 B N entries) stay below an eighth of what a process keeps of
// the table (N / R entries a stage), and the split saves memory at every size.
int BatchStages(int num_stages, int64_t num_nodes, int ranks) {
  const int64_t most = std::min<int64_t>(kMostBatchStages, (num_stages + 1) / (16 * ranks));
  return static_cast<int>(std::clamp<int64_t>(kBatchBytes / std::max<int64_t>(1, num_nodes * 8), 1,
                                              std::max<int64_t>(1, most)));
}

}  // namespace

int64_t StageRows::BytesFor(const Problem& problem, const Options& options) {
  if (!options.distribution) return 0;
  const int64_t nodes = problem.grid.num_nodes();
  const int64_t rows = BatchStages(problem.num_stages, nodes, options.distribution->size()) * nodes;
  // Each gathered table: its rows and the scratch they are gathered into.
  if (options.forward == ForwardMode::kReoptimize) {
    return 2 * rows * 8 * (options.boundary == Boundary::kLevelSet ? 2 : 1);
  }
  return 2 * rows * PolicyTable::BytesFor(1, 1, problem.inputs.num_combinations());
}

StageRows::StageRows(int num_stages, int64_t num_nodes, int64_t num_combinations,
                     std::shared_ptr<const PolicyTable> policy,
                     std::shared_ptr<const CostToGoTables> cost_to_go,
                     std::shared_ptr<const CostToGoTables> level_set,
                     std::shared_ptr<Distribution> distribution, std::vector<int64_t> node_slabs)
    : num_nodes_(num_nodes),
      policy_(std::move(policy)),
      cost_to_go_(std::move(cost_to_go)),
      level_set_(std::move(level_set)),
      distribution_(std::move(distribution)),
      slabs_(std::move(node_slabs)) {
  if (!distribution_) return;
  const auto r = static_cast<std::size_t>(distribution_->rank());
  first_ = slabs_[r];
  own_ = slabs_[r + 1] - slabs_[r];
  batch_stages_ = BatchStages(num_stages, num_nodes_, distribution_->size());
  const auto rows = static_cast<std::size_t>(batch_stages_ * num_nodes_);
  if (policy_) policy_rows_ = PolicyTable(batch_stages_, num_nodes_, num_combinations);
  if (cost_to_go_) cost_rows_.resize(rows);
  if (level_set_) level_rows_.resize(rows);
}

template <class OwnSlab>
void StageRows::Gather(int k, int last_stage, int width, OwnSlab own, Batch& batch, uint8_t* rows) {
  const auto t0 = std::chrono::steady_clock::now();
  const int count = std::min(batch_stages_, last_stage + 1 - k);
  // Each process's slabs of the batch's stages lie together, so that one collective gathers
  // them; then they are put in rows of every node.
  batch.offsets.resize(slabs_.size());
  for (std::size_t r = 0; r < slabs_.size(); ++r) batch.offsets[r] = slabs_[r] * count;
  batch.scratch.resize(static_cast<std::size_t>(num_nodes_ * count * width));
  const auto w = static_cast<std::size_t>(width);
  for (int j = 0; j < count; ++j) {
    std::memcpy(batch.scratch.data() + static_cast<std::size_t>(first_ * count + j * own_) * w,
                own(k + j), static_cast<std::size_t>(own_) * w);
  }
  distribution_->AllGather(batch.scratch.data(), width, batch.offsets);
  for (std::size_t r = 0; r + 1 < slabs_.size(); ++r) {
    const int64_t first = slabs_[r], size = slabs_[r + 1] - slabs_[r];
    for (int j = 0; j < count; ++j) {
      std::memcpy(rows + static_cast<std::size_t>(j * num_nodes_ + first) * w,
                  batch.scratch.data() + static_cast<std::size_t>(first * count + j * size) * w,
                  static_cast<std::size_t>(size) * w);
    }
  }
  batch.first = k;
  batch.count = count;
  exchange_bytes_ += (num_nodes_ - own_) * count * width;
  exchange_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void StageRows::GatherPolicy(int k) {
  const int width = policy_->bytes_per_entry();
  Gather(
      k, policy_->num_stages() - 1, width,
      [&](int j) { return policy_->StageBytes(j, j + 1).data(); }, policy_batch_,
      policy_rows_.StageBytes(0, batch_stages_).data());
}

const double* StageRows::Row(int k, const CostToGoTables& tables, Batch& batch,
                             std::vector<double>& rows) {
  if (!distribution_) return tables.stage(k);
  if (!batch.Holds(k)) {
    Gather(
        k, tables.num_stages, 8,
        [&](int j) { return reinterpret_cast<const uint8_t*>(tables.stage(j)); }, batch,
        reinterpret_cast<uint8_t*>(rows.data()));
  }
  return rows.data() +
         static_cast<std::size_t>(k - batch.first) * static_cast<std::size_t>(num_nodes_);
}

}  // namespace dpem::dp::detail
