// The subcommands of the dpem command line. Each returns the process exit code.
#pragma once

#include <filesystem>
#include <string>

#include "cli.hpp"
#include "dpem/controllers/registry.hpp"

namespace dpem::cli {

int RunSolve(const SolveFlags& flags);
int RunCompare(const CompareFlags& flags);
int RunSweep(const SweepFlags& flags);
using study::CompareRegistry;
int RunControllers();
int RunCycles();
// With run_file, the whole run file of the problem's defaults (run_file.hpp).
int RunInfo(const std::string& problem, bool run_file = false);

}  // namespace dpem::cli
