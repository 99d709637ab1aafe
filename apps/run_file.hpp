// `dpem run FILE`: the run file (dpem/study/run_file.hpp) run with the flags that override it.
#pragma once

#include <string>

#include "dpem/study/run_file.hpp"

namespace dpem::cli {

// The run description's names where the command line uses them.
using study::LoadRunFile;
using study::ResolvedRunToml;
using study::RunFile;
using study::RunFileRegistry;
using study::RunParameters;
using study::RunValues;
using study::SolverValues;

// `dpem run FILE` with the flags that override the file's values (empty or negative: not given).
struct RunFlags {
  std::string file;
  std::string out, cycle, boundary, interpolation, forward, controllers;
  int threads = -1, state_points = -1, input_points = -1;
  bool quiet = false, no_plots = false;
};
int RunRunFile(const RunFlags& flags);

}  // namespace dpem::cli
