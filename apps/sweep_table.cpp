#include "sweep_table.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "cli.hpp"
#include "dpem/base/atomic_file.hpp"
#include "dpem/problems/output.hpp"

namespace dpem::cli {

namespace {

// FNV-1a: stable across builds and machines, unlike std::hash.
std::string Fingerprint(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

nlohmann::json Header(const SweepPlan& plan) {
  return {{"sweep", plan.file().filename().string()},
          {"fingerprint", Fingerprint(plan.fingerprint())},
          {"points", plan.size()}};
}

std::string Cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) {
    // The shortest text that reads back as the same double.
    const double d = v.get<double>();
    char buffer[32];
    for (int digits = 15; digits <= 17; ++digits) {
      std::snprintf(buffer, sizeof buffer, "%.*g", digits, d);
      if (std::strtod(buffer, nullptr) == d) break;
    }
    return buffer;
  }
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string quoted = "\"";
    for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  }
  return v.dump();
}

// The keys of every row's `field` object, in order of first appearance.
std::vector<std::string> NamesInOrder(const std::vector<nlohmann::json>& rows, const char* field) {
  std::vector<std::string> names;
  for (const nlohmann::json& row : rows) {
    if (!row.contains(field)) continue;
    for (const auto& [name, value] : row[field].items()) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

}  // namespace

SweepJournal::SweepJournal(const std::filesystem::path& out, const SweepPlan& plan, bool resume)
    : file_(out / "journal.jsonl"), rows_(static_cast<std::size_t>(plan.size())) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(file_, ec);
  if (exists && !resume) {
    throw UsageError(file_.string() +
                     " holds an unfinished sweep: --resume continues it (or "
                     "choose another --out)");
  }
  if (!exists && resume) throw UsageError("--resume: " + file_.string() + " does not exist");
  std::string kept;
  if (resume) {
    std::ifstream in(file_);
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded()) continue;  // a line torn by the kill
      if (header) {
        if (j != Header(plan)) {
          throw UsageError("--resume: " + file_.string() + " is the journal of another sweep (" +
                           line + "), not of " + plan.file().string() + " as it is now");
        }
        header = false;
      } else if (j.contains("point") && j["point"].is_number_integer()) {
        const auto i = j["point"].get<int64_t>();
        if (i < 0 || i >= plan.size()) continue;
        if (rows_[i].is_null()) ++resumed_;
        rows_[i] = j;
      } else {
        continue;
      }
      kept += line + "\n";
    }
    if (header) throw UsageError("--resume: " + file_.string() + " has no header line");
  } else {
    std::filesystem::create_directories(out, ec);
    kept = Header(plan).dump() + "\n";
  }
  // The journal as kept (without a torn line), then appended to.
  base::WriteFileAtomically(file_, kept);
  stream_ = std::fopen(file_.c_str(), "a");
  if (stream_ == nullptr) throw UsageError("cannot append to " + file_.string());
}

SweepJournal::~SweepJournal() {
  if (stream_ != nullptr) std::fclose(stream_);
}

void SweepJournal::Append(const nlohmann::json& row) {
  const std::string line = row.dump() + "\n";
  // Flushed at once: a killed process loses nothing. Synced at most once a second: an fsync per
  // point of a few milliseconds would halve the throughput, and a machine that fails loses at
  // most a second of points.
  if (std::fputs(line.c_str(), stream_) < 0 || std::fflush(stream_) != 0) {
    throw UsageError("cannot append to " + file_.string());
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - synced_ >= std::chrono::seconds(1)) {
    if (::fsync(::fileno(stream_)) != 0) throw UsageError("cannot sync " + file_.string());
    synced_ = now;
  }
}

void SweepJournal::Finish() {
  if (stream_ != nullptr) ::fsync(::fileno(stream_));
  if (stream_ != nullptr) std::fclose(stream_);
  stream_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(file_, ec);
}

std::string SweepTableCsv(const SweepPlan& plan, const std::vector<nlohmann::json>& rows) {
  const std::vector<std::string> states = NamesInOrder(rows, "final_state");
  const std::vector<std::string> controllers = NamesInOrder(rows, "controllers");
  const char* const fuel[] = {"fuel_kg", "fuel_l_per_100km", "soc_corrected_fuel_kg",
                              "soc_corrected_fuel_l_per_100km"};
  std::ostringstream s;
  s << "point";
  for (const std::string& k : plan.keys()) s << "," << k;
  s << ",status";
  for (const char* f : fuel) s << "," << f;
  for (const std::string& n : states) s << ",final." << n;
  s << ",cost";
  for (const std::string& c : controllers) {
    s << "," << c << ".status," << c << ".soc_corrected_fuel_l_per_100km," << c
      << ".gap_to_dp_percent";
  }
  s << "," << kSweepTimingKey << ",message\n";
  for (const nlohmann::json& row : rows) {
    s << row.value("point", int64_t{-1});
    for (const std::string& k : plan.keys()) s << "," << Cell(row.value(k, nlohmann::json()));
    s << "," << Cell(row.value("status", nlohmann::json()));
    for (const char* f : fuel) s << "," << Cell(row.value(f, nlohmann::json()));
    const nlohmann::json final_state = row.value("final_state", nlohmann::json::object());
    for (const std::string& n : states) s << "," << Cell(final_state.value(n, nlohmann::json()));
    s << "," << Cell(row.value("cost", nlohmann::json()));
    const nlohmann::json compared = row.value("controllers", nlohmann::json::object());
    for (const std::string& c : controllers) {
      const nlohmann::json one = compared.value(c, nlohmann::json::object());
      for (const char* key : {"status", "soc_corrected_fuel_l_per_100km", "gap_to_dp_percent"}) {
        s << "," << Cell(one.value(key, nlohmann::json()));
      }
    }
    s << "," << Cell(row.value(kSweepTimingKey, nlohmann::json()));
    s << "," << Cell(row.value("message", nlohmann::json())) << "\n";
  }
  return s.str();
}

}  // namespace dpem::cli
