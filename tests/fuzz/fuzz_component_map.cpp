// libFuzzer harness: the component map loader (LoadMapEngine: a fuel map in long format and a
// full-load curve). The input holds both files, split at the first line "---"; they are written
// to a private folder since the loader reads paths. A DataError is the expected answer to bad
// bytes; any other exception, a crash or a sanitizer report is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "dpem/models/data_error.hpp"
#include "dpem/models/engine_map.hpp"

namespace {

std::filesystem::path Folder() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("dpem_fuzz_map_" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t split = text.find("\n---\n");
  const std::string fuel = text.substr(0, split);
  const std::string torque = split == std::string::npos ? "" : text.substr(split + 5);
  const std::filesystem::path fuel_csv = Folder() / "fuel.csv",
                              torque_csv = Folder() / "torque.csv";
  std::ofstream(fuel_csv, std::ios::binary | std::ios::trunc) << fuel;
  std::ofstream(torque_csv, std::ios::binary | std::ios::trunc) << torque;
  try {
    const dpem::models::MapEngine engine =
        dpem::models::LoadMapEngine(fuel_csv, torque_csv, dpem::models::EngineProperties{}, -10.0);
    (void)engine;
  } catch (const dpem::models::DataError&) {
  }
  return 0;
}
