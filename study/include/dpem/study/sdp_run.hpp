// The stochastic DP of a built-in problem as every front end runs it (the command line's `dpem
// sdp`, `dpem run` of an sdp run file): the training cycles loaded, the request's spellings turned
// into the solver's options, the policy trained and, when the request names a cycle, run on it
// and summarized as summary.json and statistics.json hold it. Only where dpem::sdp is built
// (DPEM_HAVE_SDP): it names the SDP's own types.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>

#include "dpem/dp/problem.hpp"
#include "dpem/dp/simulate.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/problems/summary.hpp"
#include "dpem/sdp/mdp_solution.hpp"
#include "dpem/sdp/train.hpp"
#include "dpem/study/sdp_request.hpp"

namespace dpem::study {

struct SdpRun {
  sdp::SdpResult result;
  // Set when the request named a cycle and the training gave a policy.
  bool evaluated = false;
  models::Cycle cycle;
  dp::Problem problem;  // the problem on that cycle
  dp::SimulationResult run;
  problems::Summary summary;
  nlohmann::json summary_json;  // summary.json: the summary with the controller's options
  // What statistics.json holds beside the SDP's own keys: the run as "evaluation".
  nlohmann::json statistics_extra = nlohmann::json::object();
};

// Trains the request's policy on the problem (the parallel HEV) and runs it on the request's
// cycle, if any. RunError for bad input: another problem, no or a bad training cycle, a bad
// option, a solve ending in invalid input; std::length_error where the SDP's tables cannot be
// allocated. A solve that does not converge, or ends kTooLarge, is the result's status, and then
// nothing is run. `on_iteration` is called after every iteration of the solve (progress, a
// signal's check: what it throws passes through).
SdpRun SdpBuiltin(const problems::PowertrainProblem& problem, const SdpRequest& request,
                  std::function<void(const sdp::IterationRecord&)> on_iteration = {});

}  // namespace dpem::study
