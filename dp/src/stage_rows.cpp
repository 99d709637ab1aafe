#include "detail/stage_rows.hpp"

#include <algorithm>
#include <chrono>

namespace dpem::dp::detail {

StageRows::StageRows(int64_t num_nodes, int64_t num_combinations,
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
  if (policy_) policy_row_ = PolicyTable(1, num_nodes_, num_combinations);
  if (cost_to_go_) cost_row_.resize(static_cast<std::size_t>(num_nodes_));
  if (level_set_) level_row_.resize(static_cast<std::size_t>(num_nodes_));
}

void StageRows::GatherPolicy(int k) {
  const auto t0 = std::chrono::steady_clock::now();
  const int width = policy_->bytes_per_entry();
  const std::span<const uint8_t> own = policy_->StageBytes(k, k + 1);
  std::copy(own.begin(), own.end(), policy_row_.StageBytes(0, 1).data() + first_ * width);
  distribution_->AllGather(policy_row_.StageBytes(0, 1).data(), width, slabs_);
  policy_stage_ = k;
  exchange_bytes_ += (num_nodes_ - own_) * width;
  exchange_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const double* StageRows::Row(int k, const CostToGoTables& tables, std::vector<double>& row,
                             int* stage) {
  if (!distribution_) return tables.stage(k);
  if (*stage != k) {
    const auto t0 = std::chrono::steady_clock::now();
    std::copy_n(tables.stage(k), own_, row.data() + first_);
    distribution_->AllGather(row.data(), slabs_);
    *stage = k;
    exchange_bytes_ += (num_nodes_ - own_) * 8;
    exchange_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return row.data();
}

}  // namespace dpem::dp::detail
