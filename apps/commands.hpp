// The subcommands of the dpem command line. Each returns the process exit code.
#pragma once

#include <filesystem>
#include <string>

#include "cli.hpp"

namespace dpem::cli {

int RunSolve(const SolveFlags& flags);
int RunCompare(const CompareFlags& flags);
int RunControllers();
int RunCycles();
int RunInfo(const std::string& problem);

}  // namespace dpem::cli
