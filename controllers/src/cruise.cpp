#include "dpem/controllers/cruise.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "detail/entry_helpers.hpp"

namespace dpem::controllers {

namespace {

constexpr const char* kSpeed = "speed";
constexpr const char* kTime = "time";

int StateIndex(const dp::Problem& problem, const char* name) {
  const std::vector<std::string>& names = problem.grid.names();
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

void DeclareCruise(base::ParameterSet& s, const std::string& t, CruiseOptions& o) {
  s.Section(t, "Cruising at one speed over a route, launch and stop at a constant acceleration.");
  s.Number(t + ".acceleration", &o.acceleration, 1e-3, 20.0, "m/s^2",
           "Acceleration of the launch and deceleration of the stop");
  s.Number(t + ".arrival", &o.arrival, 0.0, 1.0, "-",
           "Arrival time aimed at: 0 the time window's start, 1 its end");
  s.Integer(t + ".max_runs", &o.max_runs, 2, 1000, "Most simulations of the speed's shooting");
}

PreparedController PrepareCruise(const ControllerContext& c) {
  PreparedController p;
  const CruiseOptions& o = c.settings.Get<CruiseOptions>("cruise");
  if (const std::string bad = o.Validate(); !bad.empty()) throw std::invalid_argument(bad);
  const dp::Problem& problem = *c.dp_problem;
  const int time = StateIndex(problem, kTime);
  const int speed = StateIndex(problem, kSpeed);
  const double arrival = detail::StoreTarget(problem, time, o.arrival);
  const auto start = std::chrono::steady_clock::now();
  // The arrival time falls as the cruising speed rises: bisection between a crawl and the top
  // of the speed grid, keeping the fastest speed that is still late in lo.
  double lo = 0.1, hi = problem.grid.axis(speed).hi();
  int runs = 0;
  auto run = [&](double v) {
    if (c.check_interrupt) c.check_interrupt();
    CruiseController controller(v, o);
    dp::SimulationResult r = dp::Simulate(problem, controller);
    p.setup_pairs_evaluated += r.pairs_evaluated;
    ++runs;
    return r;
  };
  for (int i = 0; i + 1 < o.max_runs && hi - lo > 1e-9 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    const dp::SimulationResult r = run(mid);
    const bool late =
        r.status != dp::Status::kOptimal || r.trajectory.states(problem.num_stages, time) > arrival;
    (late ? lo : hi) = mid;
  }
  p.setup_seconds = detail::SecondsSince(start);
  p.controller = std::make_unique<CruiseController>(hi, o);
  p.note = detail::Format("cruising at %.2f km/h, shot in %.0f runs to arrive by", hi * 3.6, runs) +
           detail::Format(" %.1f s; launch and stop at %.2f m/s^2", arrival, o.acceleration);
  p.details = c.settings.ToJson("cruise");
  p.details["cruise_speed_kmh"] = hi * 3.6;
  p.details["arrival_time_aimed_s"] = arrival;
  p.details["runs"] = runs;
  return p;
}

}  // namespace

std::string CruiseOptions::Validate() const {
  if (!(acceleration > 0.0)) return "CruiseOptions.acceleration must be > 0";
  if (!(arrival >= 0.0 && arrival <= 1.0)) return "CruiseOptions.arrival must lie in [0, 1]";
  if (max_runs < 2) return "CruiseOptions.max_runs must be >= 2";
  return "";
}

CruiseController::CruiseController(double cruise_speed, CruiseOptions options)
    : cruise_speed_(cruise_speed), options_(options) {
  if (!(cruise_speed_ > 0.0)) throw std::invalid_argument("cruise: the speed must be > 0");
  if (const std::string bad = options_.Validate(); !bad.empty()) {
    throw std::invalid_argument(bad);
  }
}

void CruiseController::Reset(const dp::Problem& problem) {
  problem_ = &problem;
  speed_state_ = StateIndex(problem, kSpeed);
  if (speed_state_ < 0 || problem.inputs.dims() != 1) {
    throw std::invalid_argument("cruise: the problem needs a state 'speed' and one input");
  }
  step_ = problem.h;
  num_stages_ = problem.num_stages;
  route_length_ = problem.h * problem.num_stages;
  input_.assign(1, 0.0);
}

double CruiseController::TargetSpeed(int k) const {
  if (k + 1 >= num_stages_) return 0.0;  // the stop at the line
  const double s = (k + 1) * step_;
  const double a = options_.acceleration;
  const double ramp = std::sqrt(2.0 * a * std::max(0.0, std::min(s, route_length_ - s)));
  double target = std::min(cruise_speed_, ramp);
  // A lower limit along the route (the problem's per-stage bounds) caps the profile.
  const Eigen::MatrixXd& upper = problem_->state_upper;
  if (upper.rows() > k + 1) target = std::min(target, upper(k + 1, speed_state_));
  return target;
}

bool CruiseController::Decide(const dp::Stage& stage, std::span<const double> x,
                              dp::StageEvaluator& evaluator, std::span<double> u) {
  const double target = TargetSpeed(stage.k);
  const dp::Axis& forces = problem_->inputs.input(0).values;
  const auto speed_at = [&](double force, bool* feasible) {
    input_[0] = force;
    const dp::StageEvaluation& e = evaluator.EvaluateOne(stage.k, x, input_);
    *feasible = e.feasible[0] != 0;
    return e.x_next[static_cast<std::size_t>(speed_state_)][0];
  };
  // The next speed rises with the force: the least force that reaches the target. A force
  // beyond a limit is infeasible but still fast enough; below the force that stops the car
  // within the step the model gives no speed (NaN) or none above zero with the stage
  // infeasible: too little.
  double lo = forces.lo(), hi = forces.hi();
  bool feasible = false;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double v = speed_at(mid, &feasible);
    const bool enough = std::isfinite(v) && (v > target || (v >= target && feasible));
    (enough ? hi : lo) = mid;
  }
  // A profile the model cannot follow (a limit, or the arrival past the time grid) ends the run:
  // the shooting then counts it as late.
  speed_at(hi, &feasible);
  if (!feasible) return false;
  u[0] = hi;
  return true;
}

ControllerEntry CruiseEntry() {
  ControllerEntry e;
  e.name = "cruise";
  e.description = "constant-speed cruising over a route, its speed shot to the arrival window";
  e.needs.states = {kSpeed, kTime};
  e.needs.num_inputs = 1;
  e.sections = {MakeSection<CruiseOptions>("cruise", DeclareCruise)};
  e.prepare = PrepareCruise;
  return e;
}

}  // namespace dpem::controllers
