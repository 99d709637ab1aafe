// Result folders as one unit: what --out holds after optimal, infeasible, failed, interrupted,
// killed and concurrent runs, file by file.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli/cli_run.hpp"
#include "robustness/background_run.hpp"
#include "robustness/folder_state.hpp"

namespace fs = std::filesystem;

namespace {

using dpem::testing::BackgroundRun;
using dpem::testing::Dpem;
using dpem::testing::FolderContents;
using dpem::testing::Names;

const std::string kFast = " --state-points 26 --input-points 11 --threads 1 --quiet";
// A sweep of several seconds (4001 x 401 points over the NEDC's 1180 stages), so that a signal
// sent once it runs arrives during it.
const std::string kLong =
    "solve parallel --cycle nedc --state-points 4001 --input-points 401 --threads 1 --quiet";

class ResultFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dpem_folder_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    out_ = dir_ / "out";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  nlohmann::json Json(const std::string& name) const {
    std::ifstream in(out_ / name);
    return nlohmann::json::parse(in);
  }
  // Everything beside the result folder but the test's own input files.
  std::set<std::string> Beside() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) {
      const std::string n = e.path().filename().string();
      if (n.rfind(".out", 0) == 0 || n == "out") names.insert(n);
    }
    return names;
  }
  std::string Solve(const std::string& extra = "") const {
    return "solve parallel --cycle ece15" + kFast + " --out " + out_.string() + " " + extra;
  }
  // An earlier result in out_ (kept in before_), and a long run on it, returned once its staging
  // folder exists (it appears before the problem is built; the sweep starts soon after).
  std::unique_ptr<BackgroundRun> StartLongRun() {
    dpem::testing::WriteEarlierResult(out_);
    before_ = FolderContents(out_);
    auto run = std::make_unique<BackgroundRun>(kLong + " --out " + out_.string(), dir_ / "log");
    staging_ = dir_ / (".out.tmp." + std::to_string(run->pid()));
    started_ = dpem::testing::WaitUntil(*run, [&] { return fs::exists(staging_); });
    return run;
  }
  // After a run that must not have changed the result: out_ as before, nothing left beside it.
  void ExpectUntouched() const {
    EXPECT_EQ(FolderContents(out_), before_);
    EXPECT_EQ(Beside(), (std::set<std::string>{"out", ".out.lock"}));
  }
  fs::path dir_, out_, staging_;
  std::map<std::string, std::string> before_;
  bool started_ = false;
};

const std::set<std::string> kSolveFiles = {"manifest.json", "run.toml", "summary.json",
                                           "trajectory.csv"};

TEST_F(ResultFolder, ASolveWritesItsFilesAndAManifestNamingThem) {
  const auto r = Dpem(Solve());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(Names(FolderContents(out_)), kSolveFiles);
  EXPECT_EQ(Json("manifest.json")["files"],
            nlohmann::json({"run.toml", "summary.json", "trajectory.csv"}));
  EXPECT_EQ(Json("manifest.json")["written_by"], "dpem solve");
  EXPECT_EQ(Beside(), (std::set<std::string>{"out", ".out.lock"}));
}

TEST_F(ResultFolder, AnInfeasibleRunLeavesNothingOfTheEarlierOne) {
  ASSERT_EQ(Dpem(Solve()).exit_code, 0);
  const fs::path stuck = Write("stuck.toml",
                               "[battery]\nmax_charge_current = 1.0\n"
                               "[soc]\ninitial = 0.41\nfinal_min = 0.59\nfinal_max = 0.6\n");
  const auto r = Dpem(
      "solve parallel --cycle ece15 --state-points 26 --input-points 11 "
      "--threads 1 --config " +
      stuck.string() + " --out " + out_.string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("(no trajectory: the run is infeasible)"), std::string::npos) << r.out;
  EXPECT_EQ(Names(FolderContents(out_)),
            (std::set<std::string>{"manifest.json", "run.toml", "summary.json"}));
  EXPECT_EQ(Json("summary.json")["status"], "infeasible");
  EXPECT_EQ(Json("manifest.json")["files"], nlohmann::json({"run.toml", "summary.json"}));
}

TEST_F(ResultFolder, ASolveAfterACompareRemovesTheComparisonsFiles) {
  const auto c = Dpem("compare parallel --cycle ece15 --controllers dp,rule --no-plots" + kFast +
                      " --out " + out_.string());
  ASSERT_EQ(c.exit_code, 0) << c.out;
  EXPECT_EQ(Names(FolderContents(out_)),
            (std::set<std::string>{"engine_map.csv", "manifest.json", "run.toml", "summary.json",
                                   "trajectory_dp.csv", "trajectory_rule.csv"}));
  ASSERT_EQ(Dpem(Solve()).exit_code, 0);
  EXPECT_EQ(Names(FolderContents(out_)), kSolveFiles);
}

