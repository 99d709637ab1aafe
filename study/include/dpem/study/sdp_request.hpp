// A stochastic DP run as every front end describes it (the command line's `dpem sdp`, the run
// file's [sdp] table): the training cycles, the grids, the method and the controller, by the
// spellings the command line and the run file share. The defaults here are the only ones: the
// command line's flags and the run file start from them. It names no SuiteSparse type, so the
// command line and the run file describe an SDP run where dpem::sdp is not built too (and then
// say so when it is run: sdp_run.hpp).
#pragma once

#include <string>
#include <vector>

#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::study {

// The spellings of the choices below, for the command line's checks and the run file's: the
// short ones first, then the names dpem::sdp's ToString writes (statistics.json's
// driver.feature "wheel_power", the method "policy_iteration"), so that what a result records
// is read back.
inline const std::vector<std::string> kSdpMethods = {"pi", "vi", "policy_iteration",
                                                     "value_iteration"};
inline const std::vector<std::string> kSdpCriteria = {"discounted", "average"};
inline const std::vector<std::string> kSdpLinearSolvers = {"umfpack", "cholmod", "gauss-seidel",
                                                           "bicgstab", "dense"};
inline const std::vector<std::string> kSdpBackends = {"native", "graphblas"};
inline const std::vector<std::string> kSdpFeatures = {"acceleration", "power", "wheel_power"};
inline const std::vector<std::string> kSdpModes = {"lookahead", "table"};

struct SdpRequest {
  // Comma-separated cycles the driver model is estimated from (names, data: paths, CSV or MAT
  // files).
  std::string train_cycles = "nedc";
  // The cycle the policy runs on and is summarized on; "" runs it on none.
  std::string cycle;
  // SOC points and torque-split points; 0 takes the problem's default.
  problems::GridSettings grids{101, 0};
  std::string method = "pi";              // policy iteration or value iteration
  std::string criterion = "discounted";   // a trip of random length, or the average cost
  double discount = 0.999;                // probability that the trip goes on for another step
  std::string linear_solver = "umfpack";  // policy evaluation
  std::string backend = "native";         // value iteration: hand-written loops or GraphBLAS
  double tolerance = 1e-9;                // value iteration's bound on the error of the values
  double soc_value = -1.0;                // kg per unit SOC; < 0: the problem's SOC correction
  bool soc_value_from_dp = false;         // soc_value from DP on the training cycles instead
  double soc_quadratic = 0.0;             // kg per unit SOC squared, towards the initial SOC
  std::string feature = "acceleration";   // the driver state's second axis: or wheel power
  double speed_step = 1.0;                // m/s
  double acceleration_step = 0.25;        // m/s^2
  double power_step = 2000.0;             // W
  std::string mode = "lookahead";         // the controller: one-step lookahead, or the table
  int threads = 1;                        // 0: all cores
};

}  // namespace dpem::study
