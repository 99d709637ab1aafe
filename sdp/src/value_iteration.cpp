#include "dpem/sdp/value_iteration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "detail/bellman.hpp"
#include "detail/solve_common.hpp"
#include "detail/value_iteration_loop.hpp"

namespace dpem::sdp {

namespace detail {

std::string CheckInput(const FactoredMdp& mdp, const SolverOptions& options) {
  std::string bad = options.Validate();
  if (!bad.empty()) return bad;
  bad = mdp.Validate();
  if (!bad.empty()) return bad;
  if (options.initial_values.size() > 0 && options.initial_values.size() != mdp.num_states()) {
    std::ostringstream e;
    e << "SolverOptions.initial_values: expected " << mdp.num_states() << " values, got "
      << options.initial_values.size();
    return e.str();
  }
  if (options.reference_state >= mdp.num_states()) {
    std::ostringstream e;
    e << "SolverOptions.reference_state: " << options.reference_state << " is not a state (0.."
      << mdp.num_states() - 1 << ")";
    return e.str();
  }
  return "";
}

void SetMaxIterationsMessage(const SolverOptions& options, bool discounted, MdpSolution* solution,
                             double* average) {
  const IterationRecord& last = solution->history.back();
  std::ostringstream m;
  m << "the error bound " << last.upper - last.lower << " is still above 2 x tolerance "
    << options.tolerance << " after " << options.max_iterations << " iterations";
  solution->message = m.str();
  if (!discounted) *average = 0.5 * (last.lower + last.upper);
}

void SetGreedyPolicy(const FactoredMdp& mdp, int threads, MdpSolution* solution) {
  const int64_t n = mdp.num_states();
  Eigen::VectorXd expected(n), out(n);
  solution->policy.assign(static_cast<std::size_t>(n), 0);
  Expectation(mdp, solution->values.data(), expected.data(), threads);
  Greedy(mdp, Gamma(mdp), expected.data(), out.data(), solution->policy.data(), nullptr, 0.0,
         threads);
}

}  // namespace detail

namespace {

// The native backend: J and T J as Eigen vectors, the sweep through bellman.hpp, and the greedy
// actions of consecutive sweeps compared for the policy changes.
class NativeBackend {
 public:
  NativeBackend(const FactoredMdp& mdp, const SolverOptions& options, int threads)
      : mdp_(mdp),
        threads_(threads),
        gamma_(detail::Gamma(mdp)),
        values_(detail::StartValues(mdp, options)),
        expected_(mdp.num_states()),
        next_(mdp.num_states()),
        best_(static_cast<std::size_t>(mdp.num_states()), -1),
        previous_(best_) {}

  detail::SweepBounds Sweep(int iteration) {
    detail::Expectation(mdp_, values_.data(), expected_.data(), threads_);
    detail::Greedy(mdp_, gamma_, expected_.data(), next_.data(), best_.data(), nullptr, 0.0,
                   threads_);
    detail::SweepBounds b;
    b.lo = std::numeric_limits<double>::infinity();
    b.hi = -b.lo;
    int64_t changed = 0;
    for (int64_t i = 0; i < mdp_.num_states(); ++i) {
      const double d = next_(i) - values_(i);
      b.lo = std::min(b.lo, d);
      b.hi = std::max(b.hi, d);
      changed += best_[static_cast<std::size_t>(i)] != previous_[static_cast<std::size_t>(i)];
    }
    b.policy_changes = iteration > 1 ? changed : -1;
    std::swap(best_, previous_);
    return b;
  }
  void Accept() { values_.swap(next_); }
  void Add(double c) { values_.array() += c; }
  void Relax(double relaxation) { values_ += relaxation * (next_ - values_); }
  void Pin(int64_t state) {
    const double pin = values_(state);
    values_.array() -= pin;
  }
  Eigen::VectorXd& values() { return values_; }

 private:
  const FactoredMdp& mdp_;
  const int threads_;
  const double gamma_;
  // All workspace once; the sweep allocates nothing.
  Eigen::VectorXd values_, expected_, next_;
  std::vector<int64_t> best_, previous_;
};

MdpSolution ValueIterationNative(const FactoredMdp& mdp, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MdpSolution sol;
  sol.method = "value iteration";
  const int threads = detail::ResolveThreads(options.num_threads);
  sol.num_threads = threads;
  NativeBackend backend(mdp, options, threads);
  detail::RunValueIteration(mdp, options, start, backend, &sol);
  sol.values = std::move(backend.values());
  detail::SetGreedyPolicy(mdp, threads, &sol);
  sol.seconds = detail::SecondsSince(start);
  return sol;
}

}  // namespace

MdpSolution ValueIteration(const FactoredMdp& mdp, const SolverOptions& options) {
  const std::string bad = detail::CheckInput(mdp, options);
  if (!bad.empty()) {
    MdpSolution sol;
    sol.method = "value iteration";
    sol.status = Status::kInvalidInput;
    sol.message = bad;
    return sol;
  }
  if (options.backend == ValueIterationBackend::kGraphBlas) {
    return detail::ValueIterationGraphBlas(mdp, options);
  }
  return ValueIterationNative(mdp, options);
}

}  // namespace dpem::sdp
