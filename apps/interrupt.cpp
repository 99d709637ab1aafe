#include "interrupt.hpp"

#include <csignal>
#include <cstring>

namespace dpem::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void RecordSignal(int signal) { g_signal = signal; }

std::string SignalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace

Interrupted::Interrupted(int signal, const std::string& during)
    : study::RunStopped("interrupted by " + SignalName(signal) + " during " + during),
      signal_(signal) {}

void InstallInterruptHandlers() {
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = RecordSignal;
  sigemptyset(&action.sa_mask);
  // One-shot: a second Ctrl-C ends a run that does not reach a stage boundary soon.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

int PendingSignal() { return g_signal; }

void ThrowIfInterrupted(const std::string& during) {
  if (g_signal != 0) throw Interrupted(g_signal, during);
}

void CheckSweep(int done, int total) {
  if (g_signal == 0) return;
  ThrowIfInterrupted("the backward sweep, after " + std::to_string(done) + " of " +
                     std::to_string(total) + " stages");
}

}  // namespace dpem::cli
