#include "dpem/problems/output.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "dpem/problems/trajectory_table.hpp"

namespace dpem::problems {

std::string TrajectoryCsv(const models::Cycle& cycle, const dp::Trajectory& t) {
  const TrajectoryTable table = MakeTrajectoryTable(cycle, t);
  std::ostringstream out;
  out.precision(12);
  for (std::size_t c = 0; c < table.names.size(); ++c) out << (c ? "," : "") << table.names[c];
  out << '\n';
  const std::size_t rows = table.columns.front().size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      if (c > 0) out << ',';
      if (std::isfinite(table.columns[c][r])) out << table.columns[c][r];  // empty: no value
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace dpem::problems
