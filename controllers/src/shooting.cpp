#include "dpem/controllers/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace dpem::controllers {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The SOC where the run ended: the final state, or the last state reached before it stopped.
double EndSoc(const dp::SimulationResult& r, int soc_state) {
  const dp::Trajectory& t = r.trajectory;
  for (Eigen::Index k = t.states.rows() - 1; k >= 0; --k) {
    const double v = t.states(k, soc_state);
    if (std::isfinite(v)) return v;
  }
  return kNaN;
}

}  // namespace

std::string ShootingOptions::Validate() const {
  if (!(lower > 0.0 && upper > lower && std::isfinite(upper))) {
    return "ShootingOptions.lower and upper must satisfy 0 < lower < upper";
  }
  if (max_expansions < 0) return "ShootingOptions.max_expansions must be >= 0";
  if (!(soc_tolerance > 0.0)) return "ShootingOptions.soc_tolerance must be > 0";
  if (!(factor_tolerance > 0.0)) return "ShootingOptions.factor_tolerance must be > 0";
  if (max_iterations < 2) return "ShootingOptions.max_iterations must be >= 2";
  return "";
}

std::string ShootingResult::Report() const {
  std::string out;
  char line[160];
  for (std::size_t i = 0; i < iterations.size(); ++i) {
    const ShootingIteration& it = iterations[i];
    std::snprintf(line, sizeof line, "  %2zu  s = %.8f  final SOC %.6f%s  cost %.6f\n", i + 1,
                  it.factor, it.final_soc, it.completed ? "" : " (stopped)", it.cost);
    out += line;
  }
  return out + "  " + message + "\n";
}

ShootingResult ShootFinalSoc(const dp::Problem& problem, const Plant& plant,
                             const FactorController& make, const ShootingOptions& options) {
  for (const std::string& bad : {options.Validate(), plant.Validate()}) {
    if (!bad.empty()) throw std::invalid_argument(bad);
  }
  const double lo_window = plant.soc_target;
  const double hi_window =
      std::max(lo_window, std::min(plant.soc_target + options.soc_tolerance, plant.final_soc_max));

  ShootingResult result;
  // The smallest factor whose run ended at or above the window's lower edge (the final SOC rises
  // with the factor, so this is the nearest from above), and the run that ended closest to the
  // window, with their runs.
  double best_above = kNaN, closest = kNaN, closest_distance = INFINITY;
  dp::SimulationResult run_above, run_closest, run_hit;

  // Returns the final SOC minus the window's lower edge, and whether the run hit the window.
  auto shoot = [&](double s) {
    if (options.before_run) options.before_run();
    std::unique_ptr<dp::Controller> c = make(s);
    dp::SimulationResult r = dp::Simulate(problem, *c);
    if (r.status == dp::Status::kInvalidInput) throw std::invalid_argument(r.message);
    result.pairs_evaluated += r.pairs_evaluated;
    result.seconds += r.seconds;
    const double end = EndSoc(r, plant.soc_state);
    const bool completed = r.status == dp::Status::kOptimal;
    result.iterations.push_back({s, completed, end, completed ? r.cost : kNaN});
    const double error = end - lo_window;
    const bool hit = completed && end >= lo_window && end <= hi_window;
    const double distance = end < lo_window ? lo_window - end : std::max(0.0, end - hi_window);
    if (hit) {
      run_hit = std::move(r);
    } else if (completed) {
      if (error >= 0.0 && !(best_above <= s)) {
        best_above = s;
        run_above = r;
      }
      if (distance < closest_distance) {
        closest_distance = distance;
        closest = s;
        run_closest = std::move(r);
      }
    }
    return std::pair{error, hit};
  };
  auto budget = [&] { return result.num_iterations() < options.max_iterations; };
  auto finish_hit = [&](double s, const char* how) {
    result.converged = true;
    result.outcome = ShootingResult::Outcome::kHit;
    result.factor = s;
    result.run = std::move(run_hit);
    result.message = std::string(how) + " after " + std::to_string(result.num_iterations()) +
                     " runs: the final SOC lies in [" + std::to_string(lo_window) + ", " +
                     std::to_string(hi_window) + "]";
    return result;
  };

  double lo = options.lower, hi = options.upper;
  double e_lo = 0.0;
  bool hit_lo = false;
  std::tie(e_lo, hit_lo) = shoot(lo);
  if (hit_lo) return finish_hit(lo, "hit");
  for (int i = 0; e_lo > 0.0 && i < options.max_expansions && budget(); ++i) {
    hi = lo;
    lo *= 0.5;
    std::tie(e_lo, hit_lo) = shoot(lo);
    if (hit_lo) return finish_hit(lo, "hit");
  }
  double e_hi = 0.0;
  bool hit_hi = false;
  if (e_lo <= 0.0 && budget()) {
    std::tie(e_hi, hit_hi) = shoot(hi);
    if (hit_hi) return finish_hit(hi, "hit");
    for (int i = 0; e_hi < 0.0 && i < options.max_expansions && budget(); ++i) {
      lo = hi;
      hi *= 2.0;
      std::tie(e_hi, hit_hi) = shoot(hi);
      if (hit_hi) return finish_hit(hi, "hit");
    }
  }
  const bool bracketed = e_lo < 0.0 && e_hi > 0.0;
  while (bracketed && hi - lo > options.factor_tolerance * std::max(1.0, hi) && budget()) {
    const double mid = 0.5 * (lo + hi);
    const auto [e_mid, hit_mid] = shoot(mid);
    if (hit_mid) return finish_hit(mid, "bisection converged");
    (e_mid < 0.0 ? lo : hi) = mid;
  }

  if (std::isfinite(best_above)) {
    result.outcome = ShootingResult::Outcome::kJumped;
    result.factor = best_above;
    result.run = std::move(run_above);
    result.message = "no factor put the final SOC in the window after " +
                     std::to_string(result.num_iterations()) +
                     " runs (it jumps across it); the smallest factor ending above the target is "
                     "returned";
  } else if (std::isfinite(closest)) {
    result.outcome = ShootingResult::Outcome::kClosest;
    result.factor = closest;
    result.run = std::move(run_closest);
    result.message = "no factor in the bracket reached the target after " +
                     std::to_string(result.num_iterations()) +
                     " runs; the factor whose final SOC came closest is returned";
  } else {
    result.factor = options.lower;
    result.message = "no run completed the cycle";
    std::unique_ptr<dp::Controller> c = make(result.factor);
    result.run = dp::Simulate(problem, *c);
  }
  return result;
}

}  // namespace dpem::controllers
