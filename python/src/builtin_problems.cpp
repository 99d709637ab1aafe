// _dpem.BuiltinProblem: the ready-made problems (conventional, parallel, series, ...) driven as
// the command line drives them: the same config loading and checks, the same default options
// with the same overrides, the same summary (summary.json's keys, reused from
// problems::Summary::ToJson) and the same trajectory.csv.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <functional>
#include <memory>

#include "bindings.hpp"
#include "builtin_problem.hpp"
#include "dpem/problems/powertrain_problem.hpp"
#include "dpem/problems/summary.hpp"
#include "dpem/study/solve_run.hpp"
#include "engine_map.hpp"
#include "numpy_convert.hpp"
#include "options_convert.hpp"
#include "solve_record.hpp"

namespace dpem::python {

dp::Options BuiltinOptions(const problems::PowertrainProblem& p, const py::dict& values) {
  dp::Options o = p.DefaultOptions();
  o.num_threads = 0;
  ApplyOptions(values, o);
  return o;
}

namespace {

std::shared_ptr<SolveRecord> Solve(const BuiltinProblem& bp, const models::Cycle& cycle,
                                   int state_points, int input_points, const py::dict& values,
                                   double auto_grid, py::object progress) {
  const problems::PowertrainProblem& problem = *bp.problem;
  study::SolveRequest request;
  request.grids = {state_points, input_points};
  request.auto_grid = auto_grid;
  request.options = BuiltinOptions(problem, values);
  // The parameters, which the solver's fingerprint of a checkpoint cannot see.
  if (!request.options.checkpoint.path.empty()) {
    request.options.checkpoint.run_key +=
        "\n" + bp.problem->name() + "\n" + bp.problem->Parameters().ToToml();
  }
  // A refinement's solves report no progress, as on the command line.
  if (auto_grid <= 0.0) request.options.progress = PythonProgress(progress);
  request.run_long = [](const std::function<void()>& call) {
    py::gil_scoped_release release;
    call();
  };
  study::SolveRun run = study::SolveBuiltin(problem, cycle, request);
  run.solution.options.progress = nullptr;  // its handle was valid only during the solve
  RaiseForStatus(run.solution.status, run.solution.message);
  auto record = std::make_shared<SolveRecord>();
  record->solution = std::move(run.solution);
  record->problem = run.problem;
  record->powertrain = bp.problem;
  record->cycle = cycle;
  record->terminal_cost = record->solution.cost - record->solution.trajectory.stage_cost.sum();
  record->refinement_report = std::move(run.refinement_report);
  record->summary = std::move(run.summary_json);
  return record;
}

}  // namespace

void RegisterBuiltinProblems(py::module_& m) {
  m.def("problem_names", &problems::ProblemNames, "The names of the built-in problems.");
  py::class_<BuiltinProblem, std::shared_ptr<BuiltinProblem>>(
      m, "BuiltinProblem", "A built-in problem with its reference parameters; dpem wraps it.")
      .def(py::init([](const std::string& name) {
             return BuiltinProblem{
                 std::shared_ptr<problems::PowertrainProblem>(problems::MakeProblem(name))};
           }),
           py::arg("name"))
      .def_property_readonly("name", [](const BuiltinProblem& p) { return p.problem->name(); })
      .def_property_readonly("description",
                             [](const BuiltinProblem& p) { return p.problem->description(); })
      .def("load_config_file",
           [](BuiltinProblem& p, const std::string& path) { p.problem->LoadConfig(path); })
      .def("load_config_text",
           [](BuiltinProblem& p, const std::string& text, const std::string& source) {
             p.problem->Config().LoadString(text, source);
           })
      .def("config_toml", [](BuiltinProblem& p) { return p.problem->ConfigToml(); })
      .def(
          "cycle_for",
          [](const BuiltinProblem& p, const std::string& requested) {
            return p.problem->CycleFor(requested);
          },
          py::arg("requested"), "The cycle of a run: requested, else the config's, else nedc.")
      .def("default_options",
           [](const BuiltinProblem& p) {
             return OptionsToDict(BuiltinOptions(*p.problem, py::dict()));
           })
      .def("exogenous",
           [](const BuiltinProblem& p, const models::Cycle& cycle, int state_points,
              int input_points) {
             const dp::Problem problem = p.problem->Build(cycle, {state_points, input_points});
             py::dict d;
             for (int i = 0; i < problem.num_exogenous(); ++i) {
               d[py::str(problem.exogenous_names[static_cast<std::size_t>(i)])] =
                   ToNumpy(problem.exogenous.col(i));
             }
             return d;
           })
      .def("solve", &Solve, py::arg("cycle"), py::arg("state_points"), py::arg("input_points"),
           py::arg("options"), py::arg("auto_grid") = 0.0, py::arg("progress") = py::none())
      .def("engine_map_csv",
           [](const BuiltinProblem& p) -> py::object {
             const problems::EngineEfficiencyMap map = p.problem->EngineMap();
             if (map.empty()) return py::none();
             return py::str(map.ToCsv());
           })
      .def(
          "engine_map",
          [](const BuiltinProblem& p, int speed_points, int torque_points) {
            return EngineMap(*p.problem, speed_points, torque_points);
          },
          py::arg("speed_points") = 60, py::arg("torque_points") = 50);
}

}  // namespace dpem::python
