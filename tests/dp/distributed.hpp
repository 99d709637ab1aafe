// A distributed solve (Options::distribution) within one test process: R threads play the R
// processes, with collectives on shared memory, and each of their solutions is held to the
// solution of one process.
#pragma once

#include <gtest/gtest.h>

#include <barrier>
#include <cstring>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

#include "bitwise.hpp"
#include "dpem/dp.hpp"
#include "dpem/dp/distribution.hpp"

namespace dpem::dp::testing {

// What the threads share: each one's buffer while a collective runs.
class SharedMemoryHub {
 public:
  explicit SharedMemoryHub(int ranks)
      : ranks_(ranks), barrier_(ranks), buffers_(static_cast<std::size_t>(ranks)) {}
  int ranks() const { return ranks_; }

  // Every rank publishes its buffer; once all have, each reads from the others as it needs.
  template <class Read>
  void Collective(int rank, void* buffer, Read read) {
    buffers_[static_cast<std::size_t>(rank)] = buffer;
    barrier_.arrive_and_wait();
    read(buffers_);
    barrier_.arrive_and_wait();  // no rank reuses its buffer while another reads it
  }

 private:
  int ranks_;
  std::barrier<> barrier_;
  std::vector<void*> buffers_;
};

class SharedMemoryDistribution final : public Distribution {
 public:
  SharedMemoryDistribution(std::shared_ptr<SharedMemoryHub> hub, int rank)
      : hub_(std::move(hub)), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return hub_->ranks(); }
  void AllGather(double* values, std::span<const int64_t> offsets) override {
    Gather(reinterpret_cast<uint8_t*>(values), 8, offsets);
  }
  void AllGather(uint8_t* values, int entry_bytes, std::span<const int64_t> offsets) override {
    Gather(values, entry_bytes, offsets);
  }
  void Sum(int64_t* values, int count) override {
    std::vector<int64_t> mine(values, values + count);
    hub_->Collective(rank_, mine.data(), [&](const std::vector<void*>& all) {
      for (int i = 0; i < count; ++i) {
        values[i] = 0;
        for (void* b : all) values[i] += static_cast<const int64_t*>(b)[i];
      }
    });
    ++collectives;
  }
  int64_t collectives = 0;
  int64_t gathered_bytes = 0;

 private:
  void Gather(uint8_t* values, int width, std::span<const int64_t> offsets) {
    ASSERT_EQ(static_cast<int>(offsets.size()), size() + 1);
    hub_->Collective(rank_, values, [&](const std::vector<void*>& all) {
      for (int r = 0; r < size(); ++r) {
        if (r == rank_) continue;
        const auto at = static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)] * width);
        const auto n = static_cast<std::size_t>(
            (offsets[static_cast<std::size_t>(r) + 1] - offsets[static_cast<std::size_t>(r)]) *
            width);
        std::memcpy(values + at, static_cast<const uint8_t*>(all[static_cast<std::size_t>(r)]) + at,
                    n);
        gathered_bytes += static_cast<int64_t>(n);
      }
    });
    ++collectives;
  }

  std::shared_ptr<SharedMemoryHub> hub_;
  int rank_;
};

// Every process's solution, and the exception each threw (null where none).
struct DistributedRun {
  std::vector<Solution> solutions;
  std::vector<std::exception_ptr> errors;
};

inline DistributedRun SolveOverProcesses(const Problem& problem, const Options& options,
                                         int ranks) {
  auto hub = std::make_shared<SharedMemoryHub>(ranks);
  DistributedRun run;
  run.solutions.resize(static_cast<std::size_t>(ranks));
  run.errors.resize(static_cast<std::size_t>(ranks));
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r) {
    threads.emplace_back([&, r] {
      Options mine = options;
      mine.distribution = std::make_shared<SharedMemoryDistribution>(hub, r);
      try {
        run.solutions[static_cast<std::size_t>(r)] = Solve(problem, mine);
      } catch (...) {
        run.errors[static_cast<std::size_t>(r)] = std::current_exception();
      }
    });
  }
  for (std::thread& t : threads) t.join();
  return run;
}

// A process's part of a distributed solve is the same bytes as the solve of one process: the
// status, the trajectory, J_0 and V_0 at x0, and its slab of the policy and of the stored tables.
inline void ExpectSlabOf(const Solution& one, const Solution& part, int rank) {
  ASSERT_EQ(one.status, part.status) << one.message << " / " << part.message;
  EXPECT_EQ(one.message, part.message);
  EXPECT_EQ(one.infeasible_stage, part.infeasible_stage);
  EXPECT_TRUE(SameBytes(&one.cost, &part.cost, 1));
  EXPECT_TRUE(SameBytes(&one.cost_to_go_initial, &part.cost_to_go_initial, 1));
  EXPECT_TRUE(SameBytes(&one.level_set_initial, &part.level_set_initial, 1));
  EXPECT_EQ(one.statistics.pairs_evaluated, part.statistics.pairs_evaluated);
  ExpectSameTrajectoryBytes(one.trajectory, part.trajectory);
  if (!part.policy) return;
  ASSERT_EQ(part.node_slabs.size(),
            static_cast<std::size_t>(part.options.distribution->size()) + 1);
  const int64_t first = part.node_slabs[static_cast<std::size_t>(rank)];
  const int64_t own = part.node_slabs[static_cast<std::size_t>(rank) + 1] - first;
  ASSERT_EQ(part.policy->num_nodes(), own);
  for (int k = 0; k < one.policy->num_stages(); ++k) {
    for (int64_t n = 0; n < own; ++n) {
      ASSERT_EQ(one.policy->Get(k, first + n), part.policy->Get(k, n))
          << "stage " << k << " node " << first + n << " (rank " << rank << ")";
    }
  }
  for (const auto& [a, b] :
       {std::pair{one.cost_to_go, part.cost_to_go}, std::pair{one.level_set, part.level_set}}) {
    ASSERT_EQ(a != nullptr, b != nullptr);
    if (!a) continue;
    ASSERT_EQ(b->first_node, first);
    ASSERT_EQ(b->num_nodes, own);
    for (int k = 0; k <= a->num_stages; ++k) {
      EXPECT_TRUE(SameBytes(a->stage(k) + first, b->stage(k), static_cast<std::size_t>(own)))
          << "stored table of stage " << k << " (rank " << rank << ")";
    }
  }
}

// Solves `problem` on one process and over each of `ranks` processes, and holds every
// process's solution to the first. Returns the solution of one process.
inline Solution ExpectDistributedBitwise(const Problem& problem, const Options& options,
                                         std::initializer_list<int> ranks = {2, 3}) {
  const Solution one = Solve(problem, options);
  for (int r : ranks) {
    SCOPED_TRACE(::testing::Message() << r << " processes");
    const DistributedRun run = SolveOverProcesses(problem, options, r);
    for (int i = 0; i < r; ++i) {
      if (run.errors[static_cast<std::size_t>(i)]) {
        ADD_FAILURE() << "process " << i << " threw";
        continue;
      }
      ExpectSlabOf(one, run.solutions[static_cast<std::size_t>(i)], i);
    }
  }
  return one;
}

}  // namespace dpem::dp::testing
