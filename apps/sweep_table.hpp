// A sweep's results on disk: the journal that makes it resumable, and the final table.
//
// OUT/journal.jsonl holds a header line (the sweep's fingerprint and size) and one line per
// finished point, each flushed as it completes (and synced to disk at least once a second), so
// that a sweep killed at any moment keeps every point it finished; a torn last line is dropped on
// --resume. At the end the table
// (OUT/table.csv and OUT/table.json, rows in point order) is written atomically and the journal
// removed.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep_schedule.hpp"

namespace dpem::cli {

class SweepJournal {
 public:
  // Starts a new journal in `out` (UsageError when `out` already holds one: --resume continues
  // it), or with `resume` reads the one there (UsageError when there is none, or it is another
  // sweep's) and keeps its rows.
  SweepJournal(const std::filesystem::path& out, const SweepPlan& plan, bool resume);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  // The rows read back on --resume, by point (null where the point is still to do).
  const std::vector<nlohmann::json>& rows() const { return rows_; }
  int64_t resumed() const { return resumed_; }
  // Appends a finished point's row and flushes it to disk.
  void Append(const nlohmann::json& row);
  // Removes the journal (the table is written).
  void Finish();

 private:
  std::filesystem::path file_;
  std::FILE* stream_ = nullptr;
  std::chrono::steady_clock::time_point synced_{};
  std::vector<nlohmann::json> rows_;
  int64_t resumed_ = 0;
};

// The rows (one per point, in order) as CSV: point, the swept keys, status, the fuel columns, the
// final state by name ("final.soc"), cost, seconds and message.
std::string SweepTableCsv(const SweepPlan& plan, const std::vector<nlohmann::json>& rows);

}  // namespace dpem::cli
