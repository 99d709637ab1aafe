// A dpem run in the background, for the tests that signal, kill or race it: started with its
// output in a log file, and waited for with its exit code (128 + the signal when one ended it).
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace dpem::testing {

class BackgroundRun {
 public:
  // Runs `sh -c 'exec dpem ARGS > log 2>&1'`.
  BackgroundRun(const std::string& args, std::filesystem::path log) : log_(std::move(log)) {
    const std::string command = "OMP_WAIT_POLICY=passive exec " + std::string(DPEM_BINARY) + " " +
                                args + " >" + log_.string() + " 2>&1";
    std::vector<char*> argv = {const_cast<char*>("sh"), const_cast<char*>("-c"),
                               const_cast<char*>(command.c_str()), nullptr};
    if (posix_spawn(&pid_, "/bin/sh", nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~BackgroundRun() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      Wait();
    }
  }
  pid_t pid() const { return pid_; }
  void Signal(int signal) const { ::kill(pid_, signal); }
  // The exit code, or 128 + the signal that ended the process.
  int Wait() {
    if (!done_) {
      ::waitpid(pid_, &status_, 0);
      done_ = true;
    }
    if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }
  bool Running() {
    if (done_) return false;
    if (::waitpid(pid_, &status_, WNOHANG) == 0) return true;
    done_ = true;
    return false;
  }
  std::string Output() const {
    std::ifstream in(log_);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::filesystem::path log_;
  pid_t pid_ = -1;
  int status_ = 0;
  bool done_ = false;
};

// Polls until `ready` holds (true) or the run ended (false); no time limit is asserted.
inline bool WaitUntil(BackgroundRun& run, const std::function<bool()>& ready) {
  while (run.Running()) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return ready();
}

}  // namespace dpem::testing
