// `mpirun -n R dpem solve`: one problem's backward sweep split over R ranks gives the trajectory
// of one process byte for byte, every rank holding less than the whole; what a distributed solve
// cannot do is refused on every rank, with the option named and no rank left waiting.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "models/mat_test_files.hpp"

namespace fs = std::filesystem;

namespace {

#ifdef DPEM_MPIEXEC

std::string Read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The parallel HEV with the engine's on/off state and the previous gear (3 states, the gear
// chosen by DP) on ECE-15, coarse.
class DistributedSolve : public dpem::testing::FolderTest {
 protected:
  void SetUp() override {
    FolderTest::SetUp();
    std::ofstream(dir_ / "three.toml")
        << "[control]\nengine_state = true\ngear_state = true\n[gearbox]\ngear_choice = \"dp\"\n";
  }
  std::string Args(const std::string& out) const {
    return "solve parallel --cycle ece15 --config " + (dir_ / "three.toml").string() +
           " --state-points 41 --input-points 11 -q --out " + (dir_ / out).string();
  }
  dpem::testing::CliRun Ranks(int ranks, const std::string& args) const {
    return dpem::testing::DpemUnder(std::string(DPEM_MPIEXEC) +
                                        " --allow-run-as-root --oversubscribe -n " +
                                        std::to_string(ranks) + " ",
                                    args);
  }
};

TEST_F(DistributedSolve, RanksGiveTheTrajectoryOfOneProcess) {
  ASSERT_EQ(dpem::testing::Dpem(Args("one")).exit_code, 0);
  const nlohmann::json one = nlohmann::json::parse(Read(dir_ / "one" / "summary.json"));
  ASSERT_EQ(one["status"], "optimal");
  for (int ranks : {2, 3}) {  // 3: slabs of different sizes, one rank more than the cores
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const std::string out = "ranks" + std::to_string(ranks);
    const dpem::testing::CliRun run = Ranks(ranks, Args(out));
    ASSERT_EQ(run.exit_code, 0) << run.out;
    EXPECT_EQ(Read(dir_ / out / "trajectory.csv"), Read(dir_ / "one" / "trajectory.csv"));
    const nlohmann::json s = nlohmann::json::parse(Read(dir_ / out / "summary.json"));
    for (const char* key : {"status", "fuel_kg", "soc_corrected_fuel_kg", "final_soc", "cost"}) {
      EXPECT_EQ(s[key], one[key]) << key;
    }
    const nlohmann::json& d = s["distributed"];
    ASSERT_EQ(d["processes"], ranks);
    // Every node of the 41 SOC x 2 engine x 6 previous-gear (neutral and 5 gears) grid, in
    // slabs that differ by at most one node.
    EXPECT_EQ(s["options"]["state_grid"], nlohmann::json::parse("[41, 2, 6]"));
    const auto slabs = d["node_slabs"].get<std::vector<int64_t>>();
    ASSERT_EQ(slabs.size(), static_cast<std::size_t>(ranks) + 1);
    EXPECT_EQ(slabs.front(), 0);
    EXPECT_EQ(slabs.back(), 41 * 2 * 6);
    for (int r = 0; r < ranks; ++r) {
      EXPECT_LE(slabs[r + 1] - slabs[r] - (slabs[1] - slabs[0]), 0);
      EXPECT_GE(slabs[r + 1] - slabs[r], slabs[1] - slabs[0] - 1);
      // Each rank keeps its slab of the policy and of the stored cost-to-go: less than one
      // process's tables.
      EXPECT_LT(d["peak_bytes_per_process"][r].get<int64_t>(), one["peak_bytes"].get<int64_t>());
      EXPECT_GT(d["exchange_bytes_per_process"][r].get<int64_t>(), 0);
    }
    EXPECT_FALSE(fs::exists(dir_ / out / "summary.json.tmp"));
  }
}

TEST_F(DistributedSolve, WhatOneProcessMustDoIsRefusedOnEveryRank) {
  // A checkpoint would hold only the rank's slab of the policy.
  const dpem::testing::CliRun run =
      Ranks(2, Args("refused") + " --checkpoint " + (dir_ / "sweep.ckpt").string());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.out.find("checkpoint"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir_ / "refused"));
}

TEST_F(DistributedSolve, ACommandThatOneProcessRunsWholeIsRefusedUnderSeveralRanks) {
  const dpem::testing::CliRun run =
      Ranks(2, "compare parallel --cycle ece15 -q --no-plots --out " + (dir_ / "cmp").string());
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_NE(run.out.find("dpem compare runs on one process"), std::string::npos) << run.out;
  EXPECT_FALSE(fs::exists(dir_ / "cmp"));
}

#endif

}  // namespace
