// Reading an input file (cycle, component map) with base::ReadInputFile's limits (a regular file
// of at most base::kMaxInputFileBytes), failing with the models' own DataError, which the callers
// of every reader catch.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace dpem::models {

// The size of a file that passes those checks (for readers that open it themselves, such as the
// MAT-file reader). Throws DataError naming the path and what is wrong.
int64_t CheckInputFile(const std::filesystem::path& path);

// The whole file. Throws DataError naming the path and what is wrong: missing, a folder, not a
// regular file, longer than the limit, or unreadable.
std::string ReadInputFile(const std::filesystem::path& path);

}  // namespace dpem::models
