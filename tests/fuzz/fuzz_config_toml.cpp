// libFuzzer harness: the TOML config loader (toml++ through ParameterSet::LoadString) on the
// parallel HEV's parameters, then their range check. A ConfigError is the expected answer to bad
// bytes; any other exception, a crash or a sanitizer report is a bug (in toml++: see the README).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dpem/base/parameter_set.hpp"
#include "dpem/models/data_error.hpp"
#include "dpem/problems/parallel_hev.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dpem::problems::ParallelHevProblem problem;
  try {
    dpem::base::ParameterSet parameters = problem.Parameters();
    parameters.LoadString(text, "fuzz.toml");
    parameters.Validate();
  } catch (const dpem::base::ConfigError&) {
  } catch (const dpem::models::DataError&) {
  }
  return 0;
}
