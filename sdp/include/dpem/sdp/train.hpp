// Stochastic DP from end to end: training cycles -> driver model -> infinite-horizon problem ->
// value or policy iteration -> policy -> controller.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dpem/dp/simulate.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/sdp/controller.hpp"
#include "dpem/sdp/driver_model.hpp"
#include "dpem/sdp/mdp_solution.hpp"
#include "dpem/sdp/policy.hpp"
#include "dpem/sdp/sdp_problem.hpp"
#include "dpem/sdp/solver_options.hpp"

namespace dpem::sdp {

enum class SdpMethod { kPolicyIteration, kValueIteration };

const char* ToString(SdpMethod method);

struct SdpTrainOptions {
  DriverModelOptions driver;
  SdpSettings problem;
  SdpMethod method = SdpMethod::kPolicyIteration;
  SolverOptions solver;
  // Take phi's slope (SdpSettings::soc_value, unless set) from deterministic DP on the training
  // cycles instead of the summary's SOC correction: lambda = -dJ_0/dSOC at the initial SOC (see
  // DpSocValue), averaged over the cycles weighted by their stages. The SDP then values charge as
  // the DP optimum does and, like it, ends near its initial SOC, which makes it comparable with
  // the DP that must end in its final box. By default phi is the summary's correction and the SDP
  // minimizes the SOC-corrected fuel that the summary reports.
  bool soc_value_from_dp = false;
};

// DP's marginal fuel value of charge on a cycle, -dJ_0/dSOC at the problem's initial SOC (kg per
// unit SOC), by the central difference of two solves from SOC_0 -+ delta, on the problem's
// default grids and options. NaN when either solve is not optimal.
double DpSocValue(const problems::ParallelHevProblem& problem, const models::Cycle& cycle,
                  double delta = 0.01, int num_threads = 1);

struct SdpResult {
  // Null when the solve did not converge (see solution.status); the policy of a kMaxIterations
  // solve is still set, as its last iterate.
  std::shared_ptr<const SdpPolicy> policy;
  MdpSolution solution;
  SdpTrainOptions options;  // as used (the problem settings resolved)
  std::vector<std::string> training_cycles;
  int num_driver_states = 0;
  int64_t num_chain_transitions = 0;
  int soc_points = 0;
  int64_t num_states = 0;
  int64_t num_actions = 0;
  int64_t stalled_states = 0;
  int infeasible_driver_states = 0;
  int64_t mdp_bytes = 0;
  double build_seconds = 0.0;  // driver model and MDP
  double solve_seconds = 0.0;

  bool ok() const { return solution.ok() && policy != nullptr; }
  std::string BriefReport() const;
};

// The stages of a cycle as the problem sees them, resampled to its step (with the cycle's grade).
DriverSamples CycleSamples(const problems::ParallelHevProblem& problem, const models::Cycle& cycle);

// Trains the parallel HEV's SDP policy on the cycles. Throws std::invalid_argument,
// base::ConfigError or std::length_error for bad input (an exception means the call failed);
// the solver's outcome is result.solution.status.
SdpResult TrainSdp(const problems::ParallelHevProblem& problem,
                   const std::vector<models::Cycle>& training_cycles,
                   const SdpTrainOptions& options = {});

// The same on an SDP problem already built (any problem BuildSdpProblem accepts).
SdpResult SolveSdp(const SdpProblem& problem, SdpMethod method, const SolverOptions& solver);

// The trained policy as a controller for a generic list of controllers (named "sdp" by default).
// Throws std::invalid_argument when the result has no policy.
std::unique_ptr<dp::Controller> MakeSdpController(
    const SdpResult& result, SdpControllerMode mode = SdpControllerMode::kLookahead,
    std::string name = "sdp");

}  // namespace dpem::sdp
