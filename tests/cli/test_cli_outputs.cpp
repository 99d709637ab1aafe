// What --out writes: every CSV file read back by dpem's own reader, the grid actually used in
// summary.json, and the MAT output (v5 and v7.3) against the JSON and CSV of the same run.
#include <gtest/gtest.h>
#include <matio.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "dpem/models/csv_table.hpp"
#include "models/mat_test_files.hpp"

namespace fs = std::filesystem;

namespace {

using dpem::models::CsvTable;
using dpem::testing::CliRun;
using dpem::testing::Dpem;

constexpr const char* kFast = "--state-points 26 --input-points 11 --threads 1 -q";

class CliOutputs : public dpem::testing::FolderTest {};

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// Every *.csv below `dir`, read with CsvTable (which refuses a column named twice).
int ReadEveryCsv(const fs::path& dir) {
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".csv") continue;
    EXPECT_NO_THROW({
      const CsvTable t = CsvTable::Read(entry.path());
      EXPECT_GT(t.num_rows(), 0) << entry.path();
    }) << entry.path();
    ++files;
  }
  return files;
}

TEST_F(CliOutputs, EveryCsvDpemWritesReadsBackWithItsOwnReader) {
  ASSERT_EQ(Dpem("solve parallel --cycle ece15 " + std::string(kFast) + " --out " +
                 (dir_ / "solve").string())
                .exit_code,
            0);
  ASSERT_EQ(Dpem("compare parallel --cycle ece15 --no-plots " + std::string(kFast) + " --out " +
                 (dir_ / "compare").string())
                .exit_code,
            0);
  int expected = 1 + 1;  // trajectory.csv; engine_map.csv
  expected += 5;         // trajectory_NAME.csv of dp, ecms, aecms, pmp, rule
#ifdef DPEM_HAVE_SDP
  ++expected;  // and sdp
  ASSERT_EQ(Dpem("sdp parallel --train-cycles ece15 --cycle ece15 --state-points 21 "
                 "--input-points 11 -q --out " +
                 (dir_ / "sdp").string())
                .exit_code,
            0);
  expected += 4;  // policy, driver_states, transitions, trajectory
#endif
  EXPECT_EQ(ReadEveryCsv(dir_), expected);
  const CsvTable t = CsvTable::Read(dir_ / "solve" / "trajectory.csv");
  EXPECT_TRUE(t.has("torque_split") && t.has("signal_torque_split"));
}

TEST_F(CliOutputs, TheSummaryRecordsTheGridActuallyUsed) {
  // The defaults as `dpem info parallel` prints them.
  const CliRun info = Dpem("info parallel");
  ASSERT_NE(info.out.find("state_points = 201"), std::string::npos) << info.out;
  ASSERT_NE(info.out.find("input_points = 41"), std::string::npos);
  ASSERT_EQ(Dpem("solve parallel --cycle ece15 -q --threads 1 --out " + dir_.string()).exit_code,
            0);
  const nlohmann::json o = ReadJson(dir_ / "summary.json")["options"];
  EXPECT_EQ(o["state_points"], 201);
  EXPECT_EQ(o["input_points"], 41);
  EXPECT_EQ(o["boundary"], "line");
}

TEST_F(CliOutputs, EverySummaryJsonCarriesItsSchemaAndTheVersionThatWroteIt) {
  // solve, compare (the comparison and each controller's entry) and the stochastic DP.
  const fs::path solve = dir_ / "solve", compare = dir_ / "compare", sdp = dir_ / "sdp";
  ASSERT_EQ(Dpem("solve parallel --cycle ece15 " + std::string(kFast) + " --out " + solve.string())
                .exit_code,
            0);
  ASSERT_EQ(Dpem("compare parallel --cycle ece15 --controllers dp,rule --no-plots " +
                 std::string(kFast) + " --out " + compare.string())
                .exit_code,
            0);
  std::vector<nlohmann::json> summaries = {ReadJson(solve / "summary.json"),
                                           ReadJson(compare / "summary.json")};
  summaries.push_back(summaries[1]["controllers"][1]);
  const CliRun s = Dpem("sdp parallel --cycle ece15 -q --out " + sdp.string());
  if (s.exit_code == 0) summaries.push_back(ReadJson(sdp / "summary.json"));
  const std::string version = Dpem("--version").out;
  for (const nlohmann::json& j : summaries) {
    EXPECT_EQ(j["schema_version"], 1) << j.dump().substr(0, 200);
    ASSERT_TRUE(j["dpem_version"].is_string());
    EXPECT_NE(version.find(j["dpem_version"].get<std::string>()), std::string::npos) << version;
  }
}

struct Freer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, Freer>;

double Scalar(matvar_t* s, const char* field) {
  matvar_t* f = Mat_VarGetStructFieldByName(s, field, 0);
  EXPECT_NE(f, nullptr) << field;
  return f == nullptr ? NAN : *static_cast<const double*>(f->data);
}

