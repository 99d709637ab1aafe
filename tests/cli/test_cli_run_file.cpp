// The run file: every result folder holds the resolved run.toml of its run, `dpem run` reproduces
// the result from it bit for bit, flags override the file's values, and a bad file names its
// file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "models/mat_test_files.hpp"

namespace fs = std::filesystem;

namespace {

using dpem::testing::CliRun;
using dpem::testing::Dpem;

class RunFile : public dpem::testing::FolderTest {
 protected:
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
};

std::string Read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// summary.json without what differs from run to run: times, notes (which quote times), the
// folder's own name.
nlohmann::json Steady(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* key : {"solve_time_s", "backward_time_s", "forward_time_s", "setup_time_s",
                            "run_time_s", "note", "build_time_s", "seconds", "linear_seconds"}) {
      j.erase(key);
    }
    for (auto& [key, value] : j.items()) value = Steady(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = Steady(value);
  }
  return j;
}

nlohmann::json Json(const fs::path& file) { return Steady(nlohmann::json::parse(Read(file))); }

nlohmann::json Summary(const fs::path& folder) { return Json(folder / "summary.json"); }

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST_F(RunFile, ASolvesRunTomlReproducesItBitForBit) {
  // A configured problem, a file cycle would do as well; a parameter away from its default.
  const fs::path config = Write("c.toml", "[battery]\ncapacity_ah = 6.3\n");
  const fs::path a = dir_ / "a", b = dir_ / "b";
  ASSERT_EQ(Dpem("solve parallel --cycle ece15 --state-points 41 --input-points 21 --threads 1 "
                 "--boundary levelset -q --config " +
                 config.string() + " --out " + a.string())
                .exit_code,
            0);
  ASSERT_TRUE(fs::exists(a / "run.toml"));
  const std::string toml = Read(a / "run.toml");
  EXPECT_NE(toml.find("capacity_ah = 6.3"), std::string::npos);
  EXPECT_NE(toml.find("boundary = \"levelset\""), std::string::npos);
  EXPECT_NE(toml.find("state_points = 41"), std::string::npos);
  const CliRun r = Dpem("run " + (a / "run.toml").string() + " -q --out " + b.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(Read(a / "trajectory.csv"), Read(b / "trajectory.csv"));
  EXPECT_EQ(Summary(a), Summary(b));
  EXPECT_EQ(Read(a / "run.toml"), Read(b / "run.toml"));
}

TEST_F(RunFile, ACompareRunTomlHoldsTheControllersAndTheirTables) {
  const fs::path controllers = Write("ctl.toml", "[aecms]\nproportional_gain = 35.0\n");
  const fs::path a = dir_ / "a", b = dir_ / "b";
  ASSERT_EQ(Dpem("compare parallel --cycle ece15 --controllers dp,aecms,rule --state-points 41 "
                 "--input-points 21 --threads 1 --no-plots -q --controller-config " +
                 controllers.string() + " --out " + a.string())
                .exit_code,
            0);
  const std::string toml = Read(a / "run.toml");
  EXPECT_NE(toml.find("command = \"compare\""), std::string::npos);
  EXPECT_NE(toml.find("controllers = \"dp,aecms,rule\""), std::string::npos);
  EXPECT_NE(toml.find("proportional_gain = 35.0"), std::string::npos);
  const CliRun r = Dpem("run " + (a / "run.toml").string() + " --no-plots -q --out " + b.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* name : {"dp", "aecms", "rule"}) {
    const std::string file = std::string("trajectory_") + name + ".csv";
    EXPECT_EQ(Read(a / file), Read(b / file)) << name;
  }
  EXPECT_EQ(Summary(a), Summary(b));
  EXPECT_EQ(Summary(b)["controllers"][1]["details"]["proportional_gain"], 35.0);
}

TEST_F(RunFile, FlagsOverrideTheFileAndTheFileOverridesTheDefaults) {
  const fs::path a = dir_ / "a";
  ASSERT_EQ(Dpem("solve parallel --cycle ece15 --state-points 26 --input-points 11 --threads 1 -q "
                 "--out " +
                 a.string())
                .exit_code,
            0);
  // The file's [solver] over the problem's default (the boundary line) ...
  const std::string edited =
      Replace(Read(a / "run.toml"), "boundary = \"line\"", "boundary = \"levelset\"");
  const fs::path file = Write("edited.toml", edited);
  const fs::path b = dir_ / "b", c = dir_ / "c";
  ASSERT_EQ(Dpem("run " + file.string() + " -q --out " + b.string()).exit_code, 0);
  EXPECT_EQ(Summary(b)["options"]["boundary"], "levelset");
  EXPECT_EQ(Summary(b)["options"]["threads"], 1);
  // ... and the flags over the file.
  const CliRun r = Dpem("run " + file.string() +
                        " --boundary line --threads 2 --cycle jp1015 "
                        "--state-points 31 -q --out " +
                        c.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = Summary(c);
  EXPECT_EQ(j["options"]["boundary"], "line");
  // (summary.json gives the threads a stage used; the run file what was asked for.)
  EXPECT_NE(Read(c / "run.toml").find("threads = 2"), std::string::npos);
  EXPECT_EQ(j["options"]["state_grid"][0], 31);
  EXPECT_EQ(j["cycle"], "jp1015");
}

#ifdef DPEM_HAVE_SDP

// Every file of an sdp folder but its manifest, which names the command that wrote it.
void ExpectTheSameSdpFolder(const fs::path& a, const fs::path& b) {
  for (const char* file :
       {"policy.csv", "driver_states.csv", "transitions.csv", "trajectory.csv", "run.toml"}) {
    EXPECT_EQ(Read(a / file), Read(b / file)) << file;
  }
  EXPECT_EQ(Json(a / "statistics.json"), Json(b / "statistics.json"));
  EXPECT_EQ(Summary(a), Summary(b));
}

TEST_F(RunFile, AnSdpsRunTomlReproducesItBitForBit) {
  // A configured problem and settings away from their defaults, so that the file must carry them.
  const fs::path config = Write("c.toml", "[battery]\ncapacity_ah = 6.3\n");
  const fs::path a = dir_ / "a", b = dir_ / "b";
  const CliRun sdp = Dpem(
      "sdp parallel --train-cycles ece15,eudc --cycle jp1015 --state-points 21 --input-points 11 "
      "--soc-quadratic 0.25 --speed-step 1.5 --mode table -q --config " +
      config.string() + " --out " + a.string());
  ASSERT_EQ(sdp.exit_code, 0) << sdp.out;
  const std::string toml = Read(a / "run.toml");
  for (const char* line :
       {"command = \"sdp\"", "capacity_ah = 6.3", "cycle = \"jp1015\"", "[sdp]",
        "train_cycles = \"ece15,eudc\"", "evaluate = true", "soc_quadratic = 0.25",
        "speed_step = 1.5", "mode = \"table\"", "state_points = 21", "input_points = 11"}) {
    EXPECT_NE(toml.find(line), std::string::npos) << line << "\n" << toml;
  }
  // An SDP has no DP solver options to record.
  EXPECT_EQ(toml.find("[solver]"), std::string::npos);
  const CliRun r = Dpem("run " + (a / "run.toml").string() + " -q --out " + b.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  ExpectTheSameSdpFolder(a, b);
  EXPECT_EQ(Summary(b)["options"]["mode"], "table");
  EXPECT_EQ(Json(b / "statistics.json")["settings"]["soc_quadratic_kg"], 0.25);
}

TEST_F(RunFile, FlagsOverAnSdpsFileAndTheFileOverTheDefaults) {
  const fs::path a = dir_ / "a";
  ASSERT_EQ(Dpem("sdp parallel --train-cycles ece15 --state-points 21 --input-points 11 -q --out " +
                 a.string())
                .exit_code,
            0);
  // Without --cycle the policy ran on no cycle, and the file says so.
  EXPECT_NE(Read(a / "run.toml").find("evaluate = false"), std::string::npos);
  EXPECT_FALSE(fs::exists(a / "summary.json"));
  // The file's [sdp] over the defaults (policy iteration) ...
  const fs::path file =
      Write("edited.toml", Replace(Read(a / "run.toml"), "method = \"pi\"", "method = \"vi\""));
  const fs::path b = dir_ / "b", c = dir_ / "c";
  ASSERT_EQ(Dpem("run " + file.string() + " -q --out " + b.string()).exit_code, 0);
  EXPECT_EQ(Json(b / "statistics.json")["method"], "value iteration");
  EXPECT_FALSE(fs::exists(b / "summary.json"));
  // ... and the flags over the file: a cycle to run the policy on, the grid, the threads.
  const CliRun r = Dpem("run " + file.string() +
                        " --cycle jp1015 --state-points 15 --threads 2 -q --out " + c.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json statistics = Json(c / "statistics.json");
  EXPECT_EQ(statistics["soc_points"], 15);
  EXPECT_EQ(statistics["method"], "value iteration");
  EXPECT_EQ(Summary(c)["cycle"], "jp1015");
  const std::string toml = Read(c / "run.toml");
  EXPECT_NE(toml.find("threads = 2"), std::string::npos) << toml;
  EXPECT_NE(toml.find("evaluate = true"), std::string::npos) << toml;
  // The resolved file of the overridden run reproduces that run.
  const fs::path d = dir_ / "d";
  ASSERT_EQ(Dpem("run " + (c / "run.toml").string() + " -q --out " + d.string()).exit_code, 0);
  ExpectTheSameSdpFolder(c, d);
  // A DP solver option has nothing to act on.
  const CliRun bad = Dpem("run " + file.string() + " --boundary levelset -q");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--boundary"), std::string::npos) << bad.out;
}

#endif  // DPEM_HAVE_SDP

TEST_F(RunFile, InfoPrintsARunFileThatRuns) {
  const CliRun info = Dpem("info series --run-file");
  ASSERT_EQ(info.exit_code, 0) << info.out;
  for (const char* table : {"[run]", "[grid]", "[solver]", "[thermostat]", "[engine]"}) {
    EXPECT_NE(info.out.find(table), std::string::npos) << table;
  }
  const fs::path file = Write("series.toml", info.out);
  const CliRun r = Dpem("run " + file.string() +
                        " --cycle ece15 --state-points 26 --input-points 11 --threads 1 -q");
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST_F(RunFile, ABadRunFileNamesItsFileLineAndKey) {
  const fs::path unknown = Write("unknown.toml", "[run]\nproblem = \"parallel\"\n[solvr]\nx = 1\n");
  CliRun r = Dpem("run " + unknown.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("unknown.toml:3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solvr"), std::string::npos) << r.out;
  const fs::path nameless = Write("nameless.toml", "[grid]\nstate_points = 26\n");
  r = Dpem("run " + nameless.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no [run] problem"), std::string::npos) << r.out;
  const fs::path range =
      Write("range.toml", "[run]\nproblem = \"parallel\"\n[solver]\nboundary = \"lines\"\n");
  r = Dpem("run " + range.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("solver.boundary"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("levelset"), std::string::npos) << r.out;
  // The tables of another problem than the one it names.
  const fs::path other =
      Write("other.toml", "[run]\nproblem = \"conventional\"\n[battery]\ncapacity_ah = 6.0\n");
  r = Dpem("run " + other.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("battery"), std::string::npos) << r.out;
  EXPECT_NE(Dpem("run " + (dir_ / "absent.toml").string()).exit_code, 0);
}

}  // namespace