TEST_F(ResultFolder, FilesNoDpemRunWroteAreKept) {
  fs::create_directories(out_);
  std::ofstream(out_ / "notes.txt") << "mine\n";
  ASSERT_EQ(Dpem(Solve()).exit_code, 0);
  ASSERT_EQ(Dpem(Solve()).exit_code, 0);
  const auto files = FolderContents(out_);
  EXPECT_EQ(Names(files), (std::set<std::string>{"manifest.json", "notes.txt", "run.toml",
                                                 "summary.json", "trajectory.csv"}));
  EXPECT_EQ(files.at("notes.txt"), "mine\n");
  EXPECT_EQ(Json("manifest.json")["files"],
            nlohmann::json({"run.toml", "summary.json", "trajectory.csv"}));
}

TEST_F(ResultFolder, AFolderWithAForeignSubfolderIsRefused) {
  fs::create_directories(out_ / "data");
  const auto r = Dpem(Solve());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("holds folders that no dpem run wrote (data)"), std::string::npos) << r.out;
  EXPECT_EQ(Names(FolderContents(out_)), (std::set<std::string>{"data"}));
}

TEST_F(ResultFolder, AFailedWriteKeepsThePreviousResult) {
  dpem::testing::WriteEarlierResult(out_);
  before_ = FolderContents(out_);
  // A file size limit of a few KiB: summary.json fits, the trajectory does not.
  const std::string command =
      "sh -c 'ulimit -f 8; exec " + std::string(DPEM_BINARY) + " " + Solve() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string text;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) text += buffer;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 2) << text;
  EXPECT_NE(text.find("cannot write trajectory.csv: File too large; the previous result is kept"),
            std::string::npos)
      << text;
  ExpectUntouched();
}

TEST_F(ResultFolder, SigintStopsTheSweepAndKeepsThePreviousResult) {
  auto run = StartLongRun();
  ASSERT_TRUE(started_) << run->Output();
  ::usleep(800000);
  run->Signal(SIGINT);
  EXPECT_EQ(run->Wait(), 130) << run->Output();
  EXPECT_NE(run->Output().find("dpem: interrupted by SIGINT during the backward sweep, after "),
            std::string::npos)
      << run->Output();
  EXPECT_NE(run->Output().find("nothing was written, earlier results are kept"), std::string::npos);
  ExpectUntouched();
}

TEST_F(ResultFolder, SigtermExitsWith143AndKeepsThePreviousResult) {
  auto run = StartLongRun();
  ASSERT_TRUE(started_) << run->Output();
  run->Signal(SIGTERM);
  EXPECT_EQ(run->Wait(), 143) << run->Output();
  EXPECT_NE(run->Output().find("dpem: interrupted by SIGTERM during "), std::string::npos)
      << run->Output();
  ExpectUntouched();
}

TEST_F(ResultFolder, ASecondRunOnTheSameFolderStopsWithAClearMessage) {
  auto first = StartLongRun();
  ASSERT_TRUE(started_) << first->Output();
  const auto second = Dpem(Solve());
  EXPECT_EQ(second.exit_code, 5) << second.out;
  EXPECT_NE(second.out.find("another dpem run (pid " + std::to_string(first->pid()) +
                            ") is writing this folder"),
            std::string::npos)
      << second.out;
  first->Signal(SIGTERM);
  EXPECT_EQ(first->Wait(), 143);
  ExpectUntouched();
}

TEST_F(ResultFolder, AKilledRunLeavesThePreviousResultAndTheNextRunCleansUp) {
  auto run = StartLongRun();
  ASSERT_TRUE(started_) << run->Output();
  run->Signal(SIGKILL);
  EXPECT_EQ(run->Wait(), 128 + SIGKILL);
  EXPECT_EQ(FolderContents(out_), before_);
  EXPECT_TRUE(fs::exists(staging_));
  ASSERT_EQ(Dpem(Solve()).exit_code, 0);
  EXPECT_FALSE(fs::exists(staging_));
  EXPECT_EQ(Names(FolderContents(out_)), kSolveFiles);
  EXPECT_EQ(Beside(), (std::set<std::string>{"out", ".out.lock"}));
}

}  // namespace
