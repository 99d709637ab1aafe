// The parallel-HEV-like model of hev_model.m in C++, for the comparison of the Octave front end
// with dp::Solve (tests/octave) and for the share of time in the Octave model (octave/bench).
// Every expression is hev_model.m's, operation for operation and in the same order, so that
// both round alike and the two solves agree bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dpem/dp.hpp"

namespace dpem::dpm::bench {

// hev_parameters.m's numbers.
struct HevParameters {
  double gamma = 3.0, c0 = 12.0, e = 0.4, hl = 42.5e6, eta = 0.9, u0 = 300.0, u1 = 40.0, r = 0.3,
         q = 23400.0, te_max = 150.0, pm_max = 30e3;
};

class HevModel final : public dp::Model {
 public:
  int num_states() const override { return 1; }
  int num_inputs() const override { return 1; }
  void Evaluate(const dp::Stage& s, const dp::PairSet& p) const override {
    const HevParameters& c = par_;
    const double w = c.gamma * s.w[0];
    const double treq = s.w[1] / c.gamma;
    for (int64_t i = 0; i < p.size; ++i) {
      const double tm = p.u[0][i];
      const double te = treq - tm;
      const double on = te > 0 ? 1.0 : 0.0;
      const double pf = on * (w * te + c.c0 * w) / c.e;
      const double mf = pf / c.hl;
      const double pm = w * tm;
      const double pel = (pm > 0 ? 1.0 : 0.0) * pm / c.eta + (pm <= 0 ? 1.0 : 0.0) * pm * c.eta;
      const double uoc = c.u0 + c.u1 * p.x[0][i];
      const double disc = uoc * uoc - 4 * c.r * pel;
      const double ib = (uoc - std::sqrt(std::max(disc, 0.0))) / (2 * c.r);
      p.x_next[0][i] = p.x[0][i] - s.h * ib / c.q;
      p.cost[i] = mf * s.h;
      if (disc < 0 || te > c.te_max || std::abs(pm) > c.pm_max) p.feasible[i] = 0;
    }
  }

 private:
  HevParameters par_;
};

// A synthetic urban cycle of `stages` seconds: wheel speed (rad/s) and torque (Nm) per stage, from
// a speed profile of accelerations, cruises and stops and a mid-size car's road load.
inline void HevCycle(int stages, std::vector<double>* wheel_speed,
                     std::vector<double>* wheel_torque) {
  const double mass = 1500.0, radius = 0.3, drag = 0.4, roll = 150.0;  // drag: 1/2 rho A cd
  wheel_speed->assign(static_cast<std::size_t>(stages), 0.0);
  wheel_torque->assign(static_cast<std::size_t>(stages), 0.0);
  const auto speed = [](int k) {  // m/s: 60 s periods, a 10 s stop in each
    const int t = k % 60;
    return t >= 50 ? 0.0 : 12.0 * std::sin(M_PI * t / 50.0);
  };
  for (int k = 0; k < stages; ++k) {
    const double v0 = std::max(speed(k), 0.0), v1 = std::max(speed(k + 1), 0.0);
    const double v = 0.5 * (v0 + v1), a = v1 - v0;  // h = 1 s
    const double force = mass * a + drag * v * v + (v > 0 ? roll : 0.0);
    (*wheel_speed)[static_cast<std::size_t>(k)] = v / radius;
    (*wheel_torque)[static_cast<std::size_t>(k)] = force * radius;
  }
}

// The problem as dpm builds it from hev_test's grd and prb: SOC on [0.4, 0.8], x0 = 0.6, the
// final box [0.6, 0.62], the motor torque on [-100, 100] Nm.
inline dp::Problem HevProblem(int stages, int soc_points, int torque_points) {
  dp::Problem p;
  p.model = std::make_shared<HevModel>();
  p.grid = dp::StateGrid({dp::Axis::Uniform(0.4, 0.8, soc_points)}, {"x1"});
  p.inputs =
      dp::InputGrid({dp::Input::Continuous("u1", dp::Axis::Uniform(-100.0, 100.0, torque_points))});
  p.num_stages = stages;
  p.h = 1.0;
  std::vector<double> ws, ts;
  HevCycle(stages, &ws, &ts);
  p.exogenous = dp::ExogenousTable(stages, 2);
  for (int k = 0; k < stages; ++k) {
    p.exogenous(k, 0) = ws[static_cast<std::size_t>(k)];
    p.exogenous(k, 1) = ts[static_cast<std::size_t>(k)];
  }
  p.initial_state = Eigen::VectorXd::Constant(1, 0.6);
  p.final_lower = Eigen::VectorXd::Constant(1, 0.6);
  p.final_upper = Eigen::VectorXd::Constant(1, 0.62);
  return p;
}

// The solver options dpm derives from DPM's default options with the given boundary method
// (dpm_options.cc): MyInf 1e4, the final box on the nodes (continuous with the line), the
// forward run interpolating the input map (re-optimizing with the level set), no exact final
// stages, the cost-to-go kept (SaveMap), dpem's block of pairs (the results do not depend on it).
inline dp::Options DpmDefaultOptions(dp::Boundary boundary) {
  dp::Options o;
  o.num_threads = 1;
  o.infeasible_cost = 1e4;
  o.boundary = boundary;
  o.final_constraint = boundary == dp::Boundary::kLine ? dp::FinalConstraint::kContinuous
                                                       : dp::FinalConstraint::kNodes;
  o.forward = boundary == dp::Boundary::kLevelSet ? dp::ForwardMode::kReoptimize
                                                  : dp::ForwardMode::kInterpolatePolicy;
  o.exact_final_stages = 0;
  o.store_cost_to_go = true;
  return o;
}

}  // namespace dpem::dpm::bench
