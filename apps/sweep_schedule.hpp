// Who solves which point of a sweep: threads of this process, or the ranks of an MPI job (a
// manager on rank 0 hands out one point at a time to whichever rank asks: points differ in cost,
// so a static split would leave ranks idle). Either way every point's row is the one SolvePoint
// returns, so the table does not depend on the schedule.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "dpem/study/sweep_plan.hpp"
#include "dpem/study/sweep_point.hpp"

namespace dpem::cli {

using study::kSweepPointsWithoutYes;
using study::kSweepTimingKey;
using study::SweepPlan;

struct SweepWork {
  const SweepPlan* plan = nullptr;
  std::vector<char> todo;               // by point: 1 = to solve
  int jobs = 1;                         // points solved at once by this process
  int threads = 1;                      // the backward sweep's threads of each point
  std::filesystem::path point_folders;  // "" = none; else FOLDER/<point>/
};

// Point i's row (study::SolvePoint), in its folder if any, stopped by a signal at a stage's end.
nlohmann::json SolveWorkPoint(const SweepWork& work, int64_t i);

// Receives each finished point's row and the rank that solved it (0 locally), one call at a time,
// on the collecting process only.
using RowSink = std::function<void(const nlohmann::json& row, int rank)>;

// `jobs` threads taking the next point to do until none is left. Rethrows the first exception a
// worker met (an interruption, a journal that cannot be written) once every worker has stopped.
void RunSweepLocal(const SweepWork& work, const RowSink& sink);

// Whether this process was started by an MPI launcher (mpirun, srun): one rank of a job.
bool LaunchedByMpi();

// This process's rank as the launcher gives it before MPI starts (0 without one).
int LauncherRank();

// Whether this dpem can distribute (built with MPI, DPEM_WITH_MPI).
bool HaveMpi();

// The points over the job's ranks: rank 0 manages (and solves with work.jobs threads beside),
// the other ranks solve one point at a time. The sink runs on rank 0. Returns this rank.
// Initializes and finalizes MPI; a fault on any rank aborts the job (MPI_Abort) rather than
// leaving the others waiting.
int RunSweepDistributed(const SweepWork& work, const RowSink& sink, int* ranks);

}  // namespace dpem::cli
