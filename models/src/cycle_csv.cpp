#include "dpem/models/cycle_csv.hpp"

#include <cmath>
#include <numbers>

#include "dpem/models/csv_table.hpp"
#include "dpem/models/data_error.hpp"

namespace dpem::models {

namespace {

struct SpeedColumn {
  const char* name;
  double to_mps;
};

constexpr SpeedColumn kSpeedColumns[] = {
    {"speed_mps", 1.0}, {"speed_kmh", kKmhToMps}, {"speed_mph", kMphToMps}};

std::string At(const CsvTable& table, int row, const std::string& column) {
  return table.Where(row) + "column '" + column + "': ";
}

}  // namespace

Cycle CycleFromTable(const CsvTable& table, const std::string& name) {
  const std::string time_column = table.FirstOf({"time", "time_s"});
  if (time_column.empty()) {
    throw DataError(table.source() + ": missing column 'time' (or 'time_s'), the time in s");
  }
  const SpeedColumn* speed = nullptr;
  for (const SpeedColumn& c : kSpeedColumns) {
    if (!table.has(c.name)) continue;
    if (speed != nullptr) {
      throw DataError(table.source() + ": columns '" + speed->name + "' and '" + c.name +
                      "' both give the speed; keep one");
    }
    speed = &c;
  }
  if (speed == nullptr) {
    throw DataError(table.source() +
                    ": missing speed column: one of 'speed_mps', 'speed_kmh', 'speed_mph'");
  }
  const bool has_grade = table.has("grade");
  const bool has_gear = table.has("gear");
  const int n = table.num_rows();
  if (n < 2) {
    throw DataError(table.source() + ": a cycle needs at least two samples, the file has " +
                    std::to_string(n));
  }
  Array time(n), v(n), grade(has_grade ? n : 0);
  GearArray gear(has_gear ? n : 0);
  for (int r = 0; r < n; ++r) {
    time(r) = table.Number(r, time_column);  // throws for text or a non-finite number
    if (r > 0 && !(time(r) - time(0) <= kMaxCycleDuration)) {
      throw DataError(At(table, r, time_column) + "time " + table.cell(r, table.Find(time_column)) +
                      " s is more than " + std::to_string(static_cast<int64_t>(kMaxCycleDuration)) +
                      " s after the first row's: a cycle may last at most that long");
    }
    if (r > 0 && !(time(r) > time(r - 1))) {
      throw DataError(At(table, r, time_column) + "time " + table.cell(r, table.Find(time_column)) +
                      " s is not after the previous row's " +
                      table.cell(r - 1, table.Find(time_column)) +
                      " s (time must increase strictly)");
    }
    const std::string speed_name = speed->name;
    const int speed_index = table.Find(speed_name);
    const std::string& speed_text = table.cell(r, speed_index);
    const double s = table.Number(r, speed_name);  // also rejects nan and inf
    if (s < 0.0) {
      throw DataError(At(table, r, speed_name) + "speed must be >= 0, got " + speed_text);
    }
    v(r) = s * speed->to_mps;
    if (has_grade) {
      const double a = table.Number(r, "grade");
      if (!(std::abs(a) < std::numbers::pi / 2)) {
        throw DataError(At(table, r, "grade") +
                        "grade is an angle in rad within (-pi/2, pi/2), got " +
                        table.cell(r, table.Find("grade")));
      }
      grade(r) = a;
    }
    if (has_gear) {
      const double g = table.Number(r, "gear");
      if (g < 0.0 || g != std::floor(g) || g > 1000.0) {
        throw DataError(At(table, r, "gear") + "gear must be a whole number >= 0, got " +
                        table.cell(r, table.Find("gear")));
      }
      gear(r) = static_cast<int>(g);
    }
  }
  return Cycle(name, std::move(time), std::move(v), std::move(grade), std::move(gear));
}

Cycle LoadCycleCsv(const std::filesystem::path& path) {
  const CsvTable table = CsvTable::Read(path);
  return CycleFromTable(table, path.stem().string());
}

}  // namespace dpem::models
