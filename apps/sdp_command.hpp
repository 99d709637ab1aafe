// `dpem sdp PROBLEM --train-cycles A,B [--cycle C] --out DIR`: stochastic DP (issue 8). Trains the
// SDP policy on the cycles, writes the policy over its grid and its statistics, and with --cycle
// runs the policy as a causal controller on that cycle; the folder's run.toml reproduces the run
// (`dpem run`). The pipeline is the study layer's (dpem/study/sdp_run.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "dpem/study/sdp_request.hpp"

namespace dpem::cli {

struct SdpFlags {
  std::string problem;
  std::string config;
  // A run file (run_file.hpp) that holds the problem's parameters; `dpem run` sets it.
  std::string run_file;
  study::SdpRequest request;  // its defaults are the flags'
  std::string out;
  bool quiet = false;
};

void AddSdpFlags(CLI::App* cmd, SdpFlags& flags);
int RunSdp(const SdpFlags& flags);

}  // namespace dpem::cli
