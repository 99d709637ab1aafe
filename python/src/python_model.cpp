#include "python_model.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "model_outputs.hpp"

namespace dpem::python {

namespace {

py::array_t<double> Copy(const double* data, int64_t size) {
  py::array_t<double> a(static_cast<py::ssize_t>(size));
  std::memcpy(a.mutable_data(), data, static_cast<std::size_t>(size) * sizeof(double));
  return a;
}

}  // namespace

PythonModel::PythonModel(PythonModelSpec spec) : spec_(std::move(spec)) {
  for (int v = 0; v < spec_.num_node_values; ++v) {
    node_value_names_.push_back("node value " + std::to_string(v));
  }
}

PythonModel::~PythonModel() {
  if (!Py_IsInitialized()) {
    // At interpreter exit the objects are gone with it; releasing them would crash.
    for (py::object* o : {&spec_.function, &spec_.inverse, &spec_.nodes, &spec_.increment,
                          &spec_.terminal, &spec_.stage_type, &spec_.exogenous_type}) {
      o->release();
    }
    return;
  }
  py::gil_scoped_acquire gil;
  spec_.function = py::object();
  spec_.inverse = py::object();
  spec_.nodes = py::object();
  spec_.increment = py::object();
  spec_.terminal = py::object();
  spec_.stage_type = py::object();
  spec_.exogenous_type = py::object();
}

py::object PythonModel::StageObject(const dp::Stage& stage, bool signals, int64_t size,
                                    int64_t groups, int64_t group_size) const {
  return spec_.stage_type(stage.k, stage.h, stage.time, spec_.num_stages, signals, size, groups,
                          group_size);
}

py::object PythonModel::Exogenous(const dp::Stage& stage) const {
  py::tuple values(static_cast<std::size_t>(stage.num_exogenous));
  for (int i = 0; i < stage.num_exogenous; ++i) {
    values[static_cast<std::size_t>(i)] = py::float_(stage.w[i]);
  }
  return spec_.exogenous_type(values);
}

void PythonModel::Evaluate(const dp::Stage& stage, const dp::PairSet& pairs) const {
  py::gil_scoped_acquire gil;
  const int64_t n = pairs.size;
  const int ns = num_states();
  py::list x(static_cast<std::size_t>(ns));
  for (int i = 0; i < ns; ++i) x[static_cast<std::size_t>(i)] = Copy(pairs.x[i], n);
  py::list u(static_cast<std::size_t>(num_inputs()));
  for (int j = 0; j < num_inputs(); ++j) u[static_cast<std::size_t>(j)] = Copy(pairs.u[j], n);
  const bool signals = pairs.signals != nullptr;
  py::object stage_object =
      StageObject(stage, signals, n, pairs.num_set_states, pairs.num_set_inputs);
  if (pairs.node_values != nullptr && num_node_values() > 0) {
    // The groups' values, one entry per pair, so that an element-wise model uses them as is.
    py::list nodes(static_cast<std::size_t>(spec_.num_node_values));
    const int64_t group = std::max<int64_t>(pairs.num_set_inputs, 1);
    for (int v = 0; v < spec_.num_node_values; ++v) {
      py::array_t<double> a(static_cast<py::ssize_t>(n));
      double* d = a.mutable_data();
      for (int64_t p = 0; p < n; ++p) d[p] = pairs.node_value(v, p / group);
      nodes[static_cast<std::size_t>(v)] = a;
    }
    stage_object.attr("nodes") = nodes;
  }
  py::object result = spec_.function(x, u, Exogenous(stage), stage_object);
  OutputTargets t;
  t.size = n;
  t.stage = stage.k;
  t.x_next = pairs.x_next;
  t.cost = pairs.cost;
  t.feasible = pairs.feasible;
  t.signals = pairs.signals;
  t.state_names = &spec_.state_names;
  t.signal_names = &spec_.signal_names;
  StoreModelOutputs(result, t);

  if (stage.k == spec_.num_stages - 1 && has_terminal()) {
    // G_N at the continuous next states, as the solver would evaluate a C++ terminal function.
    std::vector<double> g(static_cast<std::size_t>(n));
    TerminalCosts(pairs.x_next, n, g.data());
    for (int64_t p = 0; p < n; ++p) pairs.cost[p] += g[static_cast<std::size_t>(p)];
  }
}

void PythonModel::PrepareNodes(const dp::Stage& stage, const dp::StateSet& states,
                               double* node_values) const {
  py::gil_scoped_acquire gil;
  const int64_t n = states.size;
  py::list x(static_cast<std::size_t>(num_states()));
  for (int i = 0; i < num_states(); ++i) x[static_cast<std::size_t>(i)] = Copy(states.x[i], n);
  py::object result = spec_.nodes(x, Exogenous(stage), StageObject(stage, false, n, n, 1));
  std::vector<double*> dest(static_cast<std::size_t>(spec_.num_node_values));
  for (int v = 0; v < spec_.num_node_values; ++v) {
    dest[static_cast<std::size_t>(v)] = node_values + v * n;
  }
  try {
    StoreStates(result, "of nodes", n, node_value_names_, dest.data());
  } catch (py::type_error& e) {
    throw py::type_error(std::string(e.what()) + " (nodes, stage " + std::to_string(stage.k) + ")");
  } catch (py::value_error& e) {
    throw py::value_error(std::string(e.what()) + " (nodes, stage " + std::to_string(stage.k) +
                          ")");
  }
}

bool PythonModel::StateIncrement(const dp::Stage& stage, const dp::InputSet& inputs, const double*,
                                 double* increment, double* cost, uint8_t* feasible) const {
  if (spec_.increment.is_none() || num_states() != 1) return false;
  py::gil_scoped_acquire gil;
  const int64_t n = inputs.size;
  py::list u(static_cast<std::size_t>(num_inputs()));
  for (int j = 0; j < num_inputs(); ++j) u[static_cast<std::size_t>(j)] = Copy(inputs.u[j], n);
  py::object result = spec_.increment(u, Exogenous(stage), StageObject(stage, false, n, 1, n));
  if (result.is_none()) return false;  // the shift does not hold at this stage
  static const std::vector<std::string> kIncrementName = {"increment"};
  std::fill_n(feasible, n, uint8_t{1});
  OutputTargets t;
  t.size = n;
  t.stage = stage.k;
  t.x_next = &increment;
  t.cost = cost;
  t.feasible = feasible;
  t.state_names = &kIncrementName;
  t.signal_names = &spec_.signal_names;
  try {
    StoreModelOutputs(result, t);
  } catch (py::type_error& e) {
    throw py::type_error(std::string(e.what()) + " (increment)");
  } catch (py::value_error& e) {
    throw py::value_error(std::string(e.what()) + " (increment)");
  }
  return true;
}

void PythonModel::TerminalCosts(const double* const* x, int64_t n, double* g) const {
  if (!has_terminal()) {
    std::fill_n(g, n, 0.0);
    return;
  }
  const int ns = num_states();
  py::list final_states(static_cast<std::size_t>(ns));
  for (int i = 0; i < ns; ++i) {
    py::array_t<double> xi = Copy(x[i], n);
    if (spec_.project_terminal) {
      double* d = xi.mutable_data();
      const double lo = spec_.grid_lo[static_cast<std::size_t>(i)];
      const double hi = spec_.grid_hi[static_cast<std::size_t>(i)];
      for (int64_t p = 0; p < n; ++p) d[p] = std::clamp(d[p], lo, hi);
    }
    final_states[static_cast<std::size_t>(i)] = xi;
  }
  StoreReal(spec_.terminal(final_states), "of terminal_cost", n, g);
}

bool PythonModel::InverseState(const dp::Stage& stage, const dp::InputSet& inputs,
                               const double* /*stage_values*/, const double* x_next,
                               double* const* x) const {
  if (spec_.inverse.is_none()) return false;
  py::gil_scoped_acquire gil;
  const int64_t n = inputs.size;
  py::list target(static_cast<std::size_t>(num_states()));
  for (int i = 0; i < num_states(); ++i)
    target[static_cast<std::size_t>(i)] = py::float_(x_next[i]);
  py::list u(static_cast<std::size_t>(num_inputs()));
  for (int j = 0; j < num_inputs(); ++j) u[static_cast<std::size_t>(j)] = Copy(inputs.u[j], n);
  py::object result =
      spec_.inverse(target, u, Exogenous(stage), StageObject(stage, false, n, 1, n));
  try {
    StoreStates(result, "of inverse", n, spec_.state_names, x);
  } catch (py::type_error& e) {
    throw py::type_error(std::string(e.what()) + " (inverse, stage " + std::to_string(stage.k) +
                         ")");
  } catch (py::value_error& e) {
    throw py::value_error(std::string(e.what()) + " (inverse, stage " + std::to_string(stage.k) +
                          ")");
  }
  return true;
}

}  // namespace dpem::python
