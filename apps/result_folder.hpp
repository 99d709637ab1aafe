// A result folder written as one unit: every file of a run goes into a fresh staging folder beside
// `--out`, and Commit puts that folder in place of the previous one in a single rename, so `--out`
// always holds the complete set of files of exactly one run (or of none).
#pragma once

#include <filesystem>
#include <string>

#include "cli.hpp"

namespace dpem::cli {

// Another dpem run holds the advisory lock of the same --out folder (exit code kOutBusy).
class OutFolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The name of the file, written last into every result folder, that lists the files of the run.
inline constexpr const char* kManifestName = "manifest.json";

class ResultFolder {
 public:
  // Takes the advisory lock `.NAME.lock` beside `out` (OutFolderBusy when another run holds it),
  // removes what killed runs left beside it (`.NAME.tmp.*`, `.NAME.old.*`), checks that `out` is
  // absent or a folder without subfolders that no dpem run wrote (UsageError otherwise), and
  // creates the staging folder `.NAME.tmp.PID`.
  ResultFolder(const std::filesystem::path& out, std::string command);
  // Removes the staging folder unless committed; the previous result stays as it was.
  ~ResultFolder();
  ResultFolder(const ResultFolder&) = delete;
  ResultFolder& operator=(const ResultFolder&) = delete;

  // Writes one file of the run into the staging folder (UsageError naming it on failure).
  void Write(const std::string& name, const std::string& content);
  // The staging folder, for writers that take a folder (the plot script, the SDP's files).
  const std::filesystem::path& staging() const { return staging_; }
  // The folder the result ends up in.
  const std::filesystem::path& out() const { return out_; }
  // Writes the manifest (the files of this run), links the files of `out` that no dpem run wrote
  // into the staging folder (they are kept; the files an earlier run listed in its manifest are
  // not), swaps the staging folder into place of `out` atomically (renameat2 RENAME_EXCHANGE; a
  // plain rename when `out` is absent), and removes the previous folder.
  void Commit();

 private:
  std::filesystem::path out_;
  std::filesystem::path staging_;
  std::string command_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

}  // namespace dpem::cli
