#include "solve_mpi.hpp"

#include <climits>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli.hpp"
#include "sweep_schedule.hpp"

#ifdef DPEM_HAVE_MPI
#include <mpi.h>
#endif

namespace dpem::cli {

namespace {

// The job's size as the launcher gives it before MPI starts (1 without one).
int LauncherSize() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* size = std::getenv(v)) return std::max(1, std::atoi(size));
  }
  return 1;
}

#ifdef DPEM_HAVE_MPI

// MPI's counts are ints: a slab of more entries cannot be sent in one call.
std::vector<int> Counts(std::span<const int64_t> offsets, std::vector<int>* displacements) {
  std::vector<int> counts(offsets.size() - 1);
  displacements->resize(counts.size());
  for (std::size_t r = 0; r + 1 < offsets.size(); ++r) {
    if (offsets[r + 1] > INT_MAX) {
      throw std::runtime_error(
          "a stage's table has more than 2^31 entries, more than one MPI "
          "call exchanges; use coarser grids");
    }
    counts[r] = static_cast<int>(offsets[r + 1] - offsets[r]);
    (*displacements)[r] = static_cast<int>(offsets[r]);
  }
  return counts;
}

class MpiDistribution final : public dp::Distribution {
 public:
  MpiDistribution(int rank, int size) : rank_(rank), size_(size) {}
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void AllGather(double* values, std::span<const int64_t> offsets) override {
    std::vector<int> displacements;
    const std::vector<int> counts = Counts(offsets, &displacements);
    MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, values, counts.data(), displacements.data(),
                   MPI_DOUBLE, MPI_COMM_WORLD);
  }
  void AllGather(uint8_t* values, int entry_bytes, std::span<const int64_t> offsets) override {
    std::vector<int> displacements;
    const std::vector<int> counts = Counts(offsets, &displacements);
    MPI_Datatype entry;
    MPI_Type_contiguous(entry_bytes, MPI_BYTE, &entry);
    MPI_Type_commit(&entry);
    MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, values, counts.data(), displacements.data(),
                   entry, MPI_COMM_WORLD);
    MPI_Type_free(&entry);
  }
  void Sum(int64_t* values, int count) override {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  }

 private:
  int rank_, size_;
};

#endif

}  // namespace

SolveRanks::SolveRanks() {
  if (!LaunchedByMpi() || LauncherSize() <= 1) return;
#ifdef DPEM_HAVE_MPI
  int provided = 0;
  // The exchanges run on the calling thread, between the stages' parallel regions.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (size_ > 1) distribution_ = std::make_shared<MpiDistribution>(rank_, size_);
#else
  throw UsageError(
      "this dpem was built without MPI, so every rank would solve the whole problem: rebuild with "
      "OpenMPI (Debian: libopenmpi-dev) and -DDPEM_WITH_MPI=ON, or run without mpirun");
#endif
}

void RefuseSeveralRanks(const char* command) {
  if (!LaunchedByMpi() || LauncherSize() <= 1) return;
  throw UsageError(std::string("dpem ") + command +
                   " runs on one process, and every rank of this mpirun would run all of it: "
                   "over MPI ranks, dpem solve splits one problem, and dpem sweep distributes "
                   "the points of a sweep (comparisons among them, [run] command = \"compare\")");
}

SolveRanks::~SolveRanks() {
#ifdef DPEM_HAVE_MPI
  int started = 0;
  MPI_Initialized(&started);
  if (started) MPI_Finalize();
#endif
}

}  // namespace dpem::cli
