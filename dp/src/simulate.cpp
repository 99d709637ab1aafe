#include "dpem/dp/simulate.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "detail/terminal_cost.hpp"

namespace dpem::dp {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string FormatVector(std::span<const double> v) {
  std::ostringstream s;
  s.precision(10);
  s << "(";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << ")";
  return s.str();
}

}  // namespace

StageEvaluator::StageEvaluator(const Problem& problem) : problem_(problem) {
  const int m = problem.inputs.dims();
  const int64_t nu = problem.inputs.num_combinations();
  grid_inputs_.assign(static_cast<std::size_t>(m),
                      std::vector<double>(static_cast<std::size_t>(nu)));
  std::vector<double> u(static_cast<std::size_t>(m));
  for (int64_t c = 0; c < nu; ++c) {
    problem.inputs.CombinationValues(c, u.data());
    for (int j = 0; j < m; ++j) {
      grid_inputs_[static_cast<std::size_t>(j)][static_cast<std::size_t>(c)] =
          u[static_cast<std::size_t>(j)];
    }
  }
  for (auto& g : grid_inputs_) grid_input_ptrs_.push_back(g.data());
}

const StageEvaluation& StageEvaluator::EvaluateGrid(int k, std::span<const double> x,
                                                    bool with_signals) {
  InputSet set{problem_.inputs.num_combinations(), grid_input_ptrs_.data()};
  Run(k, x, set, true, with_signals);
  return result_;
}

const StageEvaluation& StageEvaluator::Evaluate(int k, std::span<const double> x,
                                                const InputSet& inputs) {
  Run(k, x, inputs, false, true);
  return result_;
}

const StageEvaluation& StageEvaluator::EvaluateOne(int k, std::span<const double> x,
                                                   std::span<const double> u) {
  one_ptrs_.clear();
  for (const double& v : u) one_ptrs_.push_back(&v);
  Run(k, x, InputSet{1, one_ptrs_.data()}, false, true);
  return result_;
}

void StageEvaluator::Run(int k, std::span<const double> x, const InputSet& inputs, bool grid,
                         bool with_signals) {
  const Model& model = *problem_.model;
  const int n = problem_.grid.dims();
  const int m = problem_.inputs.dims();
  const int num_signals = static_cast<int>(model.signal_names().size());
  const int num_values = model.num_stage_values();
  const int64_t size = inputs.size;
  const auto sz = static_cast<std::size_t>(size);
  const Stage stage = problem_.StageAt(k);

  if (num_values > 0) {
    if (!grid || prepared_grid_stage_ != k) {
      stage_values_.resize(static_cast<std::size_t>(num_values) * sz);
      model.PrepareStage(stage, inputs, stage_values_.data());
      prepared_grid_stage_ = grid ? k : -1;
    }
  }
  x_.resize(static_cast<std::size_t>(n));
  u_.resize(static_cast<std::size_t>(m));
  x_ptrs_.clear();
  u_ptrs_.clear();
  x_next_ptrs_.clear();
  signal_ptrs_.clear();
  for (int i = 0; i < n; ++i) {
    x_[static_cast<std::size_t>(i)].assign(sz, x[static_cast<std::size_t>(i)]);
    x_ptrs_.push_back(x_[static_cast<std::size_t>(i)].data());
  }
  for (int j = 0; j < m; ++j) {
    u_[static_cast<std::size_t>(j)].assign(inputs.u[j], inputs.u[j] + size);
    u_ptrs_.push_back(u_[static_cast<std::size_t>(j)].data());
  }
  const int num_node_values = size > 0 ? model.num_node_values() : 0;
  if (num_node_values > 0) {
    node_values_.resize(static_cast<std::size_t>(num_node_values));
    model.PrepareNodes(stage, StateSet{1, x_ptrs_.data()}, node_values_.data());
  }
  input_index_.resize(sz);
  for (int64_t i = 0; i < size; ++i)
    input_index_[static_cast<std::size_t>(i)] = static_cast<int32_t>(i);

  result_.size = size;
  result_.x_next.resize(static_cast<std::size_t>(n));
  for (auto& v : result_.x_next) {
    v.assign(sz, kNaN);
    x_next_ptrs_.push_back(v.data());
  }
  result_.cost.assign(sz, kNaN);
  result_.feasible.assign(sz, 1);
  result_.signals.resize(static_cast<std::size_t>(num_signals));
  for (auto& v : result_.signals) {
    v.assign(sz, kNaN);
    signal_ptrs_.push_back(v.data());
  }

  PairSet set;
  set.size = size;
  set.num_set_states = 1;
  set.num_set_inputs = size;
  set.x = x_ptrs_.data();
  set.u = u_ptrs_.data();
  set.input_index = input_index_.data();
  set.stage_values = stage_values_.data();
  set.stage_values_stride = size;
  set.node_values = num_node_values > 0 ? node_values_.data() : nullptr;
  set.node_values_stride = 1;
  set.x_next = x_next_ptrs_.data();
  set.cost = result_.cost.data();
  set.feasible = result_.feasible.data();
  set.signals = num_signals > 0 && with_signals ? signal_ptrs_.data() : nullptr;
  model.Evaluate(stage, set);
  pairs_evaluated_ += size;

  // The feasibility rules: the input bounds of the stage, and the grid limits and per-stage
  // bounds of the next stage.
  const double tol = problem_.bound_tolerance;
  const bool input_bounds = problem_.has_input_bounds();
  for (int64_t p = 0; p < size; ++p) {
    auto& f = result_.feasible[static_cast<std::size_t>(p)];
    if (!std::isfinite(result_.cost[static_cast<std::size_t>(p)])) f = 0;
    if (input_bounds && f && !problem_.InputAllowed(k, u_ptrs_.data(), p)) f = 0;
    for (int i = 0; i < n && f; ++i) {
      const double xi = result_.x_next[static_cast<std::size_t>(i)][static_cast<std::size_t>(p)];
      if (!(xi >= problem_.LowerBound(k + 1, i) - tol &&
            xi <= problem_.UpperBound(k + 1, i) + tol)) {
        f = 0;
      }
    }
  }
}

