// Whether two solutions are the same bytes: tables, policy, cost and trajectory (the fast paths
// against the general code, one thread against two).
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "dpem/dp.hpp"

namespace dpem::dp::testing {

// Whether n doubles at a and b are the same bytes (memcmp must not see the null data of an empty
// array, which an infeasible result's trajectory is).
inline bool SameBytes(const double* a, const double* b, std::size_t n) {
  return n == 0 || std::memcmp(a, b, n * sizeof(double)) == 0;
}

// The states and inputs of two trajectories, byte for byte (NaN after a run leaves the feasible
// set, so not ==).
inline void ExpectSameTrajectoryBytes(const Trajectory& a, const Trajectory& b) {
  ASSERT_EQ(a.states.size(), b.states.size());
  EXPECT_TRUE(
      SameBytes(a.states.data(), b.states.data(), static_cast<std::size_t>(a.states.size())));
  ASSERT_EQ(a.inputs.size(), b.inputs.size());
  EXPECT_TRUE(
      SameBytes(a.inputs.data(), b.inputs.data(), static_cast<std::size_t>(a.inputs.size())));
}

inline void ExpectBitwise(const Solution& a, const Solution& b) {
  ASSERT_EQ(a.status, b.status) << a.message << " / " << b.message;
  // Every stage's J where the solves kept it (Options::store_cost_to_go, forward = reoptimize);
  // J_0 and V_0 at x0 always.
  ASSERT_EQ(a.cost_to_go != nullptr, b.cost_to_go != nullptr);
  if (a.cost_to_go) {
    const auto& ja = a.cost_to_go->values;
    const auto& jb = b.cost_to_go->values;
    ASSERT_EQ(ja.size(), jb.size());
    EXPECT_TRUE(SameBytes(ja.data(), jb.data(), ja.size()));
  }
  EXPECT_TRUE(SameBytes(&a.cost_to_go_initial, &b.cost_to_go_initial, 1));
  EXPECT_TRUE(SameBytes(&a.level_set_initial, &b.level_set_initial, 1));
  ASSERT_EQ(a.level_set != nullptr, b.level_set != nullptr);
  if (a.level_set) {
    const auto& va = a.level_set->values;
    const auto& vb = b.level_set->values;
    ASSERT_EQ(va.size(), vb.size());
    EXPECT_TRUE(SameBytes(va.data(), vb.data(), va.size()));
  }
  for (int k = 0; k < a.policy->num_stages(); ++k) {
    for (int64_t n = 0; n < a.policy->num_nodes(); ++n) {
      ASSERT_EQ(a.policy->Get(k, n), b.policy->Get(k, n)) << "stage " << k << " node " << n;
    }
  }
  EXPECT_EQ(std::memcmp(&a.cost, &b.cost, sizeof(double)), 0);
  ExpectSameTrajectoryBytes(a.trajectory, b.trajectory);
}

// A fast path is held to the general code (fast_paths = false) and to two threads over several
// blocks per stage: solves `problem` with `fast` (one thread) and expects the other two to give
// the same bytes. Returns the fast solve.
inline Solution ExpectFastPathBitwise(const Problem& problem, Options fast) {
  fast.num_threads = 1;
  Options general = fast;
  general.fast_paths = false;
  Options two = fast;
  two.num_threads = 2;
  two.min_pairs_per_thread = 0;
  two.block_pairs = 100;
  Solution a = Solve(problem, fast);
  ExpectBitwise(a, Solve(problem, general));
  ExpectBitwise(a, Solve(problem, two));
  return a;
}

}  // namespace dpem::dp::testing
