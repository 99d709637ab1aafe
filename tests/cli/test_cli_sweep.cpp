// `dpem sweep`: every point of a product of lists, ranges and cycles is the result `dpem run` gives
// for a run file with that point's values; a failing point is a row; a sweep killed with SIGKILL
// resumes to the same table; MPI ranks give the local table row for row; bad sweeps are refused
// before any work, naming the key.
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

using dpem::testing::Dpem;

std::string Read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The table's rows without the time each took.
nlohmann::json SteadyRows(const fs::path& out) {
  nlohmann::json rows = nlohmann::json::parse(Read(out / "table.json"))["rows"];
  for (auto& row : rows) row.erase("seconds");
  return rows;
}

// A small parallel HEV: coarse grids on ECE-15 and UDDS.
constexpr const char* kBase = R"(cycle = "ece15"
[run]
problem = "parallel"
[grid]
state_points = 26
input_points = 11
)";

class Sweep : public dpem::testing::FolderTest {
 protected:
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path Small() {
    return Write("sweep.toml", std::string(kBase) + R"([sweep]
cycles = ["ece15", "udds"]
"gearbox.final_drive" = [0.9, 1.1]
battery.capacity_ah = {from = 5, to = 7, step = 1}
)");
  }
};

TEST_F(Sweep, EveryPointIsTheRunOfItsValuesInProductOrder) {
  const fs::path out = dir_ / "out";
  const auto r = Dpem("sweep " + Small().string() + " --out " + out.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json rows = nlohmann::json::parse(Read(out / "table.json"))["rows"];
  ASSERT_EQ(rows.size(), 12u);  // 2 cycles x 3 capacities x 2 ratios, the last key fastest
  EXPECT_EQ(rows[0]["cycle"], "ece15");
  EXPECT_EQ(rows[11]["cycle"], "udds");
  EXPECT_EQ(rows[1]["gearbox.final_drive"], 1.1);
  EXPECT_EQ(rows[2]["battery.capacity_ah"], 6);
  // Point 9 (udds, 6 Ah, 1.1) against `dpem run` of a run file that sets those values by hand.
  const fs::path run = Write("point9.toml", std::string(R"(cycle = "udds"
[run]
problem = "parallel"
[grid]
state_points = 26
input_points = 11
[gearbox]
final_drive = 1.1
[battery]
capacity_ah = 6
)"));
  const fs::path single = dir_ / "single";
  ASSERT_EQ(Dpem("run " + run.string() + " --out " + single.string() + " -q").exit_code, 0);
  const nlohmann::json s = nlohmann::json::parse(Read(single / "summary.json"));
  const nlohmann::json& row = rows[9];
  ASSERT_EQ(row["cycle"], "udds");
  ASSERT_EQ(row["battery.capacity_ah"], 6);
  EXPECT_EQ(row["status"], "optimal");
  EXPECT_EQ(row["fuel_kg"].get<double>(), s["fuel_kg"].get<double>());
  EXPECT_EQ(row["soc_corrected_fuel_kg"].get<double>(), s["soc_corrected_fuel_kg"].get<double>());
  EXPECT_EQ(row["final_state"]["soc"].get<double>(), s["final_soc"].get<double>());
  // The CSV holds the same rows, a header naming the keys.
  const std::string csv = Read(out / "table.csv");
  EXPECT_EQ(csv.rfind("point,cycle,battery.capacity_ah,gearbox.final_drive,status,", 0), 0u)
      << csv.substr(0, 200);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  // Threads change nothing.
  const fs::path one = dir_ / "one";
  ASSERT_EQ(Dpem("sweep " + Small().string() + " --jobs 1 --out " + one.string() + " -q").exit_code,
            0);
  EXPECT_EQ(SteadyRows(one), SteadyRows(out));
}

TEST_F(Sweep, AComparisonPerPointIsWhatDpemCompareGives) {
  const std::string head = R"(cycle = "ece15"
[run]
problem = "parallel"
command = "compare"
controllers = "dp,ecms"
[grid]
state_points = 26
input_points = 11
)";
  const fs::path file =
      Write("compare.toml", head + "[sweep]\n\"gearbox.final_drive\" = [0.9, 1.1]\n");
  const fs::path out = dir_ / "out";
  const auto r = Dpem("sweep " + file.string() + " --out " + out.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json rows = nlohmann::json::parse(Read(out / "table.json"))["rows"];
  ASSERT_EQ(rows.size(), 2u);
  const fs::path run = Write("point1.toml", head + "[gearbox]\nfinal_drive = 1.1\n");
  const fs::path single = dir_ / "single";
  ASSERT_EQ(Dpem("run " + run.string() + " --no-plots -q --out " + single.string()).exit_code, 0);
  const nlohmann::json s = nlohmann::json::parse(Read(single / "summary.json"));
  for (const nlohmann::json& c : s["controllers"]) {
    if (c["name"] == "dp") {
      EXPECT_EQ(rows[1]["soc_corrected_fuel_kg"].get<double>(),
                c["soc_corrected_fuel_kg"].get<double>());
    } else {
      ASSERT_EQ(c["name"], "ecms");
      const nlohmann::json& e = rows[1]["controllers"]["ecms"];
      EXPECT_EQ(e["status"], "completed");
      EXPECT_EQ(e["soc_corrected_fuel_kg"].get<double>(), c["soc_corrected_fuel_kg"].get<double>());
      EXPECT_EQ(e["gap_to_dp_percent"].get<double>(), c["gap_to_dp_percent"].get<double>());
    }
  }
  EXPECT_NE(Read(out / "table.csv").find(",ecms.status,ecms.soc_corrected_fuel_l_per_100km,"),
            std::string::npos);
}

TEST_F(Sweep, AFailingPointIsARowAndTheSweepGoesOn) {
  const fs::path file = Write("bad.toml", std::string(kBase) + R"([sweep]
battery.capacity_ah = [6, -1]
)");
  const fs::path out = dir_ / "out";
  const auto r = Dpem("sweep " + file.string() + " --out " + out.string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json rows = nlohmann::json::parse(Read(out / "table.json"))["rows"];
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["status"], "optimal");
  EXPECT_EQ(rows[1]["status"], "error");
  EXPECT_NE(rows[1]["message"].get<std::string>().find("capacity_ah"), std::string::npos)
      << rows[1]["message"];
  EXPECT_TRUE(rows[1]["fuel_kg"].is_null());
}

TEST_F(Sweep, AKilledSweepResumesToTheSameTable) {
  // Points of some tens of milliseconds, one at a time, so that the kill lands mid-sweep.
  const fs::path file = Write("long.toml", R"(cycle = "udds"
[run]
problem = "parallel"
[grid]
state_points = 81
input_points = 21
[sweep]
battery.capacity_ah = {from = 4.0, to = 9.0, step = 0.5}
)");
  const fs::path full = dir_ / "full";
  ASSERT_EQ(Dpem("sweep " + file.string() + " --out " + full.string() + " -q").exit_code, 0);

  const fs::path out = dir_ / "out";
  const fs::path journal = out / "journal.jsonl";
  const std::string kill =
      "sh -c '" + std::string(DPEM_BINARY) + " sweep " + file.string() + " --jobs 1 -q --out " +
      out.string() + " & pid=$!; while kill -0 $pid 2>/dev/null && [ \"$(cat " + journal.string() +
      " 2>/dev/null | wc -l)\" -lt 3 ]; do sleep 0.01; done; kill -9 $pid; wait $pid' 2>/dev/null";
  ASSERT_NE(std::system(kill.c_str()), -1);
  ASSERT_TRUE(fs::exists(journal));
  ASSERT_FALSE(fs::exists(out / "table.csv"));
  // A torn line, as a kill during a write leaves.
  std::ofstream(journal, std::ios::app) << R"({"point": 7, "stat)";
  int finished = -1;  // the header aside
  {
    std::ifstream in(journal);
    for (std::string line; std::getline(in, line);) finished += line.back() == '}';
  }
  ASSERT_GE(finished, 2);

  // Without --resume the journal is not overwritten.
  const auto refused = Dpem("sweep " + file.string() + " --out " + out.string() + " -q");
  EXPECT_EQ(refused.exit_code, 2) << refused.out;
  EXPECT_NE(refused.out.find("--resume"), std::string::npos) << refused.out;

  const auto r = Dpem("sweep " + file.string() + " --out " + out.string() + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find(std::to_string(finished) + " of 11 points from the journal, " +
                       std::to_string(11 - finished) + " to solve"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(SteadyRows(out), SteadyRows(full));
  EXPECT_FALSE(fs::exists(journal));
}

TEST_F(Sweep, BadSweepsAreRefusedBeforeAnyWork) {
  struct Case {
    const char* sweep;
    const char* expected;
  };
  const Case cases[] = {
      {"vehicle.no_such_key = [1, 2]", "the problem parallel has no parameter vehicle.no_such_key"},
      {"battery.capacity_ah = []", "battery.capacity_ah: an empty list"},
      {"battery.capacity_ah = {from = 5, to = 7, step = 0}", "a step of zero"},
      {"battery.capacity_ah = {from = 7, to = 5, step = 1}", "the range is empty"},
      {"battery.capacity_ah = 6", "takes a list"},
      {"battery.capacity_ah = {from = 5, to = 9007199254740993, step = 1}",
       "to = 9007199254740993 is beyond 2^53"},
      {"vehicle.mass = {from = 1, to = 10000, step = 1}\nbattery.capacity_ah = {from = 1, to = "
       "1000, step = 1}",
       "more than 1000000 (pass --yes"},
      {"", "sweeps nothing"},
  };
  for (const Case& c : cases) {
    const fs::path file = Write("bad.toml", std::string(kBase) + "[sweep]\n" + c.sweep + "\n");
    const fs::path out = dir_ / "out";
    const auto r = Dpem("sweep " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.sweep << "\n" << r.out;
    EXPECT_NE(r.out.find(c.expected), std::string::npos) << c.sweep << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.sweep;  // nothing written
  }
  const auto none = Dpem("sweep " + Write("plain.toml", kBase).string());
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.out.find("no [sweep] table"), std::string::npos) << none.out;
}

#ifdef DPEM_MPIEXEC
TEST_F(Sweep, MpiRanksGiveTheLocalTableRowForRow) {
  const fs::path local = dir_ / "local";
  ASSERT_EQ(Dpem("sweep " + Small().string() + " --out " + local.string() + " -q").exit_code, 0);
  for (int ranks : {2, 3}) {  // 3: one rank more than the cores
    const fs::path out = dir_ / ("mpi" + std::to_string(ranks));
    const std::string command = "OMP_WAIT_POLICY=passive " + std::string(DPEM_MPIEXEC) +
                                " --allow-run-as-root --oversubscribe -n " + std::to_string(ranks) +
                                " " + DPEM_BINARY + " sweep " + Small().string() + " -q --out " +
                                out.string() + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    EXPECT_EQ(SteadyRows(out), SteadyRows(local)) << ranks << " ranks";
    const nlohmann::json stats = nlohmann::json::parse(Read(out / "stats.json"));
    EXPECT_EQ(stats["ranks"], ranks);
  }
}
#endif

}  // namespace
