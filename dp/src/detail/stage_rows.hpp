// The policy and the stored cost-to-go as the forward run reads them, one stage at a time: the
// solution's own tables, or of a distributed solve (Options::distribution) the whole rows of a
// batch of stages, gathered from every process's slab when the run first asks for a stage past
// the last batch (one collective per batch, not per stage: where ranks share cores, each
// collective waits for every rank to be scheduled). Every process runs the same forward
// simulation, so all ask for the same stages in the same order.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "dpem/dp/distribution.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/dp/solution.hpp"

namespace dpem::dp::detail {

class StageRows {
 public:
  // `node_slabs` is empty for one process; the tables may be null where the run needs none.
  StageRows(int num_stages, int64_t num_nodes, int64_t num_combinations,
            std::shared_ptr<const PolicyTable> policy,
            std::shared_ptr<const CostToGoTables> cost_to_go,
            std::shared_ptr<const CostToGoTables> level_set,
            std::shared_ptr<Distribution> distribution, std::vector<int64_t> node_slabs);

  // What the rows of a distributed forward run under `options` take (0 for one process): the
  // batches of the tables it reads and their scratch, for the memory estimate and statistics.
  static int64_t BytesFor(const Problem& problem, const Options& options);

  bool has_level_set() const { return level_set_ != nullptr; }
  uint32_t Policy(int k, int64_t node) {
    if (!distribution_) return policy_->Get(k, node);
    if (!policy_batch_.Holds(k)) GatherPolicy(k);
    return policy_rows_.Get(k - policy_batch_.first, node);
  }
  const double* CostToGo(int k) { return Row(k, *cost_to_go_, cost_batch_, cost_rows_); }
  const double* Level(int k) { return Row(k, *level_set_, level_batch_, level_rows_); }

  // What this process received of the others' slabs, in bytes and seconds.
  int64_t exchange_bytes() const { return exchange_bytes_; }
  double exchange_seconds() const { return exchange_seconds_; }

 private:
  // Stages [first, first + count) gathered: rows, stage-major, of `width` bytes per node.
  struct Batch {
    int first = -1, count = 0;
    std::vector<uint8_t> scratch;  // the processes' slabs of the batch, process-major
    std::vector<int64_t> offsets;  // of each process's slabs in `scratch`, in entries
    bool Holds(int k) const { return k >= first && k < first + count; }
  };
  // Gathers the stages from k on (at most batch_stages_, up to last_stage) into `rows`;
  // own(j) is this process's slab of stage j.
  template <class OwnSlab>
  void Gather(int k, int last_stage, int width, OwnSlab own, Batch& batch, uint8_t* rows);
  void GatherPolicy(int k);
  const double* Row(int k, const CostToGoTables& tables, Batch& batch, std::vector<double>& rows);

  int64_t num_nodes_;
  std::shared_ptr<const PolicyTable> policy_;
  std::shared_ptr<const CostToGoTables> cost_to_go_, level_set_;
  std::shared_ptr<Distribution> distribution_;
  std::vector<int64_t> slabs_;
  int64_t first_ = 0, own_ = 0;  // this process's slab
  int batch_stages_ = 1;
  Batch policy_batch_, cost_batch_, level_batch_;
  PolicyTable policy_rows_;  // batch_stages_ stages of every node
  std::vector<double> cost_rows_, level_rows_;
  int64_t exchange_bytes_ = 0;
  double exchange_seconds_ = 0.0;
};

}  // namespace dpem::dp::detail
