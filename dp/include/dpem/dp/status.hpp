// The solver's outcome, kept apart from "the call failed" (as in OSQP and HiGHS).
#pragma once

namespace dpem::dp {

enum class Status {
  kOptimal,     // solved; the trajectory is the optimum on the grid
  kInfeasible,  // no input sequence reaches the final set from x0 (see the diagnosis)
  // The forward run completed, but its final state lies outside the final box (beyond the bound
  // tolerance): the trajectory breaks the final-state constraint, so it is no optimum. The message
  // gives the distance; a finer grid or forward = reoptimize helps.
  kFinalConstraintViolated,
  kInvalidInput,  // the problem or the options are inconsistent (the message names the field)
  kTooLarge,      // the tables would not fit the memory limit (the message has the estimate)
};

const char* ToString(Status status);

// Whether a result of this status holds a whole trajectory (optimal, or complete but outside the
// final box), so that its totals and files can be reported beside the status.
inline bool HasTrajectory(Status status) {
  return status == Status::kOptimal || status == Status::kFinalConstraintViolated;
}

}  // namespace dpem::dp
