// Files written whole or not at all: under a temporary name beside the destination (the same
// file system, so that the rename is atomic), then renamed onto it. A reader, a killed run or a
// crash never sees half a file, and a failed write leaves the previous file as it was. The result
// files, the MAT-files and the solver's checkpoints are written this way.
#pragma once

#include <filesystem>
#include <string>

namespace dpem::base {

// The temporary name of `destination`: DESTINATION.tmp.PID, unique to the process.
std::filesystem::path TemporaryNameFor(const std::filesystem::path& destination);

// Creates the folder `path` lies in where it is missing; std::runtime_error naming it otherwise.
void CreateParentFolder(const std::filesystem::path& path);

// Renames the complete `temporary` onto `destination`, replacing it; where that fails, removes
// `temporary` and throws std::runtime_error naming `destination` and the reason.
void CommitTemporary(const std::filesystem::path& temporary,
                     const std::filesystem::path& destination);

// `content` as the file `path` (its folder created where missing), through TemporaryNameFor and
// CommitTemporary; std::runtime_error naming the file and the reason.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

}  // namespace dpem::base
