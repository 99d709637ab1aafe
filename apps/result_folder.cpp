#include "result_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

namespace dpem::cli {

namespace fs = std::filesystem;

namespace {

std::string Errno() { return std::strerror(errno); }

// The folder as an absolute path without a trailing slash, so that its name and parent are known.
fs::path Normalized(const fs::path& out) {
  fs::path p = fs::absolute(out).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}

// Beside `out`: ".NAME.SUFFIX".
fs::path Beside(const fs::path& out, const std::string& suffix) {
  return out.parent_path() / ("." + out.filename().string() + suffix);
}

// The files a dpem run listed in the folder's manifest (empty when there is none or it is bad).
std::set<std::string> ManifestFiles(const fs::path& dir) {
  std::set<std::string> files;
  std::ifstream in(dir / kManifestName);
  if (!in) return files;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("files") || !j["files"].is_array()) return files;
  for (const auto& f : j["files"]) {
    if (f.is_string()) files.insert(f.get<std::string>());
  }
  return files;
}

// The entries of `dir` that no dpem run wrote: not listed in its manifest (all, when it has none).
std::vector<fs::directory_entry> ForeignEntries(const fs::path& dir) {
  const std::set<std::string> listed = ManifestFiles(dir);
  std::vector<fs::directory_entry> foreign;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == kManifestName || listed.count(name) != 0) continue;
    foreign.push_back(e);
  }
  if (ec) throw UsageError("--out " + dir.string() + ": cannot list the folder: " + ec.message());
  return foreign;
}

// The names of the foreign entries that are folders (symbolic links are not followed).
std::vector<std::string> ForeignFolders(const fs::path& dir) {
  std::vector<std::string> folders;
  for (const fs::directory_entry& e : ForeignEntries(dir)) {
    std::error_code ec;
    if (e.is_directory(ec) && !e.is_symlink(ec)) folders.push_back(e.path().filename().string());
  }
  std::sort(folders.begin(), folders.end());
  return folders;
}

// Puts the files of `out` that no dpem run wrote into the staging folder as hard links (a copy
// across file systems), so that the swap keeps them; a name this run wrote wins.
void CarryOver(const fs::path& out, const fs::path& staging) {
  for (const fs::directory_entry& e : ForeignEntries(out)) {
    const fs::path target = staging / e.path().filename();
    std::error_code ec;
    if (fs::exists(fs::symlink_status(target, ec))) continue;
    if (::linkat(AT_FDCWD, e.path().c_str(), AT_FDCWD, target.c_str(), 0) == 0) continue;
    if (errno == EXDEV || errno == EPERM || errno == EMLINK) {
      fs::copy(e.path(), target, fs::copy_options::copy_symlinks, ec);
      if (!ec) continue;
    }
    throw UsageError("--out " + out.string() + ": cannot keep its file " +
                     e.path().filename().string() + ": " + (ec ? ec.message() : Errno()) +
                     "; the previous result is kept");
  }
}

void WriteAll(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(n < 0 ? Errno() : "nothing written");
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

// Flushes a folder's entries (its new files' names) to the disk.
void SyncFolder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string TakeLock(const fs::path& out, int* fd_out) {
  const fs::path lock = Beside(out, ".lock");
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw UsageError("--out " + out.string() + ": cannot create the lock file " + lock.string() +
                     ": " + Errno());
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char pid[32] = {};
    const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
    ::close(fd);
    if (error != EWOULDBLOCK) {
      throw UsageError("--out " + out.string() + ": cannot lock " + lock.string() + ": " +
                       std::strerror(error));
    }
    std::string holder = n > 0 ? std::string(pid, static_cast<std::size_t>(n)) : "";
    holder.erase(std::remove(holder.begin(), holder.end(), '\n'), holder.end());
    throw OutFolderBusy("--out " + out.string() + ": another dpem run" +
                        (holder.empty() ? "" : " (pid " + holder + ")") +
                        " is writing this folder; wait for it to finish or choose another --out");
  }
  const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)::pwrite(fd, pid.data(), pid.size(), 0);
  *fd_out = fd;
  return lock.string();
}

