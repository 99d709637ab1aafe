// One problem solved by several processes (MPI ranks): each evaluates the nodes of its slab of
// the state grid and keeps the policy (and stored cost-to-go) of those nodes only; after every
// stage the slabs of J_k (and V_k) are exchanged, so that every process interpolates the whole
// table of the stage before. dp knows no MPI: the caller gives the collectives (apps/ does, with
// MPI_Allgatherv and MPI_Allreduce), and a test can give them in one process.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace dpem::dp {

class Distribution {
 public:
  virtual ~Distribution() = default;

  // This process's rank in 0..size()-1, and the number of processes.
  virtual int rank() const = 0;
  virtual int size() const = 0;

  // `values` is a whole table of offsets.back() entries whose slab [offsets[r], offsets[r + 1])
  // this process (r = rank()) has filled; on return every slab is filled with that of its
  // process. Every process calls it with the same offsets, in the same order (MPI_Allgatherv in
  // place).
  virtual void AllGather(double* values, std::span<const int64_t> offsets) = 0;
  // The same for entries of `entry_bytes` bytes (policy rows of 1, 2 or 4 bytes per node).
  virtual void AllGather(uint8_t* values, int entry_bytes, std::span<const int64_t> offsets) = 0;

  // Sums `count` counters over the processes, in place (MPI_Allreduce).
  virtual void Sum(int64_t* values, int count) = 0;
};

// The slabs of `num_nodes` nodes over `ranks` processes: offsets[r]..offsets[r + 1] are rank r's
// nodes, contiguous in the grid's order (the last state varies slowest, so a slab is a range of
// its values), as even as whole nodes allow (sizes differ by at most one).
std::vector<int64_t> NodeSlabs(int64_t num_nodes, int ranks);

}  // namespace dpem::dp
