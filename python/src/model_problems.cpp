// _dpem.ModelProblem: a dp::Problem around a model written in Python, assembled from what
// dpem.Problem collected (grids, stages, exogenous table, bounds, terminal cost, final box, x0).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <utility>

#include "bindings.hpp"
#include "dpem/dp/grid_check.hpp"
#include "dpem/dp/simulate.hpp"
#include "numpy_convert.hpp"
#include "options_convert.hpp"
#include "python_model.hpp"
#include "solve_record.hpp"

namespace dpem::python {

namespace {

// Pairs per model call for Python models: the interpreter's overhead per call (tens of
// microseconds) is then small against the numpy work, while a block's arrays (a few MB) still fit
// in memory comfortably.
constexpr int64_t kPythonBlockPairs = 1 << 16;

struct ModelProblem {
  PythonModelSpec spec;
  std::vector<dp::Axis> state_axes;
  std::vector<dp::Input> inputs;
  int num_stages = 0;
  double h = 1.0;
  std::vector<double> exogenous;  // num_stages x names, row-major
  std::vector<std::string> exogenous_names;
  // None unless given (a default py::object is null, not None).
  py::object state_lower = py::none(), state_upper = py::none();  // (N+1) x n
  py::object terminal_table = py::none();                         // grid-shaped or flat
  py::object final_lower = py::none(), final_upper = py::none();
  std::vector<double> initial_state;
  double bound_tolerance = 1e-9;

