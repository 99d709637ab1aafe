#include "detail/entry_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace dpem::controllers::detail {

double SecondsSince(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::string Format(const char* format, double a, double b) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

void AppendSignal(dp::Trajectory& t, const std::string& name, const std::vector<double>& values) {
  const Eigen::Index n = t.signals.rows();
  t.signals.conservativeResize(n, t.signals.cols() + 1);
  for (Eigen::Index k = 0; k < n; ++k) {
    t.signals(k, t.signals.cols() - 1) = k < static_cast<Eigen::Index>(values.size())
                                             ? values[static_cast<std::size_t>(k)]
                                             : std::numeric_limits<double>::quiet_NaN();
  }
  t.signal_names.push_back(name);
}

namespace {

nlohmann::json ShootingJson(const ShootingResult& r) {
  nlohmann::json iterations = nlohmann::json::array();
  for (const ShootingIteration& it : r.iterations) {
    iterations.push_back({{"factor", it.factor},
                          {"completed", it.completed},
                          {"final_soc", base::JsonNumber(it.final_soc)},
                          {"cost", base::JsonNumber(it.cost)}});
  }
  return {{"converged", r.converged},
          {"factor", r.factor},
          {"runs", r.num_iterations()},
          {"message", r.message},
          {"iterations", iterations}};
}

}  // namespace

Factor ShootOrTake(const ControllerContext& c, bool shoot, double given,
                   const FactorController& make, PreparedController& p) {
  if (!shoot) return {given, Format("s = %.4f (given, not shot)", given)};
  const auto start = std::chrono::steady_clock::now();
  ShootingOptions options = c.settings.Get<ShootingOptions>("shooting");
  options.before_run = c.check_interrupt;
  const ShootingResult r = ShootFinalSoc(*c.dp_problem, c.plant, make, options);
  p.setup_seconds = SecondsSince(start);
  p.setup_pairs_evaluated = r.pairs_evaluated;
  p.details["shooting"] = ShootingJson(r);
  std::string note = Format("s = %.4f, shot in %.0f runs", r.factor, r.num_iterations());
  if (r.outcome == ShootingResult::Outcome::kJumped) {
    note += "; the final SOC jumps across the window: the smallest s above the target";
  } else if (!r.converged) {
    note += " (" + r.message + ")";
  }
  return {r.factor, note};
}

double StoreTarget(const dp::Problem& problem, int state, double fraction) {
  const dp::Axis& axis = problem.grid.axis(state);
  const double lower = std::max(problem.FinalLower(state), axis.lo());
  const double upper = std::min(problem.FinalUpper(state), axis.hi());
  return lower + fraction * (upper - lower);
}

}  // namespace dpem::controllers::detail
