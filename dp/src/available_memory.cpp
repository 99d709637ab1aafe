#include "dpem/dp/available_memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace dpem::dp {

namespace {

constexpr int64_t kUnknown = INT64_MAX;

// The first number in a file ("max" and unreadable files are kUnknown).
int64_t ReadNumber(const char* path) {
  std::ifstream in(path);
  long long v = 0;
  if (!(in >> v) || v < 0) return kUnknown;
  return static_cast<int64_t>(v);
}

// "MemAvailable:   123456 kB" of /proc/meminfo.
int64_t MemAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("MemAvailable:", 0) != 0) continue;
    std::istringstream s(line.substr(13));
    long long kib = 0;
    if (s >> kib && kib >= 0) return static_cast<int64_t>(kib) * 1024;
  }
  return kUnknown;
}

// What the control group's limit leaves, v2 first.
int64_t CgroupHeadroom() {
  const int64_t v2_max = ReadNumber("/sys/fs/cgroup/memory.max");
  if (v2_max != kUnknown) {
    const int64_t used = ReadNumber("/sys/fs/cgroup/memory.current");
    return used == kUnknown ? v2_max : std::max<int64_t>(0, v2_max - used);
  }
  const int64_t v1_max = ReadNumber("/sys/fs/cgroup/memory/memory.limit_in_bytes");
  // v1 reports "no limit" as a huge page-rounded number.
  if (v1_max == kUnknown || v1_max >= (int64_t{1} << 60)) return kUnknown;
  const int64_t used = ReadNumber("/sys/fs/cgroup/memory/memory.usage_in_bytes");
  return used == kUnknown ? v1_max : std::max<int64_t>(0, v1_max - used);
}

int64_t PhysicalMemory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return kUnknown;
  return static_cast<int64_t>(pages) * page;
}

}  // namespace

int64_t AvailableMemoryBytes() {
  int64_t available = MemAvailable();
  if (available == kUnknown) available = PhysicalMemory();
  return std::min(available, CgroupHeadroom());
}

int64_t MemoryLimitBytes(int64_t configured) {
  return configured > 0 ? configured : AvailableMemoryBytes();
}

}  // namespace dpem::dp
