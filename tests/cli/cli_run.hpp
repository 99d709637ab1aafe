// Running the built dpem binary from a test: its exit code and everything it printed.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace dpem::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

// Runs `LAUNCHER dpem ARGS` (DPEM_BINARY; the launcher such as "mpirun -n 2 ", or "") with
// OpenMP threads that sleep rather than spin when idle, since tests share the machine.
inline CliRun DpemUnder(const std::string& launcher, const std::string& args) {
  const std::string command =
      "OMP_WAIT_POLICY=passive " + launcher + std::string(DPEM_BINARY) + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) r.out += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CliRun Dpem(const std::string& args) { return DpemUnder("", args); }

}  // namespace dpem::testing
