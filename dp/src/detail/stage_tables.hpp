// The tables a backward sweep writes, and the per-point rules both implementations share: which
// points the per-stage bounds or the boundary lines exclude, and how a point's minimum is stored.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "detail/backward.hpp"
#include "detail/level_set.hpp"
#include "detail/node_minimizer.hpp"
#include "detail/stage_points.hpp"
#include "dpem/dp/distribution.hpp"

namespace dpem::dp::detail {

class StageTables {
 public:
  StageTables(const Problem& problem, const Options& options, bool store_tables);

  // J_k for k in 0..N (only k and k+1 are valid without storage).
  double* table(int k);
  // V_k, the level set (nullptr unless the level-set method runs).
  double* level(int k);
  // The boundary lines (nullptr unless the boundary-line method runs).
  BoundaryLines* lines() { return result_.lines.get(); }
  const StagePoints& points() const { return points_; }
  PolicyTable& policy() { return *result_.policy; }
  double infeasible() const { return infeasible_; }
  // Whether every stage's J (and V) is kept, or only those of k and k+1.
  bool stores_every_stage() const { return store_; }
  bool level_set() const { return level_set_; }

  // The points this process evaluates: every point, or with Options::distribution its slab of
  // the nodes (slabs()[rank] to slabs()[rank + 1]).
  int64_t first_point() const { return first_; }
  int64_t end_point() const { return end_; }
  const std::vector<int64_t>& slabs() const { return slabs_; }
  // Distributed: fills the other processes' slabs of J_k (and V_k) once this one's are committed,
  // and keeps this slab of them where every stage is stored; `counters` (kExchangeCounters of
  // them) travel with the tables, in one collective a stage, and come back summed over the
  // processes. Does nothing for one process.
  static constexpr int kExchangeCounters = 3;
  void Exchange(int k, int64_t* counters);
  // The bytes of the exchange's buffer under `options` (0 for one process).
  static int64_t ExchangeBytes(const Problem& problem, const Options& options);

  // The rules of stage k on the minimum r found at a point (state x): outside the per-stage
  // bounds or the boundary lines a point is infeasible; for the level set the bounds enter V.
  NodeResult ApplyRules(int k, int64_t point, const double* x, const NodeResult& r,
                        const LevelArrival& level) const;

  // What Commit found at a point.
  enum CommitFlags : int {
    kHasInput = 1,  // some input is feasible (finite cost-to-go); the sweep stops without any
    kFeasible = 2,  // the final box is reachable (for the level set: V <= 0)
  };
  // Stores the result of a point of stage k; returns CommitFlags.
  int Commit(int k, int64_t point, const NodeResult& r);

  // The terminal values: J_N and V_N at the points of stage N (for the stored tables) and the
  // terminal cost on the lines at N.
  void FillTerminal(NodeMinimizer& minimizer);

  // Ends the sweep: keeps J_0 (and V_0) and hands over the results.
  BackwardResult Finish(int infeasible_stage, int unreachable_stage, int64_t pairs_evaluated,
                        int64_t workspace_bytes);

 private:
  // Distributed with every stage stored: this process's slab of J_k (and V_k), from the rolling
  // buffers into the stored tables.
  void KeepSlab(int k);

  bool NodeAllowed(int k, const double* x) const;

  const Problem& problem_;
  Options options_;
  double infeasible_;
  bool store_;
  bool level_set_;
  int64_t nodes_;
  Distribution* distribution_;
  std::vector<int64_t> slabs_;
  int64_t first_, end_;
  // J_k and V_k in the two rolling buffers (every stage's are kept elsewhere, or not at all).
  bool rolling_;
  // Distributed: every process's slabs of J_k (and V_k) and its counters, process after process.
  std::vector<double> exchange_;
  std::vector<int64_t> exchange_offsets_;
  std::vector<double> buffers_[2];
  std::vector<double> level_buffers_[2];
  BackwardResult result_;
  StagePoints points_;
};

}  // namespace dpem::dp::detail
