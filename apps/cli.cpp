#include "cli.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "dpem/models/cycle_registry.hpp"
#include "dpem/models/data_error.hpp"
#include "run_file.hpp"

namespace dpem::cli {

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::unique_ptr<problems::PowertrainProblem> LoadProblem(const SolveFlags& flags) {
  if (!flags.run_file.empty()) return LoadRunFile(flags.run_file, RunFileRegistry()).problem;
  try {
    std::unique_ptr<problems::PowertrainProblem> p = problems::MakeProblem(flags.problem);
    if (!flags.config.empty()) p->LoadConfig(flags.config);
    return p;
  } catch (const base::ConfigError& e) {
    throw UsageError(e.what());
  } catch (const models::DataError& e) {
    throw UsageError(e.what());
  }
}

dp::Options MakeOptions(const problems::PowertrainProblem& problem, const SolveFlags& flags) {
  dp::Options o = problem.DefaultOptions();
  // A run file's [solver] over the problem's defaults; the flags over both.
  if (!flags.run_file.empty()) {
    o = LoadRunFile(flags.run_file, RunFileRegistry()).values.solver.ApplyTo(o);
  }
  // "" keeps the problem's default; CLI11 has checked the spellings.
  if (auto v = dp::FromString<dp::Interpolation>(flags.interpolation)) o.interpolation = *v;
  if (auto v = dp::FromString<dp::ForwardMode>(flags.forward)) o.forward = *v;
  if (auto v = dp::FromString<dp::Boundary>(flags.boundary)) o.boundary = *v;
  if (flags.exact_final_stages >= 0) o.exact_final_stages = flags.exact_final_stages;
  o.num_threads = flags.threads;
  return o;
}

Progress::Progress(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO)), start_(Now()) {}

void Progress::Finish() {
  if (shown_) std::fprintf(stderr, "\r%60s\r", "");
  shown_ = false;
  enabled_ = false;
}

void Progress::Update(int done, int total) {
  if (!enabled_ || total <= 0) return;
  const double elapsed = Now() - start_;
  if (elapsed < 1.0 && !shown_) return;  // short runs show nothing
  shown_ = true;
  const int width = 40;
  const int filled = static_cast<int>(static_cast<double>(width) * done / total);
  std::fprintf(stderr, "\r[%.*s%*s] %3d%% %5.1f s", filled,
               "========================================", width - filled, "", 100 * done / total,
               elapsed);
  std::fflush(stderr);
}

}  // namespace dpem::cli