  // A fresh dp::Problem (with its own model) for one solve.
  std::shared_ptr<dp::Problem> Build(const dp::Options& options) const {
    auto p = std::make_shared<dp::Problem>();
    PythonModelSpec s = spec;
    s.num_stages = num_stages;
    s.project_terminal = options.boundary == dp::Boundary::kLevelSet;
    s.grid_lo.clear();
    s.grid_hi.clear();
    for (const auto& a : state_axes) {
      s.grid_lo.push_back(a.lo());
      s.grid_hi.push_back(a.hi());
    }
    p->model = std::make_shared<PythonModel>(std::move(s));
    p->grid = dp::StateGrid(state_axes, spec.state_names);
    p->inputs = dp::InputGrid(inputs);
    p->num_stages = num_stages;
    p->h = h;
    const auto nw = static_cast<Eigen::Index>(exogenous_names.size());
    if (nw > 0) {
      p->exogenous = Eigen::Map<const dp::ExogenousTable>(exogenous.data(), num_stages, nw);
      p->exogenous_names = exogenous_names;
    }
    const int n = static_cast<int>(state_axes.size());
    auto bounds = [&](const py::object& v, const char* what) {
      const std::vector<double> t = ToTable(v, what, num_stages + 1, n);
      Eigen::MatrixXd m(num_stages + 1, n);
      for (int k = 0; k <= num_stages; ++k) {
        for (int i = 0; i < n; ++i) m(k, i) = t[static_cast<std::size_t>(k * n + i)];
      }
      return m;
    };
    if (!state_lower.is_none()) p->state_lower = bounds(state_lower, "state_bounds (lower)");
    if (!state_upper.is_none()) p->state_upper = bounds(state_upper, "state_bounds (upper)");
    if (!terminal_table.is_none()) {
      const dp::StateGrid& grid = p->grid;
      py::array a = py::array::ensure(terminal_table);
      if (!a) throw py::type_error("terminal_cost: expected a function or an array");
      // A grid-shaped table (state 0 along the first axis) is flattened with state 0 fastest,
      // the solver's node order.
      if (a.ndim() == grid.dims() && grid.dims() > 1) a = a.attr("ravel")("F");
      p->terminal_cost_table = Eigen::Map<const Eigen::VectorXd>(
          ToVector(a, "terminal_cost", grid.num_nodes()).data(), grid.num_nodes());
    }
    if (!final_lower.is_none()) {
      const std::vector<double> v = ToVector(final_lower, "final_box (lower)", n);
      p->final_lower = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
    }
    if (!final_upper.is_none()) {
      const std::vector<double> v = ToVector(final_upper, "final_box (upper)", n);
      p->final_upper = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
    }
    p->initial_state = Eigen::Map<const Eigen::VectorXd>(initial_state.data(), n);
    p->bound_tolerance = bound_tolerance;
    const std::string bad = p->Validate();
    if (!bad.empty()) throw py::value_error(bad);
    return p;
  }
};

dp::Options ModelOptions(const py::dict& values) {
  dp::Options o;
  // One thread by default: the model runs under the GIL anyway; more threads overlap only the
  // C++ minimization with it (results are the same for any count).
  o.num_threads = 1;
  o.block_pairs = kPythonBlockPairs;
  ApplyOptions(values, o);
  return o;
}

std::shared_ptr<SolveRecord> SolveModel(const ModelProblem& mp, const py::dict& values,
                                        py::object progress) {
  const dp::Options options = ModelOptions(values);
  auto record = std::make_shared<SolveRecord>();
  std::shared_ptr<dp::Problem> problem = mp.Build(options);
  record->problem = problem;
  record->solution = SolveReleasingGil(*problem, options, progress);
  dp::Solution& s = record->solution;
  const auto& model = static_cast<const PythonModel&>(*problem->model);
  if (dp::HasTrajectory(s.status) && s.trajectory.num_stages() > 0) {
    dp::Trajectory& t = s.trajectory;
    const int n = t.num_stages();
    if (model.has_terminal()) {
      // The last stage's cost held G_N(x_N): move it to the terminal cost.
      const Eigen::VectorXd x = t.states.row(n).transpose();
      std::vector<const double*> ptrs;
      for (Eigen::Index i = 0; i < x.size(); ++i) ptrs.push_back(x.data() + i);
      model.TerminalCosts(ptrs.data(), 1, &record->terminal_cost);
      t.stage_cost(n - 1) -= record->terminal_cost;
    } else {
      record->terminal_cost = s.cost - t.stage_cost.sum();
    }
  }
  if (model.has_terminal() && (s.cost_to_go || s.boundary_lines)) {
    // The tables of stage N hold 0 inside the final box (G_N went into the last stage); G_N at
    // the points of stage N makes them what a C++ terminal function would have given.
    std::vector<std::vector<double>> points;
    const dp::StateGrid& grid = problem->grid;
    const auto& lines = s.boundary_lines;
    if (lines && lines->respaced) {
      points.emplace_back();
      for (int i = 0; i < lines->num_points; ++i)
        points[0].push_back(lines->RespacedPoint(mp.num_stages, i));
    } else {
      points.assign(static_cast<std::size_t>(grid.dims()),
                    std::vector<double>(static_cast<std::size_t>(grid.num_nodes())));
      std::vector<double> node(static_cast<std::size_t>(grid.dims()));
      for (int64_t k = 0; k < grid.num_nodes(); ++k) {
        grid.NodeValues(k, node.data());
        for (int i = 0; i < grid.dims(); ++i)
          points[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] =
              node[static_cast<std::size_t>(i)];
      }
    }
    std::vector<const double*> ptrs;
    for (const auto& p : points) ptrs.push_back(p.data());
    record->terminal_points.resize(points[0].size());
    model.TerminalCosts(ptrs.data(), static_cast<int64_t>(points[0].size()),
                        record->terminal_points.data());
    if (lines) {
      auto patched = std::make_shared<dp::BoundaryLines>(*lines);
      const auto last = static_cast<std::size_t>(mp.num_stages);
      for (auto [line, cost] : {std::pair{&patched->lower, &patched->lower_cost},
                                std::pair{&patched->upper, &patched->upper_cost}}) {
        if (!std::isfinite((*cost)[last])) continue;
        const double x = (*line)[last];
        const double* px = &x;
        model.TerminalCosts(&px, 1, &(*cost)[last]);
      }
      s.boundary_lines = patched;
    }
  }
  return record;
}

}  // namespace

void RegisterModelProblems(py::module_& m) {
  py::class_<ModelProblem, std::shared_ptr<ModelProblem>>(
      m, "ModelProblem", "A problem around a Python model; dpem.Problem builds it.")
      .def(py::init<>())
      .def("set_model",
           [](ModelProblem& p, py::object function, py::object inverse, py::object terminal,
              std::vector<std::string> signal_names, py::object stage_type,
              py::object exogenous_type) {
             p.spec.function = std::move(function);
             p.spec.inverse = std::move(inverse);
             p.spec.terminal = std::move(terminal);
             p.spec.signal_names = std::move(signal_names);
             p.spec.stage_type = std::move(stage_type);
             p.spec.exogenous_type = std::move(exogenous_type);
           })
      .def("set_increment",
           [](ModelProblem& p, py::object increment) { p.spec.increment = std::move(increment); })
      .def("set_nodes",
           [](ModelProblem& p, py::object nodes, int num_node_values) {
             if (num_node_values < 1) throw py::value_error("num_node_values: expected >= 1");
             p.spec.nodes = std::move(nodes);
             p.spec.num_node_values = num_node_values;
           })
      .def("add_state",
           [](ModelProblem& p, const std::string& name, const dp::Axis& axis) {
             p.spec.state_names.push_back(name);
             p.state_axes.push_back(axis);
           })
      .def("add_input",
           [](ModelProblem& p, const std::string& name, const dp::Axis& axis, bool discrete) {
             p.spec.input_names.push_back(name);
             p.inputs.push_back(dp::Input{name, axis, discrete});
           })
      .def("set_stages",
           [](ModelProblem& p, int num_stages, double h) {
             if (num_stages < 1) throw py::value_error("num_stages: expected at least 1");
             if (!(h > 0.0)) throw py::value_error("h: expected a positive step");
             p.num_stages = num_stages;
             p.h = h;
           })
      .def("set_exogenous",
           [](ModelProblem& p, py::object table, std::vector<std::string> names) {
             p.exogenous =
                 ToTable(table, "exogenous", p.num_stages, static_cast<int64_t>(names.size()));
             p.exogenous_names = std::move(names);
           })
      .def("set_bounds",
           [](ModelProblem& p, py::object lower, py::object upper) {
             p.state_lower = std::move(lower);
             p.state_upper = std::move(upper);
           })
      .def("set_terminal_table",
           [](ModelProblem& p, py::object t) { p.terminal_table = std::move(t); })
      .def("set_final_box",
           [](ModelProblem& p, py::object lower, py::object upper) {
             p.final_lower = std::move(lower);
             p.final_upper = std::move(upper);
           })
      .def("set_initial_state",
           [](ModelProblem& p, py::object x0) {
             p.initial_state =
                 ToVector(x0, "initial_state", static_cast<int64_t>(p.state_axes.size()));
           })
      .def("set_bound_tolerance", [](ModelProblem& p, double t) { p.bound_tolerance = t; })
      .def("solve", &SolveModel, py::arg("options"), py::arg("progress") = py::none())
      .def(
          "check_grid",
          [](const ModelProblem& mp, int64_t max_pairs) {
            std::shared_ptr<dp::Problem> problem = mp.Build(ModelOptions(py::dict()));
            dp::GridCheckOptions o;
            if (max_pairs > 0) o.max_pairs = max_pairs;
            dp::GridReport report;
            {
              py::gil_scoped_release release;
              report = dp::CheckGrid(*problem, o);
            }
            return report.Report();
          },
          py::arg("max_pairs") = 0);
}

}  // namespace dpem::python
