// The policy and the stored cost-to-go as the forward run reads them, one stage at a time: the
// solution's own tables, or of a distributed solve (Options::distribution) the whole row of a
// stage, gathered from every process's slab when the run first asks for that stage. Every
// process runs the same forward simulation, so all ask for the same stages in the same order.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "dpem/dp/distribution.hpp"
#include "dpem/dp/solution.hpp"

namespace dpem::dp::detail {

class StageRows {
 public:
  // `node_slabs` is empty for one process; the tables may be null where the run needs none.
  StageRows(int64_t num_nodes, int64_t num_combinations, std::shared_ptr<const PolicyTable> policy,
            std::shared_ptr<const CostToGoTables> cost_to_go,
            std::shared_ptr<const CostToGoTables> level_set,
            std::shared_ptr<Distribution> distribution, std::vector<int64_t> node_slabs);

  bool has_level_set() const { return level_set_ != nullptr; }
  uint32_t Policy(int k, int64_t node) {
    if (!distribution_) return policy_->Get(k, node);
    if (policy_stage_ != k) GatherPolicy(k);
    return policy_row_.Get(0, node);
  }
  const double* CostToGo(int k) { return Row(k, *cost_to_go_, cost_row_, &cost_stage_); }
  const double* Level(int k) { return Row(k, *level_set_, level_row_, &level_stage_); }

  // What this process received of the others' slabs, in bytes and seconds.
  int64_t exchange_bytes() const { return exchange_bytes_; }
  double exchange_seconds() const { return exchange_seconds_; }

 private:
  void GatherPolicy(int k);
  const double* Row(int k, const CostToGoTables& tables, std::vector<double>& row, int* stage);

  int64_t num_nodes_;
  std::shared_ptr<const PolicyTable> policy_;
  std::shared_ptr<const CostToGoTables> cost_to_go_, level_set_;
  std::shared_ptr<Distribution> distribution_;
  std::vector<int64_t> slabs_;
  int64_t first_ = 0, own_ = 0;  // this process's slab
  PolicyTable policy_row_;       // one stage of every node
  std::vector<double> cost_row_, level_row_;
  int policy_stage_ = -1, cost_stage_ = -1, level_stage_ = -1;
  int64_t exchange_bytes_ = 0;
  double exchange_seconds_ = 0.0;
};

}  // namespace dpem::dp::detail