SimulationResult Simulate(const Problem& problem, Controller& controller) {
  const auto start = std::chrono::steady_clock::now();
  SimulationResult r;
  const std::string invalid = problem.Validate();
  if (!invalid.empty()) {
    r.status = Status::kInvalidInput;
    r.message = invalid;
    return r;
  }
  const int n_stages = problem.num_stages;
  const int n = problem.grid.dims();
  const int m = problem.inputs.dims();
  const std::vector<std::string> signal_names = problem.model->signal_names();
  const int num_signals = static_cast<int>(signal_names.size());

  Trajectory& t = r.trajectory;
  t.state_names = problem.grid.names();
  t.input_names = problem.inputs.names();
  t.signal_names = signal_names;
  t.time = Eigen::VectorXd::LinSpaced(n_stages + 1, 0.0, n_stages * problem.h);
  t.states = Eigen::MatrixXd::Constant(n_stages + 1, n, kNaN);
  t.inputs = Eigen::MatrixXd::Constant(n_stages, m, kNaN);
  t.stage_cost = Eigen::VectorXd::Constant(n_stages, kNaN);
  t.signals = Eigen::MatrixXd::Constant(n_stages, num_signals, kNaN);

  StageEvaluator evaluator(problem);
  controller.Reset(problem);
  std::vector<double> x(problem.initial_state.data(), problem.initial_state.data() + n);
  std::vector<double> u(static_cast<std::size_t>(m), kNaN);
  t.states.row(0) = problem.initial_state.transpose();
  double total = 0.0;

  for (int k = 0; k < n_stages; ++k) {
    const Stage stage = problem.StageAt(k);
    std::fill(u.begin(), u.end(), kNaN);
    const bool decided = controller.Decide(stage, x, evaluator, u);
    std::ostringstream why;
    if (!decided) {
      why << controller.name() << " found no feasible input at stage " << k
          << " (t = " << stage.time << " s) from state " << FormatVector(x);
    } else {
      const StageEvaluation& e = evaluator.EvaluateOne(k, x, u);
      if (!e.feasible[0]) {
        why << controller.name() << " chose input " << FormatVector(u) << " at stage " << k
            << " (t = " << stage.time << " s), which is infeasible from state " << FormatVector(x);
      } else {
        for (int j = 0; j < m; ++j) t.inputs(k, j) = u[static_cast<std::size_t>(j)];
        t.stage_cost(k) = e.cost[0];
        for (int s = 0; s < num_signals; ++s)
          t.signals(k, s) = e.signals[static_cast<std::size_t>(s)][0];
        total += e.cost[0];
        for (int i = 0; i < n; ++i)
          x[static_cast<std::size_t>(i)] = e.x_next[static_cast<std::size_t>(i)][0];
        for (int i = 0; i < n; ++i) t.states(k + 1, i) = x[static_cast<std::size_t>(i)];
        controller.Observe(stage, x);
      }
    }
    if (!why.str().empty()) {
      r.status = Status::kInfeasible;
      r.failed_stage = k;
      r.message = why.str();
      r.cost = kNaN;
      r.pairs_evaluated = evaluator.pairs_evaluated();
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return r;
    }
  }

  const double terminal = detail::TerminalCost(problem)(x.data());
  bool in_box = true;
  for (int i = 0; i < n; ++i) {
    const double xi = x[static_cast<std::size_t>(i)];
    in_box = in_box && xi >= problem.FinalLower(i) - problem.bound_tolerance &&
             xi <= problem.FinalUpper(i) + problem.bound_tolerance;
  }
  r.terminal_cost = terminal;
  r.cost = total + terminal;
  r.final_state_in_box = in_box;
  r.pairs_evaluated = evaluator.pairs_evaluated();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace dpem::dp
