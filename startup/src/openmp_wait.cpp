#include "dpem/startup/openmp_wait.hpp"

#include <unistd.h>

#include <cstdlib>

namespace dpem::startup {

void PreferShortOpenMpSpinning(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  ::setenv("GOMP_SPINCOUNT", "1000", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure
}

}  // namespace dpem::startup