std::vector<double> Column(matvar_t* s, const char* field) {
  matvar_t* f = Mat_VarGetStructFieldByName(s, field, 0);
  EXPECT_NE(f, nullptr) << field;
  if (f == nullptr) return {};
  const double* d = static_cast<const double*>(f->data);
  return std::vector<double>(d, d + f->dims[0] * f->dims[1]);
}

TEST_F(CliOutputs, SolveWritesAMatFileWithTheSummaryAndTheTrajectory) {
  const std::string base = "solve parallel --cycle ece15 " + std::string(kFast);
  ASSERT_EQ(Dpem(base + " --out " + (dir_ / "csv").string()).exit_code, 0);
  const nlohmann::json j = ReadJson(dir_ / "csv" / "summary.json");
  const CsvTable csv = CsvTable::Read(dir_ / "csv" / "trajectory.csv");
  for (const std::string version : {"5", "7.3"}) {
    const fs::path file = dir_ / ("r" + version + ".mat");
    const CliRun r = Dpem(base + " --out " + file.string() + " --mat-version " + version);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    mat_t* mat = Mat_Open(file.c_str(), MAT_ACC_RDONLY);
    ASSERT_NE(mat, nullptr);
    EXPECT_EQ(Mat_GetVersion(mat), version == "5" ? MAT_FT_MAT5 : MAT_FT_MAT73);
    const Var summary(Mat_VarRead(mat, "summary"));
    const Var trajectory(Mat_VarRead(mat, "trajectory"));
    ASSERT_TRUE(summary && trajectory);
    EXPECT_DOUBLE_EQ(Scalar(summary.get(), "fuel_kg"), j["fuel_kg"].get<double>());
    EXPECT_DOUBLE_EQ(Scalar(summary.get(), "final_soc"), j["final_soc"].get<double>());
    matvar_t* options = Mat_VarGetStructFieldByName(summary.get(), "options", 0);
    ASSERT_NE(options, nullptr);
    EXPECT_DOUBLE_EQ(Scalar(options, "state_points"), 26.0);
    const std::vector<double> soc = Column(trajectory.get(), "soc");
    ASSERT_EQ(static_cast<int>(soc.size()), csv.num_rows());
    for (int k = 0; k < csv.num_rows(); k += 17) {
      EXPECT_NEAR(soc[static_cast<std::size_t>(k)], csv.Number(k, "soc"), 1e-11) << k;
    }
    EXPECT_EQ(Column(trajectory.get(), "signal_torque_split").size(), soc.size());
    Mat_Close(mat);
  }
}

TEST_F(CliOutputs, CompareWritesEveryControllersTrajectoryToTheMatFile) {
  const fs::path file = dir_ / "c.mat";
  const CliRun r = Dpem("compare parallel --cycle ece15 --controllers dp,ecms " +
                        std::string(kFast) + " --out " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  mat_t* mat = Mat_Open(file.c_str(), MAT_ACC_RDONLY);
  ASSERT_NE(mat, nullptr);
  const Var runs(Mat_VarRead(mat, "trajectories"));
  const Var summary(Mat_VarRead(mat, "summary"));
  ASSERT_TRUE(runs && summary);
  for (const char* name : {"dp", "ecms"}) {
    matvar_t* run = Mat_VarGetStructFieldByName(runs.get(), name, 0);
    ASSERT_NE(run, nullptr) << name;
    EXPECT_EQ(Column(run, "time_s").size(), 196u);  // ECE-15: 195 s at 1 s, N+1 rows
  }
  matvar_t* controllers = Mat_VarGetStructFieldByName(summary.get(), "controllers", 0);
  ASSERT_NE(controllers, nullptr);
  EXPECT_EQ(controllers->class_type, MAT_C_CELL);
  Mat_Close(mat);
}

}  // namespace

namespace {

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// What summary.json records of the options is accepted back as flags, and gives the same run.
TEST_F(CliOutputs, TheOptionsSummaryJsonRecordsAreAcceptedBackAsFlags) {
  for (const std::string flags : {"--forward interpolate-policy --boundary none --interp nearest",
                                  "--forward reoptimize --boundary levelset --interp linear"}) {
    SCOPED_TRACE(flags);
    const fs::path first = dir_ / "first", second = dir_ / "second";
    const std::string run = "solve parallel --cycle ece15 " + std::string(kFast) + " ";
    // 26 points are coarse: a run may end outside the box (exit 3); the second must do the same.
    const int code = Dpem(run + flags + " --out " + first.string()).exit_code;
    ASSERT_TRUE(code == 0 || code == 3) << code;
    const nlohmann::json o = ReadJson(first / "summary.json")["options"];
    const std::string recorded = "--forward " + o["forward"].get<std::string>() + " --boundary " +
                                 o["boundary"].get<std::string>() + " --interp " +
                                 o["interpolation"].get<std::string>();
    const CliRun again = Dpem(run + recorded + " --out " + second.string());
    ASSERT_EQ(again.exit_code, code) << recorded << "\n" << again.out;
    EXPECT_EQ(ReadText(second / "trajectory.csv"), ReadText(first / "trajectory.csv"));
    EXPECT_EQ(ReadJson(second / "summary.json")["options"], o);
  }
}

}  // namespace
