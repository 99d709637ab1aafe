// The exact state of a result folder and of the folder around it, for the robustness corpus: every
// file's name and bytes, and what lies beside the result (no staging folder may be left over).
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace dpem::testing {

// File name -> content of every entry of `dir` (a subfolder shows as "<folder>"); empty when the
// folder is absent.
inline std::map<std::string, std::string> FolderContents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_directory()) {
      files[e.path().filename().string()] = "<folder>";
      continue;
    }
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    files[e.path().filename().string()] = text.str();
  }
  return files;
}

inline std::set<std::string> Names(const std::map<std::string, std::string>& files) {
  std::set<std::string> names;
  for (const auto& [name, content] : files) names.insert(name);
  return names;
}

// An earlier, complete dpem result: what a run that fails must leave exactly as it was.
inline void WriteEarlierResult(const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  std::ofstream(out / "summary.json") << "{\"earlier\": true}\n";
  std::ofstream(out / "trajectory.csv") << "time_s,earlier\n0,1\n";
  std::ofstream(out / "manifest.json")
      << "{\"files\": [\"summary.json\", \"trajectory.csv\"], \"written_by\": \"dpem solve\"}\n";
}

}  // namespace dpem::testing
