// What a run description can get wrong, and a run stopped from outside.
#pragma once

#include <stdexcept>

namespace dpem::study {

// Bad input in a run description or a file it names (a key, a value, a cycle, a map): the
// message names the file, line and key. The command line exits with code 2 on it, Python raises
// ValueError.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run stopped by its caller (a signal): never a point's own failure, so a sweep passes it on.
class RunStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dpem::study
