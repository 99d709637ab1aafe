#include "dpem/problems/output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dpem::problems {

void WriteFileAtomically(const std::filesystem::path& path, const std::string& content) {
  std::error_code ec;
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) throw std::runtime_error(path.parent_path().string() + ": cannot create the folder: " + ec.message());
  }
  const std::filesystem::path temp =
      path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(temp.string() + ": cannot write: " + std::strerror(errno));
    out << content;
    out.flush();
    if (!out) {
      std::filesystem::remove(temp, ec);
      throw std::runtime_error(temp.string() + ": writing failed: " + std::strerror(errno));
    }
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;  // the rename's error is the one to report
    std::filesystem::remove(temp, ignored);
    throw std::runtime_error(path.string() + ": cannot replace the file: " + ec.message());
  }
}

namespace {

void Cell(std::ostringstream& out, double v) {
  out << ',';
  if (std::isfinite(v)) out << v;
}

}  // namespace

std::string TrajectoryCsv(const models::Cycle& cycle, const dp::Trajectory& t) {
  std::ostringstream out;
  out.precision(12);
  out << "time_s,cycle_speed_mps";
  for (const auto& n : t.state_names) out << ',' << n;
  for (const auto& n : t.input_names) out << ',' << n;
  for (const auto& n : t.signal_names) out << ',' << n;
  out << ",stage_cost\n";
  const models::Array speed = cycle.StageSpeed();
  const int n = t.num_stages();
  for (int k = 0; k <= n; ++k) {
    out << t.time(k);
    Cell(out, k < n && k < speed.size() ? speed(k) : NAN);
    for (Eigen::Index i = 0; i < t.states.cols(); ++i) Cell(out, t.states(k, i));
    for (Eigen::Index j = 0; j < t.inputs.cols(); ++j) Cell(out, k < n ? t.inputs(k, j) : NAN);
    for (Eigen::Index s = 0; s < t.signals.cols(); ++s) Cell(out, k < n ? t.signals(k, s) : NAN);
    Cell(out, k < n ? t.stage_cost(k) : NAN);
    out << '\n';
  }
  return out.str();
}

}  // namespace dpem::problems
