// `dpem sdp` end to end: the files it writes, the run on a test cycle, its exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using SdpRun = dpem::testing::CliRun;
using dpem::testing::Dpem;

class CliSdp : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dpem_cli_sdp_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

constexpr const char* kSmall = "--state-points 21 --input-points 11 --threads 1";

int Lines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

}  // namespace

TEST_F(CliSdp, WritesThePolicyItsStatisticsAndTheRunOnATestCycle) {
  const SdpRun r = Dpem(std::string("sdp parallel --train-cycles ece15,eudc --cycle jp1015 ") +
                        kSmall + " --out " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("policy iteration"), std::string::npos) << r.out;
  std::ifstream in(dir_ / "statistics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["training_cycles"], (nlohmann::json{"ece15", "eudc"}));
  EXPECT_EQ(j["soc_points"], 21);
  const int driver_states = j["driver"]["states"];
  EXPECT_EQ(Lines(dir_ / "policy.csv"), 1 + 21 * driver_states);
  EXPECT_EQ(Lines(dir_ / "driver_states.csv"), 1 + driver_states);
  EXPECT_GT(j["history"].size(), 0u);
  EXPECT_EQ(j["evaluation"]["cycle"], "jp1015");
  EXPECT_EQ(j["evaluation"]["status"], "completed");  // a causal controller: no optimum
  std::ifstream summary_in(dir_ / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(summary_in);
  EXPECT_EQ(s["controller"], "sdp");
  EXPECT_GT(s["soc_corrected_fuel_kg"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(dir_ / "trajectory.csv"));
}

TEST_F(CliSdp, ValueIterationOnGraphBlasAndTheAverageCost) {
  const SdpRun vi =
      Dpem(std::string("sdp parallel --train-cycles ece15 --method vi --backend graphblas ") +
           kSmall + " --tolerance 1e-6 -q --out " + dir_.string());
  ASSERT_EQ(vi.exit_code, 0) << vi.out;
  std::ifstream in(dir_ / "statistics.json");
  EXPECT_EQ(nlohmann::json::parse(in)["method"], "value iteration (GraphBLAS)");
  const SdpRun avg =
      Dpem(std::string("sdp parallel --train-cycles ece15 --criterion average ") + kSmall);
  ASSERT_EQ(avg.exit_code, 0) << avg.out;
  EXPECT_NE(avg.out.find("average cost"), std::string::npos) << avg.out;
}

TEST_F(CliSdp, EverySpellingTheSdpWritesIsReadBack) {
  // dpem::sdp's names of its enums, as statistics.json writes them (driver.feature, criterion)
  // and as its ToString gives them: accepted by the command line, with the result of the short
  // spellings.
  const std::string base = std::string("sdp parallel --train-cycles ece15 ") + kSmall + " -q";
  ASSERT_EQ(Dpem(base + " --feature power --out " + (dir_ / "short").string()).exit_code, 0);
  std::ifstream in(dir_ / "short" / "statistics.json");
  const nlohmann::json written = nlohmann::json::parse(in);
  const std::string feature = written["driver"]["feature"];
  EXPECT_EQ(feature, "wheel_power");
  const SdpRun back = Dpem(base + " --feature " + feature + " --criterion " +
                           written["criterion"].get<std::string>() +
                           " --method policy_iteration --out " + (dir_ / "long").string());
  ASSERT_EQ(back.exit_code, 0) << back.out;
  std::ifstream policy_short(dir_ / "short" / "policy.csv"),
      policy_long(dir_ / "long" / "policy.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(policy_short), {}),
            std::string(std::istreambuf_iterator<char>(policy_long), {}));
  const SdpRun vi = Dpem(base + " --method value_iteration --tolerance 1e-6");
  EXPECT_EQ(vi.exit_code, 0) << vi.out;
}

TEST_F(CliSdp, BadInputExitsWithTwo) {
  EXPECT_EQ(Dpem("sdp parallel --train-cycles nosuchcycle").exit_code, 2);
  EXPECT_EQ(Dpem("sdp parallel --method newton").exit_code, 2);
  EXPECT_EQ(Dpem("sdp parallel --discount 1.5").exit_code, 2);
  const SdpRun empty = Dpem("sdp parallel --train-cycles ,");
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.out.find("--train-cycles"), std::string::npos) << empty.out;
}

TEST_F(CliSdp, CompareRunsTheSdpTrainedOnOtherCycles) {
  const SdpRun r = Dpem(
      "compare parallel --cycle jp1015 --controllers dp,rule,sdp "
      "--train-cycles ece15,eudc --state-points 51 --no-plots --threads 1 "
      "--out " +
      dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("sdp: trained on ece15,eudc"), std::string::npos) << r.out;
  std::ifstream in(dir_ / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["controllers"].size(), 3u);
  const nlohmann::json& s = j["controllers"][2];
  EXPECT_EQ(s["name"], "sdp");
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["cycle"], "jp1015");
  // A causal policy does not beat DP on the cycle DP knows in full (beyond DP's grid error).
  EXPECT_GT(s["gap_to_dp_percent"].get<double>(), -0.5);
  EXPECT_EQ(Lines(dir_ / "trajectory_sdp.csv"), Lines(dir_ / "trajectory_dp.csv"));
}

TEST_F(CliSdp, CompareNamesABadTrainingCycle) {
  const SdpRun r = Dpem(
      "compare parallel --cycle ece15 --controllers dp,sdp --train-cycles "
      "ece15,no_such_cycle.csv --no-plots");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no_such_cycle.csv"), std::string::npos) << r.out;
}
