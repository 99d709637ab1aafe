// The loop that both value-iteration backends (native, GraphBLAS) run: one Bellman sweep, the
// error bounds and the stopping rule, the relative-value step of the average criterion, the
// history and the callback. A backend supplies only the operations on its own value vector J, so
// the two cannot drift apart in the rule that decides when (and with which values) they stop.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "detail/solve_common.hpp"
#include "dpem/sdp/mdp.hpp"
#include "dpem/sdp/mdp_solution.hpp"
#include "dpem/sdp/solver_options.hpp"

namespace dpem::sdp::detail {

// What one sweep of a backend reports: the least and the largest element of T J - J, and how
// many states changed their greedy action (-1: not counted).
struct SweepBounds {
  double lo = 0.0, hi = 0.0;
  int64_t policy_changes = -1;
};

// The start of J: options.initial_values or 0, pinned to 0 at the reference state for the
// average criterion.
inline Eigen::VectorXd StartValues(const FactoredMdp& mdp, const SolverOptions& options) {
  Eigen::VectorXd values = options.initial_values.size() > 0
                               ? options.initial_values
                               : Eigen::VectorXd::Zero(mdp.num_states());
  if (mdp.criterion != Criterion::kDiscounted) {
    const double pin = values(static_cast<Eigen::Index>(options.reference_state));
    values.array() -= pin;
  }
  return values;
}

// Runs value iteration on `backend`, which holds J and a buffer for T J and provides
//   SweepBounds Sweep(int iteration)  T J into the buffer, with the bounds of T J - J;
//   void Accept()                     J <- T J;
//   void Add(double c)                J <- J + c;
//   void Relax(double relaxation)     J <- J + relaxation (T J - J);
//   void Pin(int64_t state)           J <- J - J(state).
// Fills the solution's status, message, average cost, iterations and history; the caller reads
// the values out of its backend after.
template <typename Backend>
void RunValueIteration(const FactoredMdp& mdp, const SolverOptions& options,
                       std::chrono::steady_clock::time_point start, Backend& backend,
                       MdpSolution* sol) {
  const bool discounted = mdp.criterion == Criterion::kDiscounted;
  const double gamma = Gamma(mdp);
  sol->status = Status::kMaxIterations;
  for (int it = 1; it <= options.max_iterations; ++it) {
    const SweepBounds b = backend.Sweep(it);
    IterationRecord r;
    r.iteration = it;
    r.change = std::max(std::abs(b.lo), std::abs(b.hi));
    r.policy_changes = b.policy_changes;
    bool done;
    if (discounted) {
      // MacQueen: T J + gamma/(1-gamma) min(TJ - J) <= J* <= T J + gamma/(1-gamma) max(TJ - J).
      const double f = gamma / (1.0 - gamma);
      r.lower = f * b.lo;
      r.upper = f * b.hi;
      backend.Accept();
      done = r.upper - r.lower <= 2.0 * options.tolerance;
      if (done) backend.Add(0.5 * (r.lower + r.upper));
    } else {
      // Odoni: min(T h - h) <= rho* <= max(T h - h), for any h of a unichain problem.
      r.lower = b.lo;
      r.upper = b.hi;
      done = r.upper - r.lower <= 2.0 * options.tolerance;
      if (done) {
        sol->average_cost = 0.5 * (b.lo + b.hi);
        backend.Accept();
      } else {
        backend.Relax(options.relaxation);
      }
      backend.Pin(options.reference_state);
    }
    r.seconds = SecondsSince(start);
    sol->history.push_back(r);
    if (options.callback) options.callback(r);
    sol->iterations = it;
    if (done) {
      sol->status = Status::kConverged;
      break;
    }
  }
  if (sol->status == Status::kMaxIterations) {
    SetMaxIterationsMessage(options, discounted, sol, &sol->average_cost);
  }
}

}  // namespace dpem::sdp::detail