// Staging and old folders of runs that were killed: only the lock holder makes them, and it is
// this process now.
void RemoveLeftovers(const fs::path& out) {
  const std::string tmp = "." + out.filename().string() + ".tmp.";
  const std::string old = "." + out.filename().string() + ".old.";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(out.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(tmp, 0) == 0 || name.rfind(old, 0) == 0) stale.push_back(e.path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

}  // namespace

ResultFolder::ResultFolder(const fs::path& out, std::string command)
    : out_(Normalized(out)), command_(std::move(command)) {
  const std::string shown = out.string();
  if (out_.filename().empty() || out_ == out_.root_path()) {
    throw UsageError("--out " + shown + ": name a folder below the root");
  }
  std::error_code ec;
  fs::create_directories(out_.parent_path(), ec);
  if (ec) {
    throw UsageError("--out " + shown + ": cannot create the folder " +
                     out_.parent_path().string() + ": " + ec.message());
  }
  TakeLock(out_, &lock_fd_);
  try {
    const fs::file_status st = fs::symlink_status(out_, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(st)) {
        throw UsageError("--out " + shown + ": exists and is not a folder");
      }
      const std::vector<std::string> folders = ForeignFolders(out_);
      if (!folders.empty()) {
        std::string names;
        for (std::size_t k = 0; k < folders.size() && k < 5; ++k) {
          names += (k ? ", " : "") + folders[k];
        }
        if (folders.size() > 5) names += ", ...";
        throw UsageError("--out " + shown + ": the folder holds folders that no dpem run wrote (" +
                         names +
                         "); dpem replaces its result folder in one step and keeps other files, "
                         "but does not move folders: name a new folder or one without subfolders");
      }
    }
    RemoveLeftovers(out_);
    staging_ = Beside(out_, ".tmp." + std::to_string(static_cast<long>(::getpid())));
    if (!fs::create_directory(staging_, ec) || ec) {
      throw UsageError("--out " + shown + ": cannot create the staging folder " +
                       staging_.string() + ": " + (ec ? ec.message() : "it exists"));
    }
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
}

ResultFolder::~ResultFolder() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove_all(staging_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void ResultFolder::Write(const std::string& name, const std::string& content) {
  const fs::path path = staging_ / name;
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  try {
    if (fd < 0) throw std::runtime_error(Errno());
    WriteAll(fd, content);
    if (::fsync(fd) != 0 && errno != EINVAL) throw std::runtime_error(Errno());
    const int closing = fd;
    fd = -1;
    if (::close(closing) != 0) throw std::runtime_error(Errno());
  } catch (const std::exception& e) {
    if (fd >= 0) ::close(fd);
    throw UsageError("--out " + out_.string() + ": cannot write " + name + ": " + e.what() +
                     "; the previous result is kept");
  }
}

void ResultFolder::Commit() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_, ec)) {
    files.push_back(e.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  const nlohmann::json manifest = {{"written_by", "dpem " + command_}, {"files", files}};
  Write(kManifestName, manifest.dump(2) + "\n");
  const bool replace = fs::exists(fs::symlink_status(out_, ec));
  if (replace) CarryOver(out_, staging_);
  SyncFolder(staging_);
  if (!replace) {
    if (::rename(staging_.c_str(), out_.c_str()) != 0) {
      throw UsageError("--out " + out_.string() +
                       ": cannot move the result into place: " + Errno());
    }
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) !=
             0) {
    if (errno != EINVAL && errno != ENOSYS) {
      throw UsageError("--out " + out_.string() + ": cannot swap the result into place: " +
                       Errno() + "; the previous result is kept");
    }
    // A file system without the exchange: two renames, the old set kept aside until the second.
    const fs::path old = Beside(out_, ".old." + std::to_string(static_cast<long>(::getpid())));
    if (::rename(out_.c_str(), old.c_str()) != 0) {
      throw UsageError("--out " + out_.string() +
                       ": cannot move the previous result aside: " + Errno() + "; it is kept");
    }
    if (::rename(staging_.c_str(), out_.c_str()) != 0) {
      const std::string why = Errno();
      (void)::rename(old.c_str(), out_.c_str());
      throw UsageError("--out " + out_.string() + ": cannot move the result into place: " + why);
    }
    staging_ = old;
  }
  committed_ = true;
  SyncFolder(out_.parent_path());
  fs::remove_all(staging_, ec);  // after the exchange it holds the previous set
}

}  // namespace dpem::cli
