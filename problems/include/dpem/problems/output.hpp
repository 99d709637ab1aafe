// The trajectory of a run as a CSV file's text (written, like every result file, with
// base::WriteFileAtomically).
#pragma once

#include <string>

#include "dpem/base/atomic_file.hpp"
#include "dpem/dp/trajectory.hpp"
#include "dpem/models/cycle.hpp"

namespace dpem::problems {

// One row per stage: the columns of trajectory_table.hpp (time, cycle speed, states, inputs,
// signals, stage cost, each name once); a last row holds the final state. 12 significant digits.
std::string TrajectoryCsv(const models::Cycle& cycle, const dp::Trajectory& trajectory);

}  // namespace dpem::problems
