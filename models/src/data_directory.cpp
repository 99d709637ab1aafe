#include "dpem/models/data_directory.hpp"

#include <dlfcn.h>

#include <cstdlib>

namespace dpem::models {

namespace {

// How many folders above the binary's own the search looks: PREFIX/lib/python3/dist-packages/dpem
// is four below PREFIX, CHECKOUT/build/release/python/dpem four below the checkout.
constexpr int kLevelsAbove = 4;

// A dpem source checkout: what a build tree inside it (CHECKOUT/build/...) has above it.
bool IsDpemCheckout(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / "CMakePresets.json", ec) &&
         std::filesystem::is_directory(dir / "dp" / "include" / "dpem" / "dp", ec);
}

}  // namespace

namespace detail {

std::filesystem::path FindDataDirectory(const char* env, const std::filesystem::path& binary,
                                        const std::filesystem::path& compiled_in) {
  if (env != nullptr && *env != '\0') return std::filesystem::path(env);
  if (!binary.empty()) {
    std::error_code ec;
    std::filesystem::path dir = binary.parent_path();
    for (int level = 0; level <= kLevelsAbove && !dir.empty(); ++level) {
      const std::filesystem::path installed = dir / "share" / "dpem" / "data";
      if (std::filesystem::is_directory(installed, ec)) return installed;
      if (IsDpemCheckout(dir)) {
        const std::filesystem::path beside = dir.parent_path() / "shared" / "data";
        if (std::filesystem::is_directory(beside, ec)) return beside;
      }
      if (dir == dir.root_path()) break;
      dir = dir.parent_path();
    }
  }
  return compiled_in;
}

std::filesystem::path BinaryOfThisCode() {
  // dladdr names the object (the executable or the Python module) that holds this address; for
  // the executable it may give argv[0] as typed, relative to the start folder.
  static const char anchor = 0;
  Dl_info info{};
  std::error_code ec;
  if (::dladdr(&anchor, &info) != 0 && info.dli_fname != nullptr && *info.dli_fname != '\0') {
    const std::filesystem::path path = std::filesystem::absolute(info.dli_fname, ec);
    if (!ec && std::filesystem::is_regular_file(path, ec)) return path;
  }
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe;
}

}  // namespace detail

std::filesystem::path DataDirectory() {
  // The binary does not move while it runs: looked up once.
  static const std::filesystem::path binary = detail::BinaryOfThisCode();
  return detail::FindDataDirectory(std::getenv("DPEM_DATA_DIR"), binary,
                                   std::filesystem::path(DPEM_DEFAULT_DATA_DIR));
}

std::filesystem::path DataFile(const std::string& relative) { return DataDirectory() / relative; }

}  // namespace dpem::models
