#include "run_file.hpp"

#include "commands.hpp"

namespace dpem::cli {

int RunRunFile(const RunFlags& f) {
  const RunFile file = LoadRunFile(f.file, RunFileRegistry());
  const RunValues& v = file.values;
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
