#include "dpem/dp/options.hpp"

#include <cmath>
#include <sstream>

#include "dpem/dp/status.hpp"

namespace dpem::dp {

std::string Options::Validate() const {
  std::ostringstream e;
  if (interpolation != Interpolation::kLinear && interpolation != Interpolation::kNearest) {
    return "Options.interpolation: expected kLinear or kNearest";
  }
  if (forward != ForwardMode::kInterpolatePolicy && forward != ForwardMode::kReoptimize) {
    return "Options.forward: expected kInterpolatePolicy or kReoptimize";
  }
  if (implementation != Implementation::kSet && implementation != Implementation::kScalar) {
    return "Options.implementation: expected kSet or kScalar";
  }
  if (boundary != Boundary::kNone && boundary != Boundary::kLine &&
      boundary != Boundary::kLevelSet) {
    return "Options.boundary: expected kNone, kLine or kLevelSet";
  }
  if (!(line_tolerance > 0.0 && line_tolerance < 1.0)) {
    e << "Options.line_tolerance: expected a fraction of the grid span in (0, 1), got "
      << line_tolerance;
    return e.str();
  }
  if (line_max_iterations < 1) {
    e << "Options.line_max_iterations: expected at least 1, got " << line_max_iterations;
    return e.str();
  }
  if (!(infeasible_cost > 0.0)) {
    e << "Options.infeasible_cost: expected +inf or a positive penalty, got " << infeasible_cost;
    return e.str();
  }
  if (num_threads < 0) {
    e << "Options.num_threads: expected 0 (all cores) or a positive count, got " << num_threads;
    return e.str();
  }
  if (min_pairs_per_thread < 0) {
    e << "Options.min_pairs_per_thread: expected 0 (no limit) or a positive count, got "
      << min_pairs_per_thread;
    return e.str();
  }
  if (block_pairs < 1) {
    e << "Options.block_pairs: expected at least 1, got " << block_pairs;
    return e.str();
  }
  if (final_constraint != FinalConstraint::kContinuous &&
      final_constraint != FinalConstraint::kNodes) {
    return "Options.final_constraint: expected kContinuous or kNodes";
  }
  if (final_constraint == FinalConstraint::kNodes && boundary == Boundary::kLine) {
    return "Options.final_constraint: the boundary line (line) places its lines on the continuous "
           "final box; use final_constraint = continuous with it, or boundary none or levelset "
           "with nodes";
  }
  if (exact_final_stages < 0 || exact_final_stages > 3) {
    e << "Options.exact_final_stages: expected 0 (off) to 3 stages, got " << exact_final_stages;
    return e.str();
  }
  if (!checkpoint.path.empty() && checkpoint.every_stages < 1) {
    e << "Options.checkpoint.every_stages: expected at least 1 stage, got "
      << checkpoint.every_stages;
    return e.str();
  }
  if (checkpoint.resume && checkpoint.path.empty()) {
    return "Options.checkpoint.resume: resuming needs checkpoint.path, the checkpoint file";
  }
  if (!checkpoint.path.empty() && implementation != Implementation::kSet) {
    return "Options.checkpoint: checkpoints are written by the set implementation (kSet), not the "
           "scalar reference";
  }
  if (distribution != nullptr) {
    if (implementation != Implementation::kSet) {
      return "Options.distribution: a solve over several processes runs the set implementation "
             "(set), not the scalar reference";
    }
    if (boundary == Boundary::kLine) {
      return "Options.distribution: the boundary line (line) solves one state, which one process "
             "does; use boundary none or levelset over several processes";
    }
    if (!checkpoint.path.empty()) {
      return "Options.checkpoint: a solve over several processes keeps no checkpoint (each "
             "process holds only its slab of the policy)";
    }
  }
  if (memory_limit_bytes < 0) {
    e << "Options.memory_limit_bytes: expected 0 (automatic) or a positive count, got "
      << memory_limit_bytes;
    return e.str();
  }
  return "";
}

namespace {

template <class E, std::size_t N>
std::span<const Spelling<E>> Of(const Spelling<E> (&table)[N]) {
  return {table, N};
}

// The first spelling of a value in its table.
template <class E>
const char* Written(E v) {
  for (const Spelling<E>& s : Spellings<E>()) {
    if (s.value == v) return s.name;
  }
  return "unknown";
}

}  // namespace

template <>
std::span<const Spelling<Interpolation>> Spellings() {
  static constexpr Spelling<Interpolation> kTable[] = {{"linear", Interpolation::kLinear},
                                                       {"nearest", Interpolation::kNearest}};
  return Of(kTable);
}

template <>
std::span<const Spelling<ForwardMode>> Spellings() {
  static constexpr Spelling<ForwardMode> kTable[] = {
      {"interpolate", ForwardMode::kInterpolatePolicy},
      {"reoptimize", ForwardMode::kReoptimize},
      {"interpolate-policy", ForwardMode::kInterpolatePolicy}};
  return Of(kTable);
}

template <>
std::span<const Spelling<Implementation>> Spellings() {
  static constexpr Spelling<Implementation> kTable[] = {{"set", Implementation::kSet},
                                                        {"scalar", Implementation::kScalar}};
  return Of(kTable);
}

template <>
std::span<const Spelling<Boundary>> Spellings() {
  static constexpr Spelling<Boundary> kTable[] = {
      {"none", Boundary::kNone}, {"line", Boundary::kLine}, {"levelset", Boundary::kLevelSet}};
  return Of(kTable);
}

template <>
std::span<const Spelling<FinalConstraint>> Spellings() {
  static constexpr Spelling<FinalConstraint> kTable[] = {
      {"continuous", FinalConstraint::kContinuous}, {"nodes", FinalConstraint::kNodes}};
  return Of(kTable);
}

const char* ToString(Interpolation v) { return Written(v); }
const char* ToString(ForwardMode v) { return Written(v); }
const char* ToString(Implementation v) { return Written(v); }
const char* ToString(Boundary v) { return Written(v); }
const char* ToString(FinalConstraint v) { return Written(v); }

const char* ToString(Status status) {
  switch (status) {
    case Status::kOptimal:
      return "optimal";
    case Status::kInfeasible:
      return "infeasible";
    case Status::kFinalConstraintViolated:
      return "final_constraint_violated";
    case Status::kInvalidInput:
      return "invalid_input";
    case Status::kTooLarge:
      return "too_large";
  }
  return "unknown";
}

}  // namespace dpem::dp
