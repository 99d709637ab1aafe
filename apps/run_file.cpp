#include "run_file.hpp"

#include "commands.hpp"
#include "sdp_command.hpp"

namespace dpem::cli {

namespace {

// An sdp run file with the flags over it: its grids, its cycle (given: the policy runs on it) and
// its threads; it has no DP solver options to override.
int RunSdpFile(const RunFlags& f, const RunFile& file) {
  const RunValues& v = file.values;
  for (const auto& [flag, value] : {std::pair{"--boundary", &f.boundary},
                                    {"--interpolation", &f.interpolation},
                                    {"--forward", &f.forward}}) {
    if (!value->empty()) throw UsageError(std::string(flag) + ": an sdp run has no DP solver");
  }
  SdpFlags s;
  s.run_file = f.file;
  s.problem = v.problem;
  s.request = study::SdpRequestOf(file);
  if (!f.cycle.empty()) s.request.cycle = f.cycle;
  if (f.state_points >= 0) s.request.grids.state_points = f.state_points;
  if (f.input_points >= 0) s.request.grids.input_points = f.input_points;
  if (f.threads >= 0) s.request.threads = f.threads;
  s.out = f.out;
  s.quiet = f.quiet;
  return RunSdp(s);
}

}  // namespace

int RunRunFile(const RunFlags& f) {
  const RunFile file = LoadRunFile(f.file, RunFileRegistry());
  const RunValues& v = file.values;
  if (v.command == "sdp") return RunSdpFile(f, file);
  CompareFlags c;
  SolveFlags& s = c.solve;
  s.run_file = f.file;
  s.problem = v.problem;
  s.cycle = f.cycle;
  s.state_points = f.state_points >= 0 ? f.state_points : v.state_points;
  s.input_points = f.input_points >= 0 ? f.input_points : v.input_points;
  s.boundary = f.boundary;
  s.interpolation = f.interpolation;
  s.forward = f.forward;
  s.threads = f.threads >= 0 ? f.threads : v.solver.threads;
  s.out = f.out;
  s.quiet = f.quiet;
  if (v.command == "solve") return RunSolve(s);
  c.controllers = f.controllers.empty() ? v.controllers : f.controllers;
  c.soc_correction = v.soc_correction;
  c.train_cycles = v.train_cycles;
  c.no_plots = f.no_plots;
  return RunCompare(c);
}

}  // namespace dpem::cli
