// A dp::Model written in Python: one call of a Python function per stage and block of (x, u)
// pairs, on numpy arrays (DPM's element-wise convention), so the interpreter's overhead is paid per
// block, not per pair. The solver's threads take the GIL for each call; the interpolation,
// minimization, boundary methods and forward simulation stay in C++.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "dpem/dp/model.hpp"

namespace dpem::python {

namespace py = pybind11;

struct PythonModelSpec {
  // f(x, u, w, stage) -> (x_next, cost[, feasible[, signals]]): x and u are lists of arrays (one
  // per state / input, one value per pair), w the stage's exogenous values, stage a dpem.Stage.
  py::object function;
  // Optional, for the boundary line: g(x_next, u, w, stage) -> x, the states from which each
  // input combination reaches the target x_next (a list of floats); NaN where none does.
  py::object inverse = py::none();
  // Optional, the state-only part (dp::Model::PrepareNodes): nodes(x, w, stage) -> values, a
  // list of num_node_values arrays with one value per state of x (x a list of arrays, one per
  // state, one value per state of the block), called once per stage and block of states; the
  // model reads them as stage.nodes, one array per value with one entry per pair.
  py::object nodes = py::none();
  int num_node_values = 0;
  // Optional, for one-state models whose next state at a stage is x + increment(u) (an SOC with
  // a constant battery; dp::Model::StateIncrement): increment(u, w, stage) -> (increment, cost[,
  // feasible]) over the stage's input combinations (u a list of arrays, one per input), or None
  // where the shift does not hold at that stage. The backward sweep then asks it once per stage
  // instead of calling the model for every block of pairs.
  py::object increment = py::none();
  // Optional terminal cost G(x) over arrays of final states, added to the cost of the last stage
  // at the continuous next state (vectorized, where the C++ interface takes one state per call).
  py::object terminal = py::none();
  // With the level set the terminal cost is taken where the next state is projected onto the grid
  // (as the solver does for a C++ terminal cost).
  bool project_terminal = false;
  std::vector<double> grid_lo, grid_hi;

  std::vector<std::string> state_names, input_names, signal_names;
  int num_stages = 0;
  // dpem.Stage(k, h, time, num_stages, signals, size, groups, group_size) and the problem's
  // exogenous-values type, called with one tuple of floats.
  py::object stage_type;
  py::object exogenous_type;
};

class PythonModel final : public dp::Model {
 public:
  explicit PythonModel(PythonModelSpec spec);
  // The Python objects are released with the GIL held, whichever thread drops the last reference.
  ~PythonModel() override;

  int num_states() const override { return static_cast<int>(spec_.state_names.size()); }
  int num_inputs() const override { return static_cast<int>(spec_.input_names.size()); }
  std::vector<std::string> signal_names() const override { return spec_.signal_names; }
  int num_node_values() const override { return spec_.nodes.is_none() ? 0 : spec_.num_node_values; }
  void PrepareNodes(const dp::Stage& stage, const dp::StateSet& states,
                    double* node_values) const override;
  void Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const override;
  bool InverseState(const dp::Stage& stage, const dp::InputSet& inputs, const double* stage_values,
                    const double* x_next, double* const* x) const override;
  bool StateIncrement(const dp::Stage& stage, const dp::InputSet& inputs,
                      const double* stage_values, double* increment, double* cost,
                      uint8_t* feasible) const override;

  // G(x) at n final states (x[i][p] is state i of point p) into g, e.g. the terminal cost the
  // forward run's last stage included; 0 without a terminal function. Needs the GIL.
  void TerminalCosts(const double* const* x, int64_t n, double* g) const;
  bool has_terminal() const { return !spec_.terminal.is_none(); }

 private:
  py::object StageObject(const dp::Stage& stage, bool signals, int64_t size, int64_t groups,
                         int64_t group_size) const;
  py::object Exogenous(const dp::Stage& stage) const;

  PythonModelSpec spec_;
  std::vector<std::string> node_value_names_;  // for the errors
};

}  // namespace dpem::python
