// _dpem.compare and _dpem.ControllerParameters: `dpem compare` from Python. The comparison is
// controllers::Compare on the same problem, cycle and options as the command line builds them;
// each controller's run becomes a SolveRecord (so dpem.Result serves it: arrays, summary dict,
// trajectory CSV, engine map) whose summary is that controller's entry of summary.json.
#include "dpem/controllers/compare.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "builtin_problem.hpp"
#include "dpem/controllers/registry.hpp"
#include "dpem/models/cycle_registry.hpp"
#include "dpem/study/assemble.hpp"
#include "dpem/study/compare_run.hpp"
#include "json_convert.hpp"
#include "options_convert.hpp"
#include "solve_record.hpp"

namespace dpem::python {

namespace {

namespace ctl = controllers;

// The built-in controllers, and the stochastic DP (trained on `training`, or on the compared
// cycle when it is empty) when the module was built with SuiteSparse: as `dpem compare`.
ctl::ControllerRegistry Registry(const std::vector<models::Cycle>& training = {}) {
  std::string names;
  for (const models::Cycle& c : training) names += (names.empty() ? "" : ",") + c.name();
  return study::CompareRegistry(training, names, "train_cycles");
}

// Held by a shared pointer: ControllerSettings::Parameters() binds to the object's address. The
// tables of every controller, the stochastic DP's included.
struct ControllerConfig {
  ctl::ControllerSettings settings = Registry().DefaultSettings();
};

// What a built-in problem offers on a cycle (its default one when none is given): built with its
// default grids, not solved.
ctl::ProblemCapabilities CapabilitiesOf(const std::string& name, const std::string& cycle) {
  const std::unique_ptr<problems::PowertrainProblem> problem = problems::MakeProblem(name);
  const models::Cycle c = models::LoadCycle(problem->CycleFor(cycle));
  return ctl::ProblemCapabilities::Of(*problem, problem->Build(c, {}));
}

bool InFinalBox(const dp::Problem& p, const Eigen::VectorXd& x) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (p.final_lower.size() == x.size() && x(i) < p.final_lower(i) - p.bound_tolerance) {
      return false;
    }
    if (p.final_upper.size() == x.size() && x(i) > p.final_upper(i) + p.bound_tolerance) {
      return false;
    }
  }
  return true;
}

// One controller's run as a record: its trajectory and summary; no tables (a causal controller
// has none, and DP's stay with its preparation).
std::shared_ptr<SolveRecord> RunRecord(const ctl::ComparedController& c,
                                       const std::shared_ptr<const dp::Problem>& problem,
                                       const BuiltinProblem& bp, const models::Cycle& cycle,
                                       const dp::Options& options) {
  auto r = std::make_shared<SolveRecord>();
  r->problem = problem;
  r->powertrain = bp.problem;
  r->cycle = cycle;
  r->summary = c.ToJson();
  dp::Solution& s = r->solution;
  s.status = c.summary.status;
  s.message = c.summary.message;
  s.options = options;
  s.options.progress = nullptr;
  s.statistics.backward_seconds = c.setup_seconds;
  s.statistics.forward_seconds = c.run_seconds;
  s.statistics.pairs_evaluated = c.summary.pairs_evaluated;
  s.statistics.table_bytes = c.summary.peak_bytes;
  if (c.completed()) {
    s.trajectory = c.trajectory;
    s.cost = s.trajectory.stage_cost.sum();
    s.final_state = s.trajectory.states.row(s.trajectory.states.rows() - 1).transpose();
    s.final_state_in_box = InFinalBox(*problem, s.final_state);
  }
  return r;
}

