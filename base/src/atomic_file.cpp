#include "dpem/base/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace dpem::base {

std::filesystem::path TemporaryNameFor(const std::filesystem::path& destination) {
  return destination.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
}

void CreateParentFolder(const std::filesystem::path& path) {
  if (!path.has_parent_path()) return;
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) {
    throw std::runtime_error(path.parent_path().string() +
                             ": cannot create the folder: " + ec.message());
  }
}

void CommitTemporary(const std::filesystem::path& temporary,
                     const std::filesystem::path& destination) {
  std::error_code ec;
  std::filesystem::rename(temporary, destination, ec);
  if (ec) {
    std::error_code ignored;  // the rename's error is the one to report
    std::filesystem::remove(temporary, ignored);
    throw std::runtime_error(destination.string() + ": cannot replace the file: " + ec.message());
  }
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& content) {
  CreateParentFolder(path);
  const std::filesystem::path temp = TemporaryNameFor(path);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(temp.string() + ": cannot write: " + std::strerror(errno));
    out << content;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      throw std::runtime_error(temp.string() + ": writing failed: " + std::strerror(errno));
    }
  }
  CommitTemporary(temp, path);
}

}  // namespace dpem::base
