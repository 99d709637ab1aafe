// RunSweepDistributed over MPI (when dpem is built with it), and its refusal otherwise.
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "cli.hpp"
#include "sweep_schedule.hpp"

#ifdef DPEM_HAVE_MPI
#include <mpi.h>
#endif

namespace dpem::cli {

#ifndef DPEM_HAVE_MPI

bool HaveMpi() { return false; }

int RunSweepDistributed(const SweepWork&, const RowSink&, int*) {
  throw UsageError(
      "this dpem was built without MPI, so every rank would run the whole sweep: rebuild with "
      "OpenMPI (Debian: libopenmpi-dev) and -DDPEM_WITH_MPI=ON, or run without mpirun");
}

#else

bool HaveMpi() { return true; }

namespace {

// Worker -> manager: a request for work, carrying the row of the point just solved ("" first).
constexpr int kTagRequest = 1;
// Manager -> worker: the next point (int64), or the end.
constexpr int kTagPoint = 2;
constexpr int kTagStop = 3;

struct Manager {
  Manager(const SweepWork& w, const RowSink& s) : work(w), sink(s) {}
  const SweepWork& work;
  const RowSink& sink;
  std::mutex mutex;  // the next point and the sink, shared with rank 0's own solving threads
  int64_t next = 0;

  // The next point to do, or -1.
  int64_t Take() {
    std::lock_guard<std::mutex> lock(mutex);
    while (next < work.plan->size() && !work.todo[next]) ++next;
    return next < work.plan->size() ? next++ : -1;
  }
  void Deliver(const nlohmann::json& row, int rank) {
    std::lock_guard<std::mutex> lock(mutex);
    sink(row, rank);
  }
};

void ManagerLoop(Manager& m, int ranks) {
  // Rank 0 solves too, with its own threads; this thread answers the other ranks.
  std::exception_ptr local_error;
  std::vector<std::thread> local;
  for (int t = 0; t < m.work.jobs; ++t) {
    local.emplace_back([&m, &local_error] {
      try {
        for (int64_t i = m.Take(); i >= 0; i = m.Take()) {
          m.Deliver(SolveWorkPoint(m.work, i), 0);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(m.mutex);
        if (!local_error) local_error = std::current_exception();
        m.next = m.work.plan->size();  // hand out nothing more
      }
    });
  }
  int active = ranks - 1;
  std::string buffer;
  while (active > 0) {
    MPI_Status status;
    int flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      // Polling, not a blocking receive: MPI_THREAD_FUNNELED keeps MPI on this thread only.
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    int size = 0;
    MPI_Get_count(&status, MPI_CHAR, &size);
    buffer.resize(static_cast<std::size_t>(size));
    MPI_Recv(buffer.data(), size, MPI_CHAR, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (size > 0) m.Deliver(nlohmann::json::parse(buffer), status.MPI_SOURCE);
    const int64_t i = m.Take();
    if (i >= 0) {
      MPI_Send(&i, 1, MPI_INT64_T, status.MPI_SOURCE, kTagPoint, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_INT64_T, status.MPI_SOURCE, kTagStop, MPI_COMM_WORLD);
      --active;
    }
  }
  for (std::thread& t : local) t.join();
  if (local_error) std::rethrow_exception(local_error);
}

void WorkerLoop(const SweepWork& work) {
  std::string row;
  for (;;) {
    MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD);
    MPI_Status status;
    int64_t i = -1;
    MPI_Recv(&i, 1, MPI_INT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) return;
    row = SolveWorkPoint(work, i).dump();
  }
}

}  // namespace

int RunSweepDistributed(const SweepWork& work, const RowSink& sink, int* ranks) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  *ranks = size;
  try {
    if (rank == 0) {
      Manager m(work, sink);
      ManagerLoop(m, size);
    } else {
      WorkerLoop(work);
    }
  } catch (const std::exception& e) {
    // The others would wait for this rank for ever.
    std::fprintf(stderr, "dpem: rank %d: %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, kFailure);
  }
  MPI_Finalize();
  return rank;
}

#endif

}  // namespace dpem::cli
