#include "dpem/dp/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dpem::dp {

namespace {

template <class M>
std::string Shape(const M& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

}  // namespace

std::string Problem::Validate() const {
  std::ostringstream e;
  if (!model) return "Problem.model: no model given";
  if (grid.dims() < 1) return "Problem.grid: at least one state axis is needed";
  if (inputs.dims() < 1) return "Problem.inputs: at least one input is needed";
  if (model->num_states() != grid.dims()) {
    e << "Problem.grid: the model has " << model->num_states() << " states but the grid "
      << grid.dims() << " axes";
    return e.str();
  }
  if (model->num_inputs() != inputs.dims()) {
    e << "Problem.inputs: the model has " << model->num_inputs() << " inputs but " << inputs.dims()
      << " are given";
    return e.str();
  }
  if (num_stages < 1) {
    e << "Problem.num_stages: must be at least 1, got " << num_stages;
    return e.str();
  }
  if (!(h > 0.0) || !std::isfinite(h)) {
    e << "Problem.h: the step must be positive and finite, got " << h;
    return e.str();
  }
  if (exogenous.cols() > 0 && exogenous.rows() != num_stages) {
    e << "Problem.exogenous: expected " << num_stages << " rows (one per stage), got "
      << Shape(exogenous);
    return e.str();
  }
  if (!exogenous_names.empty() &&
      static_cast<Eigen::Index>(exogenous_names.size()) != exogenous.cols()) {
    e << "Problem.exogenous_names: " << exogenous_names.size() << " names for " << exogenous.cols()
      << " columns";
    return e.str();
  }
  const Eigen::Index n = grid.dims();
  for (const auto* bound : {&state_lower, &state_upper}) {
    if (bound->size() == 0) continue;
    if (bound->rows() != num_stages + 1 || bound->cols() != n) {
      e << (bound == &state_lower ? "Problem.state_lower" : "Problem.state_upper") << ": expected "
        << num_stages + 1 << " x " << n << " (stages 0..N by states), got " << Shape(*bound);
      return e.str();
    }
    if (bound->hasNaN()) {
      return std::string(bound == &state_lower ? "Problem.state_lower" : "Problem.state_upper") +
             ": contains NaN";
    }
  }
  if (state_lower.size() > 0 && state_upper.size() > 0) {
    for (Eigen::Index k = 0; k <= num_stages; ++k) {
      for (Eigen::Index i = 0; i < n; ++i) {
        if (state_lower(k, i) > state_upper(k, i)) {
          e << "Problem.state_lower: at stage " << k << " state " << grid.name(static_cast<int>(i))
            << " the lower bound " << state_lower(k, i) << " exceeds the upper bound "
            << state_upper(k, i);
          return e.str();
        }
      }
    }
  }
  const Eigen::Index m = inputs.dims();
  for (const auto* bound : {&input_lower, &input_upper}) {
    const char* field = bound == &input_lower ? "Problem.input_lower" : "Problem.input_upper";
    if (bound->size() == 0) continue;
    if (bound->rows() != num_stages || bound->cols() != m) {
      e << field << ": expected " << num_stages << " x " << m << " (stages 0..N-1 by inputs), got "
        << Shape(*bound);
      return e.str();
    }
    if (bound->hasNaN()) return std::string(field) + ": contains NaN";
  }
  if (input_lower.size() > 0 && input_upper.size() > 0) {
    for (Eigen::Index k = 0; k < num_stages; ++k) {
      for (Eigen::Index j = 0; j < m; ++j) {
        if (input_lower(k, j) > input_upper(k, j)) {
          e << "Problem.input_lower: at stage " << k << " input "
            << inputs.names()[static_cast<std::size_t>(j)] << " the lower bound "
            << input_lower(k, j) << " exceeds the upper bound " << input_upper(k, j);
          return e.str();
        }
      }
    }
  }
  if (terminal_cost && terminal_cost_table.size() > 0) {
    return "Problem.terminal_cost: give either a function or a table, not both";
  }
  if (terminal_cost_table.size() > 0 && terminal_cost_table.size() != grid.num_nodes()) {
    e << "Problem.terminal_cost_table: expected " << grid.num_nodes()
      << " values (one per node), got " << terminal_cost_table.size();
    return e.str();
  }
  if (final_lower.size() != 0 && final_lower.size() != n) {
    e << "Problem.final_lower: expected " << n << " values, got " << final_lower.size();
    return e.str();
  }
  if (final_upper.size() != 0 && final_upper.size() != n) {
    e << "Problem.final_upper: expected " << n << " values, got " << final_upper.size();
    return e.str();
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const int ii = static_cast<int>(i);
    if (std::isnan(FinalLower(ii)) || std::isnan(FinalUpper(ii)) ||
        FinalLower(ii) > FinalUpper(ii)) {
      e << "Problem.final_lower: the final box of state " << grid.name(ii) << " is ["
        << FinalLower(ii) << ", " << FinalUpper(ii) << "], expected lower <= upper";
      return e.str();
    }
  }
  if (initial_state.size() != n) {
    e << "Problem.initial_state: expected " << n << " values, got " << initial_state.size();
    return e.str();
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const int ii = static_cast<int>(i);
    const Axis& a = grid.axis(ii);
    int cell;
    double t;
    if (!a.Locate(initial_state(i), &cell, &t)) {
      e << "Problem.initial_state: " << grid.name(ii) << " = " << initial_state(i)
        << " lies outside its grid [" << a.lo() << ", " << a.hi() << "]";
      return e.str();
    }
    if (a.is_discrete() && t != 0.0 && t != 1.0) {
      e << "Problem.initial_state: " << grid.name(ii) << " = " << initial_state(i)
        << " is not one of the labels of this discrete state";
      return e.str();
    }
  }
  if (!(bound_tolerance >= 0.0) || !std::isfinite(bound_tolerance)) {
    e << "Problem.bound_tolerance: must be finite and >= 0, got " << bound_tolerance;
    return e.str();
  }
  return "";
}

Stage Problem::StageAt(int k) const {
  Stage s;
  s.k = k;
  s.h = h;
  s.time = k * h;
  s.num_exogenous = num_exogenous();
  s.w = s.num_exogenous > 0 ? exogenous.data() + static_cast<Eigen::Index>(k) * exogenous.cols()
                            : nullptr;
  return s;
}

double Problem::LowerBound(int k, int i) const {
  const double grid_lo = grid.axis(i).lo();
  return state_lower.size() > 0 ? std::max(grid_lo, state_lower(k, i)) : grid_lo;
}

double Problem::UpperBound(int k, int i) const {
  const double grid_hi = grid.axis(i).hi();
  return state_upper.size() > 0 ? std::min(grid_hi, state_upper(k, i)) : grid_hi;
}

bool Problem::InputAllowed(int k, const double* const* u, int64_t i) const {
  const double tol = bound_tolerance;
  for (int j = 0; j < inputs.dims(); ++j) {
    if (input_lower.size() > 0 && !(u[j][i] >= input_lower(k, j) - tol)) return false;
    if (input_upper.size() > 0 && !(u[j][i] <= input_upper(k, j) + tol)) return false;
  }
  return true;
}

double Problem::FinalLower(int i) const {
  return final_lower.size() > 0 ? final_lower(i) : -std::numeric_limits<double>::infinity();
}

double Problem::FinalUpper(int i) const {
  return final_upper.size() > 0 ? final_upper(i) : std::numeric_limits<double>::infinity();
}

}  // namespace dpem::dp
