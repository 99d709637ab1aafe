// The optimal control problem, in the form of Guzzella & Sciarretta's Appendix III:
//
//   minimize  J = G_N(x_N) + sum_{k=0}^{N-1} g_k(x_k, u_k, w_k)
//   subject to x_k+1 = f_k(x_k, u_k, w_k), x_k in X_k, u_k in U_k(x_k), x_N in X_final.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "dpem/dp/input_grid.hpp"
#include "dpem/dp/model.hpp"
#include "dpem/dp/state_grid.hpp"

namespace dpem::dp {

// Row k holds the exogenous values w_k, contiguous so that a model reads them as w[0 .. n_w).
using ExogenousTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Problem {
  std::shared_ptr<const Model> model;
  StateGrid grid;
  InputGrid inputs;

  int num_stages = 0;  // N
  double h = 1.0;      // step length (s)

  // Exogenous values: row k holds w_k (cycle speed, acceleration, gear, ...). May have no columns;
  // otherwise it has num_stages rows.
  ExogenousTable exogenous;
  std::vector<std::string> exogenous_names;

  // Optional per-stage state bounds X_k: (num_stages + 1) x dims matrices, row k for stage k.
  // Empty means the grid limits. A node outside the bounds of its stage is infeasible, and so is a
  // next state outside the bounds of the next stage.
  Eigen::MatrixXd state_lower;
  Eigen::MatrixXd state_upper;

  // Optional per-stage input bounds U_k: num_stages x inputs matrices, row k for stage k (-inf or
  // +inf where an input is unbounded). Empty means the input grid. An input combination outside
  // the bounds of its stage is infeasible there, in the backward sweep and in every forward run
  // (every controller is held to them), within bound_tolerance.
  Eigen::MatrixXd input_lower;
  Eigen::MatrixXd input_upper;

  // Terminal cost G_N: a function of the final state, or a table with one value per grid node
  // (interpolated like the cost-to-go). Neither set means G_N = 0.
  std::function<double(std::span<const double> x)> terminal_cost;
  Eigen::VectorXd terminal_cost_table;

  // The final box X_final = [final_lower, final_upper] (dims entries each); empty means the grid.
  // At the last stage it is checked on the continuous next state, not on grid nodes.
  Eigen::VectorXd final_lower;
  Eigen::VectorXd final_upper;

  // The initial state x0 (continuous: it need not be a grid node, but must lie on the grid).
  Eigen::VectorXd initial_state;

  // Absolute tolerance of the per-stage bounds and the final box, which absorbs rounding in
  // dynamics that land exactly on a bound.
  double bound_tolerance = 1e-9;

  // Describes the first inconsistency (naming the field), or returns "" when the problem is sound.
  std::string Validate() const;

  int num_exogenous() const { return static_cast<int>(exogenous.cols()); }
  Stage StageAt(int k) const;
  // Lower and upper bound of state i at stage k (the grid limits where no bounds are given).
  double LowerBound(int k, int i) const;
  double UpperBound(int k, int i) const;
  double FinalLower(int i) const;
  double FinalUpper(int i) const;
  bool has_input_bounds() const { return input_lower.size() > 0 || input_upper.size() > 0; }
  // Whether input combination i of the arrays u[j][i] (one per input) keeps the input bounds of
  // stage k.
  bool InputAllowed(int k, const double* const* u, int64_t i) const;
};

}  // namespace dpem::dp
