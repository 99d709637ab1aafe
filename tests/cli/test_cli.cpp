// The dpem command line end to end: every subcommand, every exit code, bad options and bad files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using dpem::testing::CliRun;
using dpem::testing::Dpem;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dpem_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

constexpr const char* kFast = "--state-points 26 --input-points 11 --threads 1";

}  // namespace

TEST_F(Cli, HelpAndNoSubcommand) {
  const CliRun help = Dpem("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("solve"), std::string::npos);
  EXPECT_EQ(Dpem("").exit_code, 2);
}

TEST_F(Cli, CyclesListsTheBuiltInCycles) {
  const CliRun r = Dpem("cycles");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* name : {"nedc", "ece15", "eudc", "jp1015"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
  EXPECT_NE(r.out.find("1180 s"), std::string::npos) << r.out;
}

TEST_F(Cli, SolveWritesSummaryAndTrajectory) {
  const CliRun r =
      Dpem(std::string("solve parallel --cycle ece15 ") + kFast + " --out " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("optimal"), std::string::npos);
  std::ifstream in(dir_ / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key :
       {"status", "problem", "cycle", "fuel_kg", "fuel_l_per_100km", "final_soc",
        "soc_corrected_fuel_kg", "electric_energy_kj", "engine_starts", "distance_km",
        "solve_time_s", "pairs_evaluated", "peak_bytes", "options"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_EQ(j["problem"], "parallel");
  EXPECT_EQ(j["cycle"], "ece15");
  EXPECT_GT(j["fuel_kg"].get<double>(), 0.0);
  EXPECT_EQ(j["options"]["threads"], 1);
  EXPECT_EQ(j["options"]["state_grid"][0], 26);
  // One row per stage plus the final state, and no temporary files left behind.
  std::ifstream csv(dir_ / "trajectory.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 195 + 1);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(Cli, InfoPrintsAConfigThatReadsBack) {
  const CliRun info = Dpem("info parallel");
  ASSERT_EQ(info.exit_code, 0) << info.out;
  EXPECT_NE(info.out.find("[vehicle]"), std::string::npos);
  EXPECT_NE(info.out.find("mass = 1500.0"), std::string::npos) << info.out;
  const fs::path config = Write("parallel.toml", info.out);
  const CliRun r = Dpem("solve parallel --cycle ece15 --quiet " + std::string(kFast) +
                        " --config " + config.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST_F(Cli, AConfigChangesTheResult) {
  const fs::path heavy = Write("heavy.toml", "[vehicle]\nmass = 2500\n");
  auto fuel = [&](const std::string& extra) {
    const fs::path out = dir_ / ("out" + std::to_string(extra.size()));
    const CliRun r = Dpem("solve parallel --cycle ece15 --quiet " + std::string(kFast) + " --out " +
                          out.string() + " " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    std::ifstream in(out / "summary.json");
    return nlohmann::json::parse(in)["fuel_kg"].get<double>();
  };
  EXPECT_GT(fuel("--config " + heavy.string()), fuel(""));
}

TEST_F(Cli, BadOptionsExitWithTwo) {
  for (const std::string args : {"solve", "solve hybrid", "solve parallel --state-points 1",
                                 "solve parallel --boundary edge", "solve parallel --interp cubic",
                                 "solve parallel --threads -2", "solve parallel --frobnicate",
                                 "info", "info hybrid", "solve parallel --auto-grid 0"}) {
    const CliRun r = Dpem(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_FALSE(r.out.empty()) << args;
  }
}

TEST_F(Cli, BadFilesExitWithTwoAndNameTheProblem) {
  const fs::path bad_key = Write("bad_key.toml", "[vehicle]\nmas = 1500\n");
  CliRun r = Dpem("solve parallel --config " + bad_key.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("bad_key.toml:2: unknown key 'vehicle.mas'"), std::string::npos) << r.out;

  const fs::path bad_range = Write("bad_range.toml", "[soc]\ninitial = 1.5\n");
  r = Dpem("solve parallel --config " + bad_range.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("soc.initial"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.0 to 1.0"), std::string::npos) << r.out;

  r = Dpem("solve parallel --config " + (dir_ / "missing.toml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("missing.toml"), std::string::npos) << r.out;

  r = Dpem("solve parallel --cycle " + (dir_ / "nowhere.csv").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("nowhere.csv"), std::string::npos) << r.out;

  const fs::path bad_csv = Write("bad.csv", "time,speed_kmh\n0,0\n1,abc\n");
  r = Dpem("solve parallel --cycle " + bad_csv.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("bad.csv:3"), std::string::npos) << r.out;

  const fs::path map_missing = Write(
      "map.toml",
      "[engine]\nmodel = \"map\"\nfuel_map = \"nope.csv\"\nmax_torque_curve = \"nope2.csv\"\n");
  r = Dpem("solve parallel --cycle ece15 --config " + map_missing.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("key 'engine.max_torque_curve'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nope2.csv' does not exist"), std::string::npos) << r.out;
}

TEST_F(Cli, AnUnreachableFinalBoxExitsWithThreeAndTheDiagnosis) {
  // Charging is limited to 1 A, so the SOC cannot climb from 0.41 to 0.59 in one ECE-15.
  const fs::path config = Write("stuck.toml",
                                "[battery]\nmax_charge_current = 1.0\n"
                                "[soc]\ninitial = 0.41\nfinal_min = 0.59\nfinal_max = 0.6\n");
  const CliRun r = Dpem("solve parallel --cycle ece15 " + std::string(kFast) + " --config " +
                        config.string() + " --out " + dir_.string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("infeasible"), std::string::npos) << r.out;
  std::ifstream in(dir_ / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(in)["status"], "infeasible");
  EXPECT_FALSE(fs::exists(dir_ / "trajectory.csv"));
}

TEST_F(Cli, AnUnwritableOutputFolderIsBadInput) {
  const fs::path file = Write("plain_file", "x");
  const CliRun r = Dpem("solve parallel --cycle ece15 --quiet " + std::string(kFast) + " --out " +
                        (file / "sub").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
}

TEST_F(Cli, CsvCycleFromTheReferenceData) {
  const fs::path ftp = fs::path(DPEM_TEST_DATA_DIR) / "cycles" / "ftp75.csv";
  if (!fs::exists(ftp)) GTEST_SKIP() << ftp << " is absent";
  const CliRun r = Dpem("solve parallel " + std::string(kFast) + " --cycle " + ftp.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("ftp75"), std::string::npos);
  EXPECT_NE(r.out.find("17.7"), std::string::npos) << r.out;  // 17.77 km
}

// ---- dpem compare and the plot script ----

namespace {

// Debian's Python with matplotlib, as the command line looks for it first ("" when absent).
std::string PlotPython() {
  for (const char* python : {"/usr/bin/python3", "python3"}) {
    const std::string probe = std::string(python) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return python;
  }
  return "";
}

int Lines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

#ifdef DPEM_HAVE_SDP
const std::vector<std::string> kControllers = {"dp", "ecms", "aecms", "pmp", "rule", "sdp"};
#else
const std::vector<std::string> kControllers = {"dp", "ecms", "aecms", "pmp", "rule"};
#endif

}  // namespace

TEST_F(Cli, CompareWritesTheTableTheFilesAndThePlots) {
  const CliRun r =
      Dpem(std::string("compare parallel --cycle ece15 ") + kFast + " --out " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* column : {"fuel kg", "l/100km", "final SOC", "corr. kg", "gap DP", "starts"}) {
    EXPECT_NE(r.out.find(column), std::string::npos) << column;
  }
  std::ifstream in(dir_ / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["controllers"].size(), kControllers.size());
  for (std::size_t i = 0; i < kControllers.size(); ++i) {
    const nlohmann::json& c = j["controllers"][i];
    EXPECT_EQ(c["name"], kControllers[i]);
    for (const char* key :
         {"status", "problem", "cycle", "fuel_kg", "fuel_l_per_100km", "final_soc",
          "soc_corrected_fuel_kg", "electric_energy_kj", "engine_starts", "distance_km",
          "solve_time_s", "pairs_evaluated", "peak_bytes", "options", "gap_to_dp_percent"}) {
      EXPECT_TRUE(c.contains(key)) << kControllers[i] << ": " << key;
    }
    EXPECT_EQ(c["status"], kControllers[i] == std::string("dp") ? "optimal" : "completed");
    EXPECT_EQ(Lines(dir_ / ("trajectory_" + kControllers[i] + ".csv")), 1 + 195 + 1);
  }
  EXPECT_EQ(j["controllers"][0]["gap_to_dp_percent"], 0.0);
  EXPECT_GT(Lines(dir_ / "engine_map.csv"), 100);
  if (PlotPython().empty()) {
    EXPECT_NE(r.out.find("plots skipped"), std::string::npos) << r.out;
  } else {
    for (const char* plot : {"soc.png", "soc.svg", "engine_points.png", "engine_points.svg"}) {
      EXPECT_GT(fs::file_size(dir_ / plot), 1000u) << plot;
    }
  }
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(Cli, CompareSkipsThePlotsWithAMessageWithoutMatplotlib) {
  const CliRun r = Dpem(std::string("compare parallel --cycle ece15 --controllers rule ") + kFast +
                        " --out " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // The same run with an interpreter that cannot import matplotlib.
  const std::string command = "DPEM_PYTHON=/nonexistent/python3 " + std::string(DPEM_BINARY) +
                              " compare parallel --cycle ece15 --controllers rule " + kFast +
                              " --out " + (dir_ / "no_plots").string() + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 0) << out;
  EXPECT_NE(out.find("plots skipped: no Python with matplotlib"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir_ / "no_plots" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "no_plots" / "soc.png"));
}

TEST_F(Cli, CompareRefusesBadControllersAndOptionsWithTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--controllers dp,fuzzy", "unknown controller 'fuzzy'"},
      {"--controllers thermostat", "does not apply to problem 'parallel'"},
      {"--controllers dp,dp", "named twice"},
      {"--controllers ,", "no controllers named"},
      {"--soc-correction sometimes", "soc-correction"},
  };
  for (const auto& [args, message] : cases) {
    const CliRun r = Dpem("compare parallel --cycle ece15 " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
  }
  const CliRun conventional = Dpem("compare conventional --cycle ece15");
  EXPECT_EQ(conventional.exit_code, 2) << conventional.out;
  EXPECT_NE(conventional.out.find("no causal controller applies"), std::string::npos)
      << conventional.out;
  const fs::path bad = Write("bad_controllers.toml", "[ecms]\nequivalence = 2\n");
  const CliRun r = Dpem("compare parallel --cycle ece15 --controller-config " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("unknown key 'ecms.equivalence'"), std::string::npos) << r.out;
}

TEST_F(Cli, CompareExitsWithThreeWhenAControllerCannotFinish) {
  const fs::path config = Write("stuck.toml",
                                "[battery]\nmax_charge_current = 1.0\n"
                                "[soc]\ninitial = 0.41\nfinal_min = 0.59\nfinal_max = 0.6\n");
  const CliRun r = Dpem("compare parallel --cycle ece15 --no-plots " + std::string(kFast) +
                        " --config " + config.string() + " --out " + dir_.string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("dp did not complete"), std::string::npos) << r.out;
  std::ifstream in(dir_ / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["controllers"][0]["status"], "infeasible");
  EXPECT_FALSE(fs::exists(dir_ / "trajectory_dp.csv"));
}

TEST_F(Cli, ControllersPrintsAConfigThatCompareReadsBack) {
  const CliRun list = Dpem("controllers");
  ASSERT_EQ(list.exit_code, 0) << list.out;
  for (const char* text : {"ecms", "aecms", "pmp", "rule", "thermostat", "[shooting]"}) {
    EXPECT_NE(list.out.find(text), std::string::npos) << text;
  }
  std::string edited = list.out;
  const std::string from = "proportional_gain = 20.0";
  ASSERT_NE(edited.find(from), std::string::npos) << list.out;
  edited.replace(edited.find(from), from.size(), "proportional_gain = 60.0");
  const fs::path config = Write("controllers.toml", edited);
  const CliRun r =
      Dpem("compare parallel --cycle ece15 --controllers aecms --no-plots " + std::string(kFast) +
           " --controller-config " + config.string() + " --out " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir_ / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(in)["controllers"][0]["details"]["proportional_gain"], 60.0);
}

// The plot module the binary runs lies beside it (BUILD/share/dpem, as PREFIX/share/dpem when
// installed), a copy of the Python package's, not a source path compiled into the binary.
TEST_F(Cli, ThePlotModuleLiesBesideTheBinary) {
  const fs::path beside =
      fs::path(DPEM_BINARY).parent_path().parent_path() / "share" / "dpem" / "compare_plots.py";
  ASSERT_TRUE(fs::is_regular_file(beside)) << beside;
  std::ifstream a(beside), b(std::string(DPEM_SOURCE_DIR) + "/python/dpem/compare_plots.py");
  const std::string copy((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string source((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  EXPECT_EQ(copy, source);
}

TEST_F(Cli, ThePlotScriptDrawsASmallComparison) {
  const std::string python = PlotPython();
  if (python.empty()) GTEST_SKIP() << "no Python with matplotlib: the plot script is not tested";
  Write("summary.json",
        R"({"problem": "toy", "cycle": "tiny", "controllers": [
             {"name": "dp", "status": "optimal"}, {"name": "rule", "status": "optimal"},
             {"name": "lost", "status": "infeasible"}]})");
  const std::string header = "time_s,cycle_speed_mps,soc,engine_speed,engine_torque,engine_on\n";
  Write("trajectory_dp.csv",
        header + "0,0,0.5,0,0,0\n1,5,0.49,200,60,1\n2,8,0.48,250,80,1\n3,,0.5,,,\n");
  Write("trajectory_rule.csv",
        header + "0,0,0.5,0,0,0\n1,5,0.51,200,30,1\n2,8,0.5,250,90,1\n3,,0.52,,,\n");
  std::string map = "speed_rad_s,torque_Nm,efficiency,max_torque_Nm\n";
  for (double w : {100.0, 300.0, 500.0}) {
    for (double t : {0.0, 50.0, 100.0}) {
      map += std::to_string(w) + "," + std::to_string(t) + "," +
             (t <= 90.0 ? std::to_string(0.3 * t / (t + 20.0)) : "") + ",90\n";
    }
  }
  Write("engine_map.csv", map);
  const std::string command = python + " " + std::string(DPEM_SOURCE_DIR) +
                              "/python/dpem/compare_plots.py " + dir_.string() + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0);
  for (const char* plot : {"soc.png", "soc.svg", "engine_points.png", "engine_points.svg"}) {
    ASSERT_TRUE(fs::exists(dir_ / plot)) << plot;
    EXPECT_GT(fs::file_size(dir_ / plot), 1000u) << plot;
  }
  // Without the map only the SOC figure; without a completed run, an error exit.
  fs::remove(dir_ / "engine_map.csv");
  fs::remove(dir_ / "engine_points.png");
  EXPECT_EQ(std::system(command.c_str()), 0);
  EXPECT_FALSE(fs::exists(dir_ / "engine_points.png"));
  Write("summary.json", R"({"controllers": [{"name": "lost", "status": "infeasible"}]})");
  EXPECT_NE(std::system(command.c_str()), 0);
}

TEST_F(Cli, AFinalStateOutsideTheBoxIsNeverOptimalAndExitsWithThree) {
  // The level set with an interpolated policy and no exact last stages drifts below the SOC box;
  // the result is complete but breaks the final constraint.
  const std::string drift = "--boundary levelset --forward interpolate --exact-final-stages 0 ";
  CliRun r = Dpem("solve parallel --cycle ece15 --state-points 61 --input-points 21 " + drift +
                  "--out " + dir_.string());
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("final constraint violated"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("below [0.5, 0.6]"), std::string::npos) << r.out;
  {
    std::ifstream in(dir_ / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["status"], "final_constraint_violated");
    EXPECT_LT(j["final_soc"].get<double>(), 0.5);
    EXPECT_FALSE(j["final_state_in_box"].get<bool>());
  }
  EXPECT_TRUE(fs::exists(dir_ / "trajectory.csv"));  // whole, for inspection
  // The defaults (re-optimizing, the last two stages exact) meet the box on the same grid.
  r = Dpem(
      "solve parallel --cycle ece15 --state-points 61 --input-points 21 --boundary levelset "
      "--out " +
      dir_.string());
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir_ / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_GE(j["final_soc"].get<double>(), 0.5 - 1e-9);
}

TEST_F(Cli, CompareRunsTheBookSystemsWithTheControllersTheirCapabilitiesAdmit) {
  // Which controllers run is decided by what each problem offers: an energy store and a DC/DC
  // (the frequency split), an engine switched by its store (the hysteresis), a route with speed
  // and time states (cruising). ECE-15: one city cycle, seconds even under the sanitizers.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"supercap-ev", "filter"}, {"flywheel", "hysteresis"}, {"eco-driving", "cruise"}};
  for (const auto& [problem, controller] : cases) {
    const fs::path out = dir_ / problem;
    const CliRun r = Dpem("compare " + problem + " --cycle ece15 --no-plots --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << problem << "\n" << r.out;
    std::ifstream in(out / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j["controllers"].size(), 2u) << problem;
    EXPECT_EQ(j["controllers"][1]["name"], controller) << problem;
    EXPECT_EQ(j["controllers"][1]["status"], "completed") << problem;
    EXPECT_GE(j["controllers"][1]["gap_to_dp_percent"].get<double>(), -1.0) << problem;
    EXPECT_TRUE(fs::exists(out / ("trajectory_" + controller + ".csv"))) << problem;
  }
  // A controller whose needs the problem does not meet is refused with what it lacks.
  const CliRun r = Dpem("compare supercap-ev --cycle ece15 --controllers dp,ecms");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("needs a battery SOC"), std::string::npos) << r.out;
}
