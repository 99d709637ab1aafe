// The DP solution as controllers for the forward simulator: the stored policy interpolated at the
// continuous state, or one stage re-optimized against the stored cost-to-go (and level set).
#pragma once

#include <memory>
#include <vector>

#include "detail/final_stages.hpp"
#include "detail/interpolator.hpp"
#include "detail/line_stage.hpp"
#include "detail/node_minimizer.hpp"
#include "detail/stage_rows.hpp"
#include "dpem/dp/simulate.hpp"
#include "dpem/dp/solution.hpp"

namespace dpem::dp::detail {

class PolicyController final : public Controller {
 public:
  // `lines` (boundary line only) makes the lines interpolation nodes of the policy, as they are of
  // the cost-to-go. Of `options` it uses the interpolation, exact_final_stages and maximize.
  // `rows` gives the policy.
  PolicyController(const Problem& problem, std::shared_ptr<StageRows> rows, const Options& options,
                   std::shared_ptr<const BoundaryLines> lines);
  std::string name() const override { return "dp"; }
  void Reset(const Problem&) override { fallbacks_ = 0; }
  bool Decide(const Stage& stage, std::span<const double> x, StageEvaluator& evaluator,
              std::span<double> u) override;
  int64_t fallbacks() const { return fallbacks_; }
  const StageRows& rows() const { return *rows_; }

 private:
  struct Corner {
    double weight;
    uint32_t combination;
  };
  // The policy's input at x (interpolated between the corners, with the fallbacks).
  bool DecideByPolicy(const Stage& stage, std::span<const double> x, StageEvaluator& evaluator,
                      std::span<double> u);
  // The policy followed from stage k at x to the end: whether it lands in the final box, and its
  // cost (times the search's cost sign); false when it fails on the way.
  bool Rollout(int k, std::span<const double> x, StageEvaluator& evaluator, bool* lands,
               double* cost);
  // The feasible corners around x with their weights; false when x lies off the grid.
  bool GridCorners(int k, std::span<const double> x);
  // The same between the boundary lines; false when x lies outside them.
  bool LineCorners(int k, double x);

  const Problem& problem_;
  std::shared_ptr<StageRows> rows_;
  Interpolation interpolation_;
  std::shared_ptr<const BoundaryLines> lines_;
  Interpolator locator_;
  FinalStagesSearch final_stages_;
  std::vector<int> cell_;
  std::vector<double> t_;
  std::vector<Corner> corners_;
  std::vector<double> values_;
  std::vector<double> rollout_x_, rollout_u_, exact_u_;
  int64_t fallbacks_ = 0;
};

class ReoptimizingController final : public Controller {
 public:
  // `rows` gives the stored cost-to-go and, for the level set, V. `lines` (boundary line) is
  // null for the other methods. `minimized` is the problem's minimization form
  // (detail::MinimizationForm), or null; the stored tables are those of the form.
  ReoptimizingController(const Problem& problem, std::shared_ptr<const Problem> minimized,
                         const Options& options, std::shared_ptr<StageRows> rows,
                         std::shared_ptr<const BoundaryLines> lines);
  std::string name() const override { return "dp"; }
  void Reset(const Problem&) override { fallbacks_ = 0; }
  bool Decide(const Stage& stage, std::span<const double> x, StageEvaluator& evaluator,
              std::span<double> u) override;
  int64_t fallbacks() const { return fallbacks_; }
  const StageRows& rows() const { return *rows_; }

 private:
  const Problem& problem_;
  std::shared_ptr<const Problem> minimized_;  // kept alive for the minimizer
  std::shared_ptr<StageRows> rows_;
  std::shared_ptr<const BoundaryLines> lines_;
  double cost_sign_;                  // -1 to maximize: the evaluator's costs are rewards
  std::vector<double> signed_costs_;  // the evaluator's costs times cost_sign_
  NodeMinimizer minimizer_;
  FinalStagesSearch final_stages_;
  LineStage next_line_;
  std::vector<const double*> x_next_ptrs_;
  int64_t fallbacks_ = 0;
};

}  // namespace dpem::dp::detail
