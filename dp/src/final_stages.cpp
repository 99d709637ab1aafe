#include "detail/final_stages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/pair_rules.hpp"

namespace dpem::dp::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Pairs one search may evaluate: nu + nu^2 + ... + nu^L.
constexpr double kPairBudget = 2e7;

bool HasFinalBox(const Problem& p) { return p.final_lower.size() > 0 || p.final_upper.size() > 0; }

}  // namespace

FinalStagesSearch::FinalStagesSearch(const Problem& problem, int requested, double cost_sign)
    : problem_(problem),
      num_stages_(problem.num_stages),
      dims_(problem.grid.dims()),
      cost_sign_(cost_sign),
      scale_(static_cast<std::size_t>(dims_)),
      terminal_cost_(problem) {
  if (!HasFinalBox(problem)) return;
  const double nu = static_cast<double>(problem.inputs.num_combinations());
  double pairs = 0.0, power = 1.0;
  for (int l = 1; l <= std::min(requested, num_stages_); ++l) {
    power *= nu;
    pairs += power;
    if (pairs > kPairBudget) break;
    stages_ = l;
  }
  for (int i = 0; i < dims_; ++i) {
    scale_[static_cast<std::size_t>(i)] = OffGridScale(problem.grid.axis(i));
  }
  const auto n = static_cast<std::size_t>(problem.inputs.num_combinations());
  levels_.resize(static_cast<std::size_t>(stages_));
  for (Level& level : levels_) {
    level.x_next.assign(static_cast<std::size_t>(dims_), std::vector<double>(n));
    level.cost.resize(n);
    level.feasible.resize(n);
    level.next.resize(static_cast<std::size_t>(dims_));
  }
}

double FinalStagesSearch::BoxDistance(const double* x) const {
  const double tol = problem_.bound_tolerance;
  double d = -kInf;
  for (int i = 0; i < dims_; ++i) {
    const double lo = problem_.FinalLower(i) - tol;
    const double hi = problem_.FinalUpper(i) + tol;
    d = std::max(d, std::max(lo - x[i], x[i] - hi) * scale_[static_cast<std::size_t>(i)]);
  }
  return d;
}

bool FinalStagesSearch::Better(const Outcome& a, const Outcome& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.lands != b.lands) return a.lands;
  if (a.lands) return a.cost < b.cost;
  return a.distance < b.distance || (a.distance == b.distance && a.cost < b.cost);
}

FinalStagesSearch::Outcome FinalStagesSearch::Search(int k, const double* x,
                                                     StageEvaluator& evaluator) {
  const std::span<const double> state(x, static_cast<std::size_t>(dims_));
  const StageEvaluation& e = evaluator.EvaluateGrid(k, state, /*with_signals=*/false);
  Level& level = levels_[static_cast<std::size_t>(k - (num_stages_ - stages_))];
  for (int i = 0; i < dims_; ++i) {
    std::copy(e.x_next[static_cast<std::size_t>(i)].begin(),
              e.x_next[static_cast<std::size_t>(i)].end(),
              level.x_next[static_cast<std::size_t>(i)].begin());
  }
  std::copy(e.cost.begin(), e.cost.end(), level.cost.begin());
  std::copy(e.feasible.begin(), e.feasible.end(), level.feasible.begin());
  const int64_t size = e.size;

  Outcome best;
  std::vector<double>& next = level.next;
  for (int64_t c = 0; c < size; ++c) {
    const auto cs = static_cast<std::size_t>(c);
    if (!level.feasible[cs]) continue;
    for (int i = 0; i < dims_; ++i) {
      next[static_cast<std::size_t>(i)] = level.x_next[static_cast<std::size_t>(i)][cs];
    }
    Outcome o;
    if (k + 1 == num_stages_) {
      const double terminal = TerminalCostAt(next.data());
      if (!std::isfinite(terminal)) continue;
      o.feasible = true;
      o.distance = BoxDistance(next.data());
      o.lands = o.distance <= 0.0;
      o.cost = cost_sign_ * (level.cost[cs] + terminal);
    } else {
      o = Search(k + 1, next.data(), evaluator);
      if (!o.feasible) continue;
      o.cost += cost_sign_ * level.cost[cs];
    }
    o.first = c;
    if (best.first < 0 || Better(o, best)) best = o;
  }
  return best;
}

FinalStagesSearch::Choice FinalStagesSearch::Decide(int k, std::span<const double> x,
                                                    StageEvaluator& evaluator,
                                                    std::span<double> u) {
  const Outcome best = Search(k, x.data(), evaluator);
  if (best.feasible) problem_.inputs.CombinationValues(best.first, u.data());
  return {best.feasible, best.lands, best.cost};
}

}  // namespace dpem::dp::detail
