// What a solve returns: a status with its message, the optimal trajectory, totals, statistics,
// and the policy (and optionally the cost-to-go) for further simulations.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "dpem/dp/boundary_lines.hpp"
#include "dpem/dp/options.hpp"
#include "dpem/dp/policy_table.hpp"
#include "dpem/dp/status.hpp"
#include "dpem/dp/trajectory.hpp"

namespace dpem::dp {

struct Statistics {
  double backward_seconds = 0.0;
  double forward_seconds = 0.0;
  int64_t pairs_evaluated = 0;  // (x, u) pairs evaluated in the backward sweep and forward run
  int64_t table_bytes = 0;      // policy and cost-to-go tables held
  int64_t workspace_bytes = 0;  // per-solve workspace of all threads
  int num_threads = 1;
  // Forward stages where the regular choice failed: the interpolated input was infeasible and that
  // of the nearest feasible node was used, or (boundary methods) no input reached the feasible set
  // and the one closest to it was taken.
  int64_t forward_fallbacks = 0;
  int64_t line_evaluations = 0;  // boundary line: states at which the model was evaluated to find
                                 // the lines (each over all input combinations)
  // Checkpoints (Options::checkpoint): the stage whose cost-to-go the sweep resumed from (-1: it
  // started at the last stage), and how many checkpoints this solve wrote.
  int resumed_stage = -1;
  int checkpoints_written = 0;
  // Options::distribution: the processes, and what this one received of the other processes'
  // slabs of the tables (backward exchanges and the forward run's rows), in bytes and seconds.
  // table_bytes and workspace_bytes are then this process's.
  int num_processes = 1;
  int64_t exchange_bytes = 0;
  double exchange_seconds = 0.0;
  double total_seconds() const { return backward_seconds + forward_seconds; }
  int64_t peak_bytes() const { return table_bytes + workspace_bytes; }
};

// The cost-to-go J_k of every stage k = 0..N (row-major: stage, then node) at the nodes
// first_node .. first_node + num_nodes - 1: every node, or a distributed solve's slab.
struct CostToGoTables {
  int num_stages = 0;
  int64_t first_node = 0;
  int64_t num_nodes = 0;
  std::vector<double> values;  // (num_stages + 1) * num_nodes
  const double* stage(int k) const {
    return values.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(num_nodes);
  }
};

struct Solution {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  Status status = Status::kInvalidInput;
  std::string message;
  // For kInfeasible: the last stage at which no grid state can reach the final set (so none can at
  // any earlier stage either), or -1 when the grid is feasible but x0 lies outside its feasible
  // set.
  int infeasible_stage = -1;

  double cost = kNaN;                // of the forward simulation: sum of g_k plus G_N(x_N)
  double cost_to_go_initial = kNaN;  // J_0(x0) interpolated from the backward tables
  double level_set_initial = kNaN;   // level set: V_0(x0), <= 0 when x0 can reach the final box
  Eigen::VectorXd final_state;
  bool final_state_in_box = false;
  Trajectory trajectory;
  Statistics statistics;
  Options options;  // as used

  // The optimal input of every stage and node; of a distributed solve, that of this process's
  // slab: nodes node_slabs[rank] .. node_slabs[rank + 1] - 1 (node_slabs is empty otherwise).
  std::shared_ptr<const PolicyTable> policy;
  std::vector<int64_t> node_slabs;
  std::shared_ptr<const CostToGoTables> cost_to_go;  // only with store_cost_to_go or kReoptimize
  // Level set: the table V_k of every stage, the distance to the final box (<= 0 where it can be
  // reached), with the same storage rule as cost_to_go. Its cost-to-go stays finite where V > 0:
  // it is the cost of the input that brings the state closest to the box.
  std::shared_ptr<const CostToGoTables> level_set;
  // Boundary line: the lines of every stage, with their costs and inputs.
  std::shared_ptr<const BoundaryLines> boundary_lines;

  bool ok() const { return status == Status::kOptimal; }
  std::string BriefReport() const;
  std::string FullReport() const;
};

}  // namespace dpem::dp
