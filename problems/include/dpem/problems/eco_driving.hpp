// Optimal speed trajectories (eco-driving, the rendez-vous problem; Guzzella & Sciarretta case
// studies 5 and 6): a DP over distance, not time. The battery electric vehicle of the
// supercapacitor problem without its supercapacitor drives a route of length D - the distance of
// the given cycle, with its grade - from standstill to standstill, arriving within a time window
// that ends at the cycle's duration, at no more than a speed limit.
//
//   stage      a distance step ds = D / N (the DP's step h is ds, in metres)
//   states     speed v (m/s) and elapsed time t (s)
//   input      the traction force at the wheels F (N), < 0 braking
//   dynamics   kinetic energy over the step, explicit in distance (constant force and resistance):
//                v_k+1^2 = v_k^2 + 2 ds (F - F_res(v_k, alpha_k)) / m_eff,
//                F_res = 1/2 rho A c_d v^2 + c_r m g cos(alpha) + m g sin(alpha),
//                m_eff = m + Theta_w / r_w^2 + Theta_m gamma^2 / r_w^2;
//              constant force means constant acceleration, so t_k+1 = t_k + 2 ds / (v_k + v_k+1)
//   motor      at the mean speed: w_m = gamma (v_k + v_k+1) / (2 r_w), T_m = F r_w / (gamma eta)
//              driving; braking, the motor takes what its generating limits allow
//              (T_m = max(F r_w eta / gamma, T_min)), the friction brakes the rest
//   battery    P_b = P_m + P_aux; the cost is its chemical energy U_oc I dt (J), plus a price
//              on time where one is set (time_price dt)
//   limits     the speed limit of the route, and lower ones along it (per-stage state bounds)
//
// Final box: v_N <= final_speed, t_N in [T - window, T]. The reference figure is the energy saved
// against cruising at one constant speed, with the same launch and stop at a given acceleration,
// arriving at the same time (ConstantSpeedBaseline).
#pragma once

#include <string>
#include <vector>

#include "dpem/models/cycle.hpp"
#include "dpem/problems/component_config.hpp"
#include "dpem/problems/powertrain_problem.hpp"

namespace dpem::problems {

struct EcoDrivingParams {
  VehicleConfig vehicle;  // the supercapacitor EV's (a 2011 Nissan Leaf), set by the constructor
  double reduction_ratio = 7.94;
  double reduction_efficiency = 0.97;
  MachineConfig motor;
  BatteryConfig battery;
  double auxiliary_power = 300.0;  // W from the battery while driving
  double distance_step = 50.0;     // m, the stage length (the route is cut into equal steps)
  double speed_limit = 0.0;        // m/s along the whole route; 0: the cycle's highest speed
  double time_window = 30.0;       // s: arrival in [T - window, T], T the cycle's duration
  double final_speed = 5.0;        // m/s, the highest speed at the end of the route
  // Speed limits along the route, below speed_limit: from limit_positions[i] (m from the start,
  // increasing) on, limit_speeds[i] (m/s) holds, until the next position. Empty: none.
  std::vector<double> limit_positions;
  std::vector<double> limit_speeds;
  // A price on time (J per s of travel, as the cost's energy): the DP minimizes energy + price
  // times the travel time; 0: energy alone, the arrival held by the time window.
  double time_price = 0.0;
  int speed_points = 81;               // speed grid points, 0 .. speed_limit
  int time_points = 241;               // time grid points, 0 .. T
  int force_points = 41;               // force grid points, -F_max .. F_max
  double baseline_acceleration = 1.0;  // m/s^2, the constant-speed baseline's launch and stop
};

// The default: the Leaf's body, motor and battery (supercap_ev.cpp).
EcoDrivingParams LeafEcoDriving();

// What a trajectory of this problem did: the energy from the battery, the arrival time and the
// distance.
struct EcoDrivingResult {
  bool completed = false;
  std::string message;
  double energy_kj = 0.0;
  double arrival_time_s = 0.0;
  double cruise_speed = 0.0;  // m/s (the baseline's)
};

class EcoDrivingProblem final : public PowertrainProblem {
 public:
  EcoDrivingProblem() : params_(LeafEcoDriving()) {}
  explicit EcoDrivingProblem(EcoDrivingParams params) : params_(std::move(params)) {}

  std::string name() const override { return "eco-driving"; }
  std::string description() const override {
    return "optimal speed trajectory over distance (EV, Nissan Leaf 2011): speed and time states, "
           "force input, arrival time window, battery energy cost";
  }
  base::ParameterSet Parameters() override;
  dp::Problem Build(const models::Cycle& cycle, const GridSettings& grids) const override;
  EnergyAccounting Accounting() const override;
  dp::Options DefaultOptions() const override;
  // energy_kj, arrival_time_s, and those of the constant-speed baseline arriving at the same
  // time, with the saving.
  std::vector<Figure> Figures(const models::Cycle& cycle, const dp::Problem& dp_problem,
                              const dp::Trajectory& trajectory) const override;

  // Constant-speed cruising between a launch and a stop at baseline_acceleration, through the
  // same model and forward simulation, its speed chosen (by bisection) so that it arrives at
  // `arrival_time`.
  EcoDrivingResult ConstantSpeedBaseline(const models::Cycle& cycle, double arrival_time) const;

  EcoDrivingParams& params() { return params_; }
  const EcoDrivingParams& params() const { return params_; }

 private:
  EcoDrivingParams params_;
};

}  // namespace dpem::problems
