// Reading an input file (cycle, component map, configuration) with its limits checked first: it
// must be a regular file (not a folder, a device such as /dev/zero, or a pipe) and at most
// kMaxInputFileBytes long, so that a wrong path never reads without end or fills the memory.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace dpem::base {

// 16 MiB: a 10 Hz cycle of a whole day in CSV is about 20 MB less; a component map is kilobytes.
inline constexpr int64_t kMaxInputFileBytes = int64_t{16} << 20;

// A file that cannot be read as an input: the message names the path and what is wrong. Each
// layer turns it into its own error (models::DataError, ConfigError).
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The size of a file that passes those checks (for readers that open it themselves, such as the
// MAT-file reader). Throws InputFileError: missing, a folder, not a regular file, or longer than
// the limit.
int64_t CheckInputFile(const std::filesystem::path& path);

// The whole file. Throws InputFileError as CheckInputFile does, or when it cannot be read.
std::string ReadInputFile(const std::filesystem::path& path);

}  // namespace dpem::base
