// The backward sweep J_k(x) = min_u [ g_k(x, u) + J_k+1(f_k(x, u)) ], in the set implementation
// (blocks of pairs, threads over blocks) and the scalar reference (one pair at a time).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "dpem/dp/options.hpp"
#include "dpem/dp/policy_table.hpp"
#include "dpem/dp/problem.hpp"
#include "dpem/dp/solution.hpp"

namespace dpem::dp::detail {

struct BackwardResult {
  std::shared_ptr<PolicyTable> policy;
  std::shared_ptr<CostToGoTables> tables;        // every stage, when stored
  std::shared_ptr<CostToGoTables> level_tables;  // level set: V of every stage, when stored
  std::shared_ptr<BoundaryLines> lines;          // boundary line
  std::vector<double> initial_table;             // J_0, always kept
  std::vector<double> initial_level;             // level set: V_0, always kept
  // The last stage at which every node is infeasible (the sweep stops there), or -1.
  int infeasible_stage = -1;
  // Level set: the last stage at which no node has V <= 0 (the sweep goes on, since the
  // cost-to-go stays finite; the forward run decides), or -1.
  int unreachable_stage = -1;
  int64_t pairs_evaluated = 0;
  int64_t workspace_bytes = 0;
  int64_t line_evaluations = 0;  // states evaluated to find the boundary lines
  int resumed_stage = -1;        // Options::checkpoint: the stage the sweep resumed after
  int checkpoints_written = 0;
  int64_t exchange_bytes = 0;     // Options::distribution: table entries received, in bytes
  double exchange_seconds = 0.0;  // and the time spent in the exchanges
};

// Bytes of the tables and workspace a sweep allocates (the memory check runs before any of it).
struct BackwardFootprint {
  int64_t table_bytes = 0;
  int64_t workspace_bytes = 0;
  int64_t states_per_block = 1;
};
BackwardFootprint EstimateFootprint(const Problem& problem, const Options& options, int threads,
                                    bool store_tables);

BackwardResult BackwardSet(const Problem& problem, const Options& options, int threads,
                           bool store_tables);
BackwardResult BackwardScalar(const Problem& problem, const Options& options, bool store_tables);

}  // namespace dpem::dp::detail
