#include "sweep_schedule.hpp"

#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "interrupt.hpp"

namespace dpem::cli {

nlohmann::json SolveWorkPoint(const SweepWork& work, int64_t i) {
  const std::filesystem::path folder =
      work.point_folders.empty() ? std::filesystem::path() : work.point_folders / std::to_string(i);
  return study::SolvePoint(*work.plan, i, work.threads, folder,
                           [] { ThrowIfInterrupted("a point of the sweep"); });
}

void RunSweepLocal(const SweepWork& work, const RowSink& sink) {
  const int64_t n = work.plan->size();
  std::atomic<int64_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex sink_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    try {
      while (!stop) {
        const int64_t i = next++;
        if (i >= n) return;
        if (!work.todo[i]) continue;
        const nlohmann::json row = SolveWorkPoint(work, i);
        std::lock_guard<std::mutex> lock(sink_mutex);
        sink(row, 0);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(sink_mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < work.jobs; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

int LauncherRank() {
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    if (const char* rank = std::getenv(v)) return std::atoi(rank);
  }
  return 0;
}

}  // namespace dpem::cli
