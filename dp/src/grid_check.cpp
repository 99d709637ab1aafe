#include "dpem/dp/grid_check.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "detail/input_table.hpp"
#include "detail/point_evaluator.hpp"

namespace dpem::dp {

std::string GridCheckOptions::Validate() const {
  std::ostringstream e;
  if (max_pairs < 1) {
    e << "GridCheckOptions.max_pairs: expected at least 1, got " << max_pairs;
    return e.str();
  }
  if (!(zero_tolerance >= 0.0 && zero_tolerance < 1.0)) {
    e << "GridCheckOptions.zero_tolerance: expected a fraction in [0, 1), got " << zero_tolerance;
    return e.str();
  }
  return "";
}

namespace {

// Width of the cell a state at node index i moves into (toward +1 or -1).
double CellInto(const Axis& axis, int i, double direction) {
  if (axis.size() < 2) return 0.0;
  if (direction > 0.0) return i + 1 < axis.size() ? axis[i + 1] - axis[i] : axis[i] - axis[i - 1];
  return i > 0 ? axis[i] - axis[i - 1] : axis[1] - axis[0];
}

double LargestCell(const Axis& axis) {
  double w = 0.0;
  for (int i = 0; i + 1 < axis.size(); ++i) w = std::max(w, axis[i + 1] - axis[i]);
  return w;
}

}  // namespace

GridReport CheckGrid(const Problem& problem, const GridCheckOptions& options) {
  GridReport report;
  report.message = options.Validate();
  if (report.message.empty()) report.message = problem.Validate();
  if (!report.message.empty()) return report;

  const int n = problem.grid.dims();
  const int n_stages = problem.num_stages;
  const int64_t nodes = problem.grid.num_nodes();
  const int64_t nu = problem.inputs.num_combinations();
  // Sampling: whole stages first (the dynamics change slowly along a cycle), then nodes.
  const int64_t per_stage = nodes * nu;
  const int64_t stages_fitting =
      std::max<int64_t>(1, options.max_pairs / std::max<int64_t>(per_stage, 1));
  report.stage_stride =
      static_cast<int>(std::max<int64_t>(1, (n_stages + stages_fitting - 1) / stages_fitting));
  report.node_stride =
      per_stage > options.max_pairs ? (per_stage + options.max_pairs - 1) / options.max_pairs : 1;

  detail::InputTable inputs(problem, nu);
  detail::PointEvaluator evaluator(problem, inputs, false);
  std::vector<double> x(static_cast<std::size_t>(n));
  std::vector<double> lo(static_cast<std::size_t>(n), INFINITY),
      hi(static_cast<std::size_t>(n), 0.0);
  std::vector<int64_t> moving(static_cast<std::size_t>(n), 0),
      stuck(static_cast<std::size_t>(n), 0);
  std::vector<double> zero(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Axis& a = problem.grid.axis(i);
    zero[static_cast<std::size_t>(i)] = options.zero_tolerance * (a.hi() - a.lo());
  }
  const double tol = problem.bound_tolerance;

  for (int k = 0; k < n_stages; k += report.stage_stride) {
    const Stage stage = problem.StageAt(k);
    inputs.Prepare(stage);
    for (int64_t node = 0; node < nodes; node += report.node_stride) {
      problem.grid.NodeValues(node, x.data());
      evaluator.Evaluate(stage, x.data());
      report.pairs_sampled += nu;
      for (int64_t c = 0; c < nu; ++c) {
        bool ok = evaluator.feasible()[c] && std::isfinite(evaluator.cost()[c]);
        for (int i = 0; i < n && ok; ++i) {
          const double xn = evaluator.x_next()[i][c];
          ok = xn >= problem.LowerBound(k + 1, i) - tol && xn <= problem.UpperBound(k + 1, i) + tol;
        }
        if (!ok) continue;
        ++report.pairs_feasible;
        for (int i = 0; i < n; ++i) {
          const auto is = static_cast<std::size_t>(i);
          if (problem.grid.axis(i).is_discrete()) continue;  // labels: no spacing to resolve
          const double dx = evaluator.x_next()[i][c] - x[is];
          const double step = std::abs(dx);
          if (!(step > zero[is])) continue;
          lo[is] = std::min(lo[is], step);
          hi[is] = std::max(hi[is], step);
          ++moving[is];
          const Axis& a = problem.grid.axis(i);
          if (step < 0.5 * CellInto(a, problem.grid.Index(node, i), dx)) ++stuck[is];
        }
      }
    }
  }

  for (int i = 0; i < n; ++i) {
    const auto is = static_cast<std::size_t>(i);
    const Axis& a = problem.grid.axis(i);
    StateStepReport s;
    s.name = problem.grid.name(i);
    s.grid_spacing = LargestCell(a);
    if (moving[is] > 0) {
      s.min_step = lo[is];
      s.max_step = hi[is];
      s.resolving_spacing = lo[is];
      s.resolving_points = static_cast<int64_t>(std::ceil((a.hi() - a.lo()) / lo[is] - 1e-9)) + 1;
      s.stuck_fraction = static_cast<double>(stuck[is]) / static_cast<double>(moving[is]);
      s.nearest_stuck = s.min_step < 0.5 * s.grid_spacing;
    }
    if (s.nearest_stuck) {
      std::ostringstream w;
      w << s.name << ": the smallest one-step change " << s.min_step << " is below half a cell ("
        << 0.5 * s.grid_spacing << "); with nearest neighbour " << 100.0 * s.stuck_fraction
        << "% of the moving pairs stay on their node. A spacing of " << s.resolving_spacing << " ("
        << s.resolving_points << " points) resolves it; linear interpolation tolerates "
        << "coarser grids";
      report.warnings.push_back(w.str());
    }
    if (moving[is] == 0) {
      report.warnings.push_back(s.name + ": no sampled feasible pair changes this state");
    }
    report.states.push_back(std::move(s));
  }
  return report;
}

std::string GridReport::Report() const {
  std::ostringstream s;
  if (!message.empty()) return "grid check not run: " + message + "\n";
  s << "one-step state changes over " << pairs_feasible << " feasible of " << pairs_sampled
    << " sampled pairs";
  if (stage_stride > 1 || node_stride > 1) {
    s << " (every " << stage_stride << ". stage, every " << node_stride << ". node)";
  }
  s << "\n";
  s << std::left << std::setw(14) << "state" << std::right << std::setw(13) << "min step"
    << std::setw(13) << "max step" << std::setw(13) << "spacing" << std::setw(13) << "resolving"
    << std::setw(10) << "points" << std::setw(9) << "stuck"
    << "\n";
  s << std::setprecision(4);
  for (const StateStepReport& r : states) {
    s << std::left << std::setw(14) << r.name << std::right << std::setw(13) << r.min_step
      << std::setw(13) << r.max_step << std::setw(13) << r.grid_spacing << std::setw(13)
      << r.resolving_spacing << std::setw(10) << r.resolving_points << std::setw(8)
      << 100.0 * r.stuck_fraction << "%\n";
  }
  for (const std::string& w : warnings) s << "warning: " << w << "\n";
  return s.str();
}

}  // namespace dpem::dp
