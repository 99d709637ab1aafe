// `mpirun -n R dpem solve ...`: the backward sweep of one problem split over the job's ranks
// (dp::Options::distribution over MPI_COMM_WORLD), for problems whose tables outgrow one
// machine; rank 0 prints and writes, every rank keeps only its slab of the policy.
#pragma once

#include <memory>

#include "dpem/dp/distribution.hpp"

namespace dpem::cli {

// The job's ranks for one solve: MPI is initialized while this lives, where the process was
// started by an MPI launcher with more than one rank (a one-rank job solves alone).
class SolveRanks {
 public:
  SolveRanks();
  ~SolveRanks();
  SolveRanks(const SolveRanks&) = delete;
  SolveRanks& operator=(const SolveRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // The collectives for dp::Options::distribution; null for one rank.
  std::shared_ptr<dp::Distribution> distribution() const { return distribution_; }

 private:
  int rank_ = 0, size_ = 1;
  std::shared_ptr<dp::Distribution> distribution_;
};

// Refuses (UsageError) a command that one process runs whole, under a launcher of several ranks:
// every rank would run all of it and write the same files.
void RefuseSeveralRanks(const char* command);

}  // namespace dpem::cli