py::tuple CompareBuiltin(const BuiltinProblem& bp, const models::Cycle& cycle, int state_points,
                         int input_points, const py::dict& values,
                         const std::vector<std::string>& requested, const ControllerConfig& config,
                         const std::string& soc_valuation, py::object progress,
                         const std::vector<models::Cycle>& training) {
  const problems::PowertrainProblem& problem = *bp.problem;
  const ctl::ControllerRegistry registry = Registry(training);
  if (!requested.empty()) {
    if (const std::string bad = registry.CheckNames(requested); !bad.empty()) {
      throw py::value_error("controllers: " + bad);
    }
  }
  if (const std::string bad = config.settings.Validate(); !bad.empty()) {
    throw py::value_error("controller_config: " + bad);
  }
  ctl::CompareOptions compare_options;
  if (soc_valuation == "dp") {
    compare_options.soc_valuation = ctl::SocValuation::kDp;
  } else if (soc_valuation == "fixed") {
    compare_options.soc_valuation = ctl::SocValuation::kFixed;
  } else {
    throw py::value_error("soc_correction: expected 'dp' or 'fixed', got '" + soc_valuation + "'");
  }
  const problems::GridSettings grids{state_points, input_points};
  auto dp_problem = std::make_shared<const dp::Problem>(problem.Build(cycle, grids));
  const std::vector<std::string> names =
      study::ComparedControllers(registry, problem, *dp_problem, requested,
                                 {"controllers", "dpem.controllers()", "dpem.solve"});
  dp::Options options = BuiltinOptions(problem, values);
  options.progress = PythonProgress(progress);

  ctl::Comparison comparison;
  {
    py::gil_scoped_release release;
    comparison = study::CompareBuiltin(problem, cycle, *dp_problem, options, config.settings, names,
                                       registry, compare_options.soc_valuation, CheckPythonSignals);
  }
  for (const ctl::ComparedController& c : comparison.controllers) {
    RaiseForStatus(c.summary.status, c.name + ": " + c.summary.message);
  }
  py::list runs;
  for (const ctl::ComparedController& c : comparison.controllers) {
    runs.append(RunRecord(c, dp_problem, bp, cycle, options));
  }
  const nlohmann::json summary = comparison.ToJson();
  return py::make_tuple(JsonToPython(summary), summary.dump(2) + "\n", comparison.Table(), runs);
}

}  // namespace

void RegisterCompare(py::module_& m) {
  m.def(
      "controller_entries",
      [] {
        py::list out;
        const ctl::ControllerRegistry registry = Registry();
        for (const ctl::ControllerEntry& e : registry.entries()) {
          out.append(py::make_tuple(e.name, e.description, e.needs.Describe()));
        }
        return out;
      },
      "The built-in controllers: (name, description, what it needs of a problem) per entry.");
  m.def(
      "controllers_for",
      [](const std::string& problem, const std::string& cycle) {
        const ctl::ControllerRegistry registry = Registry();
        const ctl::ProblemCapabilities offered = CapabilitiesOf(problem, cycle);
        py::list out;
        for (const std::string& name : registry.NamesFor(offered)) {
          const ctl::ControllerEntry* e = registry.Find(name, offered);
          out.append(py::make_tuple(e->name, e->description, e->needs.Describe()));
        }
        return out;
      },
      py::arg("problem"), py::arg("cycle") = "",
      "The controllers that apply to a built-in problem (on its default cycle, or the one "
      "named), in order: (name, description, needs) of the entry compare runs.");
  py::class_<ControllerConfig, std::shared_ptr<ControllerConfig>>(
      m, "ControllerParameters", "Every built-in controller's parameters, loaded from TOML.")
      .def(py::init<>())
      .def("load_config_file",
           [](ControllerConfig& c, const std::string& path) { c.settings.LoadFile(path); })
      .def("load_config_text",
           [](ControllerConfig& c, const std::string& text, const std::string& source) {
             c.settings.LoadString(text, source);
           })
      .def("config_toml", [](ControllerConfig& c) { return c.settings.ToToml(); })
      .def("validate", [](const ControllerConfig& c) { return c.settings.Validate(); });
  m.def("compare", &CompareBuiltin, py::arg("problem"), py::arg("cycle"), py::arg("state_points"),
        py::arg("input_points"), py::arg("options"), py::arg("controllers"), py::arg("parameters"),
        py::arg("soc_valuation"), py::arg("progress") = py::none(),
        py::arg("train_cycles") = std::vector<models::Cycle>{},
        "controllers::Compare as `dpem compare` runs it: (summary dict, summary.json text, "
        "table, [Solved per controller]).");
}

}  // namespace dpem::python
