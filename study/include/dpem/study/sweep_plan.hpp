// The plan of a design sweep: a run file (run_file.hpp) with a [sweep] table whose parameters take
// lists or ranges, over one or more cycles, as a Cartesian product or an explicit table of points.
//
//   [sweep]
//   cycles = ["nedc", "ftp75"]                    # optional: the file's `cycle` otherwise
//   "vehicle.final_drive" = [3.0, 3.5, 4.0]       # a list, or a range:
//   battery.capacity_ah = {from = 4, to = 10, step = 1}
//   # or, instead of the product, explicit points:
//   # points = [{"vehicle.final_drive" = 3.0, "battery.capacity_ah" = 6}, ...]
//
// Every point is the run file with its values set; its index orders the table (the product runs
// the last parameter fastest, the cycles slowest).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace dpem::study {

// One swept parameter: its key ("table.name", or "cycle") and its values as TOML literals.
struct SweepParameter {
  std::string key;
  std::vector<std::string> values;  // TOML value text: 3.5, "nedc", true
};

class SweepPlan {
 public:
  // Reads FILE: RunError naming the file and key for a bad [sweep] (no parameters, an empty
  // list or range, a step of zero or of the wrong sign, a parameter the problem does not have,
  // more than max_points points).
  static SweepPlan Load(const std::filesystem::path& file, int64_t max_points);

  int64_t size() const { return static_cast<int64_t>(points_.size()); }
  const std::vector<std::string>& keys() const { return keys_; }
  // Point i's values, one per key (TOML literals).
  const std::vector<std::string>& values(int64_t i) const { return points_[i]; }
  // Point i as a run file: the file without [sweep], its values set.
  std::string PointToml(int64_t i) const;
  const std::filesystem::path& file() const { return file_; }
  const std::string& problem() const { return problem_; }
  // What identifies the sweep's points (the file's text), so that --resume refuses a journal of
  // another sweep.
  const std::string& fingerprint() const { return fingerprint_; }

 private:
  std::filesystem::path file_;
  std::string problem_;
  std::string base_toml_;  // the file without [sweep]
  std::vector<std::string> keys_;
  std::vector<std::vector<std::string>> points_;
  std::string fingerprint_;
};

// The largest sweep run without --yes.
inline constexpr int64_t kSweepPointsWithoutYes = 1000000;

}  // namespace dpem::study
