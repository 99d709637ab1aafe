// `dpem sweep FILE`: every point of a sweep plan solved, locally or over MPI ranks, into one
// table (sweep_plan.hpp, sweep_table.hpp, sweep_schedule.hpp).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "dpem/base/atomic_file.hpp"
#include "dpem/problems/output.hpp"
#include "interrupt.hpp"
#include "output_files.hpp"
#include "sweep_schedule.hpp"
#include "sweep_table.hpp"

namespace dpem::cli {

namespace {

double Seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Points done, failed and the time left, on stderr: rewritten in place on a terminal, a line
// every ten seconds otherwise (a batch job's log).
class SweepProgress {
 public:
  SweepProgress(bool enabled, int64_t total)
      : enabled_(enabled), tty_(::isatty(STDERR_FILENO) != 0), total_(total), start_(Seconds()) {}
  void Update(int64_t done, int64_t failed, bool last) {
    if (!enabled_) return;
    const double now = Seconds();
    if (!last && now - shown_ < (tty_ ? 0.5 : 10.0)) return;
    shown_ = now;
    const double elapsed = now - start_;
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "%ssweep: %lld/%lld points done, %lld failed, %.2f points/s, ETA %.0f s%s",
                 tty_ ? "\r" : "", static_cast<long long>(done), static_cast<long long>(total_),
                 static_cast<long long>(failed), rate, left, tty_ && !last ? "" : "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_, tty_;
  int64_t total_;
  double start_, shown_ = -1e300;
};

bool Failed(const nlohmann::json& row) {
  const std::string s = row.value("status", std::string());
  return s != "optimal";
}

}  // namespace

int RunSweep(const SweepFlags& f) {
  const SweepPlan plan =
      SweepPlan::Load(f.file, f.yes ? std::numeric_limits<int64_t>::max() : kSweepPointsWithoutYes);
  const bool distributed = LaunchedByMpi();
  if (distributed && !HaveMpi()) RunSweepDistributed({}, {}, nullptr);  // throws its message
  if (f.resume && f.out.empty()) throw UsageError("--resume needs the --out of the sweep");

  SweepWork work;
  work.plan = &plan;
  work.todo.assign(static_cast<std::size_t>(plan.size()), 1);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Locally, points in parallel (one thread each) use the cores best; over MPI, a rank per core.
  work.jobs = f.jobs > 0 ? f.jobs : (distributed ? 1 : cores);
  work.threads = f.threads > 0 ? f.threads : 1;
  if (f.point_folders) {
    if (f.out.empty()) throw UsageError("--point-folders needs --out");
    work.point_folders = std::filesystem::path(f.out) / "points";
  }

  // Rank 0 (or the only process) keeps the journal and writes the table; the others only solve.
  const bool collector = LauncherRank() == 0;
  std::optional<SweepJournal> journal;
  std::vector<nlohmann::json> rows(static_cast<std::size_t>(plan.size()));
  int64_t done = 0, failed = 0;
  if (collector && !f.out.empty()) {
    CheckOutput(f.out, false);
    journal.emplace(f.out, plan, f.resume);
    rows = journal->rows();
    for (int64_t i = 0; i < plan.size(); ++i) {
      if (rows[i].is_null()) continue;
      work.todo[i] = 0;
      ++done;
      failed += Failed(rows[i]);
    }
    if (!f.quiet && f.resume) {
      std::printf("resuming %s: %lld of %lld points from the journal, %lld to solve\n",
                  f.out.c_str(), static_cast<long long>(done), static_cast<long long>(plan.size()),
                  static_cast<long long>(plan.size() - done));
    }
  }
  SweepProgress progress(collector && !f.quiet, plan.size());
  std::vector<double> busy;  // seconds of solving per rank
  const double start = Seconds();
  const RowSink sink = [&](const nlohmann::json& row, int rank) {
    const auto i = row["point"].get<int64_t>();
    rows[i] = row;
    if (journal) journal->Append(row);
    ++done;
    failed += Failed(row);
    if (busy.size() <= static_cast<std::size_t>(rank)) busy.resize(rank + 1, 0.0);
    busy[rank] += row.value(kSweepTimingKey, 0.0);
    progress.Update(done, failed, false);
  };
  int ranks = 1;
  try {
    if (distributed) {
      if (RunSweepDistributed(work, sink, &ranks) != 0) return kOptimal;
    } else {
      RunSweepLocal(work, sink);
    }
  } catch (const Interrupted&) {
    if (journal) {
      std::fprintf(stderr,
                   "dpem: %lld of %lld points are saved in %s/journal.jsonl; --resume "
                   "continues the sweep\n",
                   static_cast<long long>(done), static_cast<long long>(plan.size()),
                   f.out.c_str());
    }
    throw;
  }
  const double wall = Seconds() - start;
  progress.Update(done, failed, true);

  const std::string csv = SweepTableCsv(plan, rows);
  nlohmann::json stats = {
      {"points", plan.size()},
      {"failed", failed},
      {"ranks", ranks},
      {"jobs_per_rank", work.jobs},
      {"threads_per_point", work.threads},
      {"wall_seconds", wall},
      {"points_per_second", wall > 0.0 ? static_cast<double>(plan.size()) / wall : 0.0}};
  nlohmann::json per_rank = nlohmann::json::array();
  for (std::size_t r = 0; r < busy.size(); ++r) {
    // Rank 0's share is over its solving threads; the manager's own polling is not work.
    const double capacity = wall * (r == 0 ? work.jobs : 1);
    per_rank.push_back({{"rank", r},
                        {"busy_seconds", busy[r]},
                        {"idle_share", capacity > 0.0 ? 1.0 - busy[r] / capacity : 0.0}});
  }
  stats["per_rank"] = per_rank;
  if (!f.out.empty()) {
    const std::filesystem::path out(f.out);
    nlohmann::json table = {{"schema_version", 1},
                            {"sweep", plan.file().string()},
                            {"problem", plan.problem()},
                            {"keys", plan.keys()},
                            {"rows", rows}};
    base::WriteFileAtomically(out / "table.json", table.dump(2) + "\n");
    base::WriteFileAtomically(out / "table.csv", csv);
    base::WriteFileAtomically(out / "stats.json", stats.dump(2) + "\n");
    {
      std::ifstream in(plan.file());
      std::stringstream text;
      text << in.rdbuf();
      base::WriteFileAtomically(out / "sweep.toml", text.str());
    }
    if (journal) journal->Finish();
  }
  if (!f.quiet) {
    if (f.out.empty()) {
      std::fputs(csv.c_str(), stdout);
    } else {
      std::printf("sweep of %s: %lld points (%lld failed) in %.2f s, %.2f points/s on %d rank%s\n",
                  plan.problem().c_str(), static_cast<long long>(plan.size()),
                  static_cast<long long>(failed), wall, stats["points_per_second"].get<double>(),
                  ranks, ranks == 1 ? "" : "s");
      std::printf("wrote %s/table.csv, table.json and stats.json\n", f.out.c_str());
    }
  }
  return kOptimal;  // failed points are rows of the table, not a failure of the sweep
}

}  // namespace dpem::cli
