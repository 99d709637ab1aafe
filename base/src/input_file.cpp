#include "dpem/base/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace dpem::base {

int64_t CheckInputFile(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const std::string name = path.string();
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st))
    throw InputFileError(name + ": cannot open the file (missing or unreadable)");
  if (fs::is_directory(st)) throw InputFileError(name + ": is a folder, expected a file");
  if (!fs::is_regular_file(st)) {
    throw InputFileError(name +
                         ": is not a regular file (a device, a pipe or a socket), expected a file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputFileError(name + ": cannot read the file size: " + ec.message());
  if (size > static_cast<std::uintmax_t>(kMaxInputFileBytes)) {
    throw InputFileError(name + ": the file has " + std::to_string(size) +
                         " bytes, more than the " + std::to_string(kMaxInputFileBytes) +
                         " bytes (16 MiB) an input file may have");
  }
  return static_cast<int64_t>(size);
}

std::string ReadInputFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  const auto size = static_cast<std::size_t>(CheckInputFile(path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputFileError(name + ": cannot open the file: " + std::strerror(errno));
  std::string text;
  text.resize(size);
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) {
    throw InputFileError(name + ": reading the file failed (it changed while being read?)");
  }
  return text;
}

}  // namespace dpem::base
