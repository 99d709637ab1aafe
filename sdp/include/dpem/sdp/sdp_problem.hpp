// The infinite-horizon problem over (SOC, driver state): the powertrain model evaluated at every
// SOC node of its grid and every state of a driver model, as a FactoredMdp. An input combination
// whose next SOC falls between two nodes leads to both, with the interpolation weights (so that
// the expectation is linear interpolation of the cost-to-go, as in deterministic DP).
//
// Stage cost of input u at (SOC x, driver state s), x' the next SOC:
//   discounted:  g = fuel(x, s, u) + (1 - gamma) phi(x'),
//   average:     g = fuel(x, s, u),
// with phi(x) = soc_value (soc_target - x) + soc_quadratic (x - soc_target)^2 the fuel value of
// the charge left when the trip ends. Discounting by gamma is a trip that ends after each stage
// with probability 1 - gamma, so the discounted cost is the expected fuel of a trip of random
// length plus phi at its end: the key-off penalty of Tate, Grizzle & Peng (2008), here with the
// summary's SOC correction as phi, which leaves no weight to tune. The average-cost problem needs
// no phi: the SOC window alone keeps it charge sustaining.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "dpem/dp/problem.hpp"
#include "dpem/problems/parallel_hev.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/sdp/driver_model.hpp"
#include "dpem/sdp/mdp.hpp"

namespace dpem::sdp {

struct SdpSettings {
  static constexpr double kAutomatic = std::numeric_limits<double>::quiet_NaN();

  // SOC grid points and torque-split points of the SDP; 0 takes the problem's default.
  problems::GridSettings grids{101, 0};
  Criterion criterion = Criterion::kDiscounted;
  // The probability that the trip goes on for another stage: the mean trip is 1 / (1 - gamma)
  // stages (1000 s at gamma = 0.999 and 1 s steps, about one NEDC).
  double discount = 0.999;
  // phi's reference SOC; NaN: the problem's initial SOC. (It shifts the values by a constant and
  // does not change the policy unless soc_quadratic > 0.)
  double soc_target = kAutomatic;
  // phi's slope (kg per unit SOC); NaN: the problem's SOC correction, battery_energy_per_soc /
  // (soc_correction_efficiency H_l).
  double soc_value = kAutomatic;
  // phi's curvature (kg per unit SOC squared), >= 0: a pull towards soc_target.
  double soc_quadratic = 0.0;
  // Cost (kg) of a stage at an (SOC node, driver state) where no input is feasible; the SOC then
  // stays. A finite cost keeps the values finite (a long enough run of demanding driver states
  // has positive probability, and +inf would spread to every state), while making the policy
  // keep away from such states.
  double infeasible_cost = 1.0;
  // Refuse an MDP whose tables would need more bytes than this; 0: the memory available now
  // (dp::AvailableMemoryBytes).
  int64_t memory_limit_bytes = 0;

  std::string Validate() const;
};

struct SdpProblem {
  // The model over the driver states: stage k of this problem is driver state k.
  dp::Problem stages;
  DriverModel driver;
  FactoredMdp mdp;
  SdpSettings settings;  // as used: soc_target and soc_value resolved
  // (SOC node, driver state) pairs with no feasible input, and driver states with none at any SOC.
  int64_t stalled_states = 0;
  int infeasible_driver_states = 0;
  double build_seconds = 0.0;

  const dp::Axis& soc_axis() const { return stages.grid.axis(0); }
  const dp::InputGrid& inputs() const { return stages.inputs; }
  // phi(x)
  double TerminalValue(double soc) const;
};

// Any one-state problem (the SOC) whose stage k stands for driver state k; soc_value and
// soc_target are the defaults of the NaN settings. Throws std::invalid_argument for inconsistent
// input and std::length_error when the MDP would exceed the memory limit (with the estimate).
SdpProblem BuildSdpProblem(dp::Problem stages, DriverModel driver, const SdpSettings& settings,
                           double default_soc_value, double default_soc_target);

// The parallel HEV (ParallelHevProblem::BuildStages at the driver states' mean conditions), with
// the defaults from its accounting and SOC settings. Also throws base::ConfigError.
SdpProblem BuildSdpProblem(const problems::ParallelHevProblem& problem, DriverModel driver,
                           const SdpSettings& settings);

// Bytes the MDP of `num_states` states with at most `num_inputs` actions each would take.
int64_t EstimateMdpBytes(int64_t num_states, int64_t num_inputs);

}  // namespace dpem::sdp
