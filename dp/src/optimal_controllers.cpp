#include "detail/optimal_controllers.hpp"

#include <algorithm>
#include <cmath>

namespace dpem::dp::detail {

PolicyController::PolicyController(const Problem& problem, std::shared_ptr<StageRows> rows,
                                   const Options& options,
                                   std::shared_ptr<const BoundaryLines> lines)
    : problem_(problem),
      rows_(std::move(rows)),
      interpolation_(options.interpolation),
      lines_(std::move(lines)),
      locator_(problem.grid, options.interpolation, 0.0),
      final_stages_(problem, options.exact_final_stages, options.maximize ? -1.0 : 1.0),
      cell_(static_cast<std::size_t>(problem.grid.dims())),
      t_(static_cast<std::size_t>(problem.grid.dims())),
      values_(static_cast<std::size_t>(problem.inputs.dims())),
      rollout_x_(static_cast<std::size_t>(problem.grid.dims())),
      rollout_u_(static_cast<std::size_t>(problem.inputs.dims())),
      exact_u_(static_cast<std::size_t>(problem.inputs.dims())) {}

bool PolicyController::GridCorners(int k, std::span<const double> x) {
  const int n = problem_.grid.dims();
  if (!locator_.Locate(x.data(), cell_.data(), t_.data())) return false;
  int64_t base = 0;
  for (int i = 0; i < n; ++i) base += cell_[static_cast<std::size_t>(i)] * problem_.grid.stride(i);
  // The feasible corners of the cell around x, by weight (nearest: the nearest corner weighs 1).
  // Corners of zero weight stay as candidates for the fallback.
  const auto& offsets = locator_.corner_offsets();
  for (std::size_t c = 0; c < offsets.size(); ++c) {
    double weight = 1.0;
    for (int i = 0; i < n; ++i) {
      const double ti = t_[static_cast<std::size_t>(i)];
      const bool upper = (c >> i) & 1u;
      if (interpolation_ == Interpolation::kNearest) {
        weight *= (upper == (ti > 0.5)) ? 1.0 : 0.0;
      } else {
        weight *= upper ? ti : 1.0 - ti;
      }
    }
    const uint32_t combination = rows_->Policy(k, base + offsets[c]);
    if (combination == PolicyTable::kInfeasible) continue;
    corners_.push_back({weight, combination});
  }
  return true;
}

bool PolicyController::LineCorners(int k, double x) {
  const LineStage s = LineStage::At(*lines_, k);
  LinePair b;
  if (!BracketOnLines(problem_.grid.axis(0), s, problem_.bound_tolerance, x, &b)) return false;
  auto input = [&](int64_t point) {
    if (!s.respaced && point == s.lower_point) return s.lower_input;
    if (!s.respaced && point == s.upper_point) return s.upper_input;
    return rows_->Policy(k, point);
  };
  const bool nearest = interpolation_ == Interpolation::kNearest;
  const double right_weight = nearest ? (b.t > 0.5 ? 1.0 : 0.0) : b.t;
  for (const auto& [point, weight] :
       {std::pair{b.left, 1.0 - right_weight}, std::pair{b.right, right_weight}}) {
    const uint32_t combination = input(point);
    if (combination != PolicyTable::kInfeasible) corners_.push_back({weight, combination});
    if (b.left == b.right) break;
  }
  return true;
}

bool PolicyController::Rollout(int k, std::span<const double> x, StageEvaluator& evaluator,
                               bool* lands, double* cost) {
  const int64_t fallbacks = fallbacks_;  // the rollout's own fallbacks are not the run's
  std::copy(x.begin(), x.end(), rollout_x_.begin());
  double total = 0.0;
  bool ok = true;
  for (int j = k; j < problem_.num_stages && ok; ++j) {
    ok = DecideByPolicy(problem_.StageAt(j), rollout_x_, evaluator, rollout_u_);
    if (!ok) break;
    const StageEvaluation& e = evaluator.EvaluateOne(j, rollout_x_, rollout_u_);
    ok = e.feasible[0] != 0;
    total += e.cost[0];
    for (std::size_t i = 0; i < rollout_x_.size(); ++i) rollout_x_[i] = e.x_next[i][0];
  }
  fallbacks_ = fallbacks;
  if (!ok) return false;
  total += final_stages_.TerminalCostAt(rollout_x_.data());
  if (!std::isfinite(total)) return false;
  *lands = final_stages_.BoxDistance(rollout_x_.data()) <= 0.0;
  *cost = final_stages_.cost_sign() * total;
  return true;
}

bool PolicyController::Decide(const Stage& stage, std::span<const double> x,
                              StageEvaluator& evaluator, std::span<double> u) {
  if (!final_stages_.Applies(stage.k)) return DecideByPolicy(stage, x, evaluator, u);
  // The last stages: the policy's own path where it lands in the box and no sequence of grid
  // inputs does better (its interpolated inputs may lie between the grid's), else the best
  // sequence of grid inputs.
  bool policy_lands = false;
  double policy_cost = 0.0;
  const bool policy_ok = Rollout(stage.k, x, evaluator, &policy_lands, &policy_cost);
  const FinalStagesSearch::Choice exact = final_stages_.Decide(stage.k, x, evaluator, exact_u_);
  if (policy_ok && policy_lands && (!exact.lands || policy_cost <= exact.cost)) {
    return DecideByPolicy(stage, x, evaluator, u);
  }
  if (!exact.feasible) return DecideByPolicy(stage, x, evaluator, u);
  if (!exact.lands) ++fallbacks_;
  std::copy(exact_u_.begin(), exact_u_.end(), u.begin());
  return true;
}

bool PolicyController::DecideByPolicy(const Stage& stage, std::span<const double> x,
                                      StageEvaluator& evaluator, std::span<double> u) {
  const int m = problem_.inputs.dims();
  corners_.clear();
  if (lines_ == nullptr) {
    if (!GridCorners(stage.k, x)) return false;
  } else if (!LineCorners(stage.k, x[0])) {
    // The state drifted outside the lines (the interpolated input of the stage before fell
    // short): the input of the nearer line is the one that pushes hardest back toward them.
    const LineStage s = LineStage::At(*lines_, stage.k);
    const uint32_t combination = x[0] < s.lower ? s.lower_input : s.upper_input;
    if (combination == PolicyTable::kInfeasible) return false;
    problem_.inputs.CombinationValues(combination, u.data());
    ++fallbacks_;
    return true;
  }
  if (corners_.empty()) return false;
  std::stable_sort(corners_.begin(), corners_.end(),
                   [](const Corner& a, const Corner& b) { return a.weight > b.weight; });

  double total_weight = 0.0;
  for (const Corner& c : corners_) total_weight += c.weight;
  std::fill(u.begin(), u.end(), 0.0);
  for (const Corner& c : corners_) {
    problem_.inputs.CombinationValues(c.combination, values_.data());
    for (int j = 0; j < m; ++j) {
      const Input& in = problem_.inputs.input(j);
      if (in.discrete || interpolation_ == Interpolation::kNearest || total_weight <= 0.0) continue;
      u[static_cast<std::size_t>(j)] +=
          c.weight / total_weight * values_[static_cast<std::size_t>(j)];
    }
  }
  // Discrete inputs (and every input with nearest neighbour) come from the heaviest corner.
  problem_.inputs.CombinationValues(corners_.front().combination, values_.data());
  for (int j = 0; j < m; ++j) {
    if (problem_.inputs.input(j).discrete || interpolation_ == Interpolation::kNearest ||
        total_weight <= 0.0) {
      u[static_cast<std::size_t>(j)] = values_[static_cast<std::size_t>(j)];
    }
  }
  if (evaluator.EvaluateOne(stage.k, x, u).feasible[0]) return true;

  // The interpolated input breaks a limit (the cell straddles a switch of the policy): take the
  // input of the heaviest corner whose input is feasible here.
  for (const Corner& c : corners_) {
    problem_.inputs.CombinationValues(c.combination, values_.data());
    if (evaluator.EvaluateOne(stage.k, x, values_).feasible[0]) {
      std::copy(values_.begin(), values_.end(), u.begin());
      ++fallbacks_;
      return true;
    }
  }
  return false;
}

ReoptimizingController::ReoptimizingController(const Problem& problem,
                                               std::shared_ptr<const Problem> minimized,
                                               const Options& options,
                                               std::shared_ptr<StageRows> rows,
                                               std::shared_ptr<const BoundaryLines> lines)
    : problem_(problem),
      minimized_(std::move(minimized)),
      rows_(std::move(rows)),
      lines_(std::move(lines)),
      cost_sign_(options.maximize ? -1.0 : 1.0),
      signed_costs_(cost_sign_ < 0.0 ? static_cast<std::size_t>(problem.inputs.num_combinations())
                                     : 0),
      minimizer_(minimized_ ? *minimized_ : problem, options),
      final_stages_(problem, options.exact_final_stages, cost_sign_) {}

bool ReoptimizingController::Decide(const Stage& stage, std::span<const double> x,
                                    StageEvaluator& evaluator, std::span<double> u) {
  const int k = stage.k;
  if (final_stages_.Applies(k)) {
    // The last stages by exact enumeration; since the regular choice is one of the sequences it
    // enumerates, this is never worse, and lands in the box whenever some sequence does.
    const FinalStagesSearch::Choice exact = final_stages_.Decide(k, x, evaluator, u);
    if (exact.feasible && !exact.lands) ++fallbacks_;
    return exact.feasible;
  }
  const StageEvaluation& e = evaluator.EvaluateGrid(k, x, /*with_signals=*/false);
  const bool use_line = lines_ != nullptr && k + 1 < problem_.num_stages;
  if (use_line) next_line_ = LineStage::At(*lines_, k + 1);
  minimizer_.SetStage(k + 1, rows_->CostToGo(k + 1),
                      rows_->has_level_set() ? rows_->Level(k + 1) : nullptr,
                      use_line ? &next_line_ : nullptr);
  x_next_ptrs_.clear();
  for (const auto& v : e.x_next) x_next_ptrs_.push_back(v.data());
  // The same choice as the backward sweep's at a node (for the level set: the cheapest input
  // whose next V is <= 0, else the one of least V), on the costs the sweep minimized.
  const double* cost = e.cost.data();
  if (cost_sign_ < 0.0) {
    for (int64_t c = 0; c < e.size; ++c) signed_costs_[static_cast<std::size_t>(c)] = -cost[c];
    cost = signed_costs_.data();
  }
  const NodeResult r = minimizer_.Minimize(x_next_ptrs_.data(), cost, e.feasible.data(), 0, e.size);
  if (r.combination != PolicyTable::kInfeasible) {
    if (minimizer_.level_set() && r.level > 0.0) ++fallbacks_;
    problem_.inputs.CombinationValues(r.combination, u.data());
    return true;
  }
  if (lines_ == nullptr) return false;
  // Boundary line: no input reaches between the next lines (the state drifted outside them):
  // take the feasible input whose next state comes closest to them.
  const double lower = lines_->lower[static_cast<std::size_t>(k + 1)];
  const double upper = lines_->upper[static_cast<std::size_t>(k + 1)];
  double best = INFINITY;
  int64_t best_c = -1;
  for (int64_t c = 0; c < e.size; ++c) {
    if (!e.feasible[static_cast<std::size_t>(c)]) continue;
    const double xn = e.x_next[0][static_cast<std::size_t>(c)];
    const double distance = std::max({lower - xn, xn - upper, 0.0});
    if (distance < best) {
      best = distance;
      best_c = c;
    }
  }
  if (best_c < 0) return false;
  ++fallbacks_;
  problem_.inputs.CombinationValues(best_c, u.data());
  return true;
}

}  // namespace dpem::dp::detail
