// The SDP controller as an entry of a generic list of controllers (`dpem compare --controllers
// dp,ecms,...,sdp --train-cycles A,B --cycle C`): everything such an entry returns, prepared from
// the ready-made problem and the training cycles, without depending on the controllers library.
//
// An adapter for controllers::ControllerRegistry is a few lines:
//
//   registry.Add({"sdp", "stochastic DP trained on " + names, {"parallel"},
//                 [=](const controllers::ControllerContext& c) {
//                   sdp::PreparedSdp p = sdp::PrepareSdpController(*c.problem, training, options);
//                   controllers::PreparedController out;
//                   if (!p.controller) { out.status = dp::Status::kInfeasible; out.message =
//                   p.error; } out.controller = std::move(p.controller); out.setup_seconds =
//                   p.setup_seconds; out.note = p.note; out.details = p.details; return out;
//                 }});
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dpem/dp/simulate.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/sdp/controller.hpp"
#include "dpem/sdp/train.hpp"

namespace dpem::sdp {

struct PreparedSdp {
  // Null when training failed or the problem is not supported; `error` says why.
  std::unique_ptr<dp::Controller> controller;
  std::string error;
  double setup_seconds = 0.0;  // driver model, MDP and solve
  // One line: "245 driver states x 101 SOC points, policy iteration (umfpack) 8 it., 1.2 s".
  std::string note;
  // statistics.json's keys without the per-iteration history.
  nlohmann::json details = nlohmann::json::object();
};

// Trains on the cycles (TrainSdp) and wraps the policy as a controller named "sdp". Supports the
// parallel HEV; any other problem gives an error. Throws std::invalid_argument,
// base::ConfigError or std::length_error for bad options, as TrainSdp does.
PreparedSdp PrepareSdpController(const problems::PowertrainProblem& problem,
                                 const std::vector<models::Cycle>& training_cycles,
                                 const SdpTrainOptions& options = {},
                                 SdpControllerMode mode = SdpControllerMode::kLookahead);

}  // namespace dpem::sdp
