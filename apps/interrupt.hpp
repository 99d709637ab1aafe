// SIGINT and SIGTERM: the first one asks the run to stop at the next stage boundary (the handler
// only records it); the run then throws Interrupted, every temporary file goes with the unwinding,
// and the previous results stay. A second signal of the same kind ends the process at once.
#pragma once

#include <stdexcept>
#include <string>

#include "dpem/study/run_error.hpp"

namespace dpem::cli {

// A run stopped by a signal; exit code 128 + signal (130 for SIGINT, 143 for SIGTERM).
class Interrupted : public study::RunStopped {
 public:
  Interrupted(int signal, const std::string& during);
  int signal() const { return signal_; }
  int exit_code() const { return 128 + signal_; }

 private:
  int signal_;
};

// Installs the handlers of SIGINT and SIGTERM (one-shot), and ignores SIGXFSZ so that a file
// size limit makes a write fail with an error instead of killing the process.
void InstallInterruptHandlers();

// The signal received so far, or 0.
int PendingSignal();

// Throws Interrupted saying what was running (`during`) when a signal has arrived.
void ThrowIfInterrupted(const std::string& during);

// A dp::Options::progress function that stops a backward sweep at the next stage boundary.
void CheckSweep(int done, int total);

}  // namespace dpem::cli
