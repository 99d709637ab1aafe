// _dpem.sweep_points and _dpem.sweep_point: a sweep file's points (dpem/study/sweep_plan.hpp),
// each solved as `dpem sweep` solves it, so that a row from Python is the command line's row.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dpem/study/run_error.hpp"
#include "dpem/study/sweep_plan.hpp"
#include "dpem/study/sweep_point.hpp"
#include "json_convert.hpp"

namespace dpem::python {

namespace py = pybind11;

namespace {

// A plan with the points' keys and values, for Python to iterate (the plan is re-read per call:
// a file is small, and a row then never depends on Python-side state).
study::SweepPlan Plan(const std::string& file, bool yes) {
  return study::SweepPlan::Load(
      file, yes ? std::numeric_limits<int64_t>::max() : study::kSweepPointsWithoutYes);
}

}  // namespace

void RegisterSweep(py::module_& m) {
  py::register_exception<study::RunError>(m, "RunError", PyExc_ValueError);
  m.def(
      "sweep_size", [](const std::string& file, bool yes) { return Plan(file, yes).size(); },
      py::arg("file"), py::arg("yes") = false,
      "The number of points of a sweep file (RunError, a ValueError, for a bad [sweep]).");
  m.def(
      "sweep_point",
      [](const std::string& file, int64_t point, int threads, bool yes) {
        const study::SweepPlan plan = Plan(file, yes);
        if (point < 0 || point >= plan.size()) {
          throw py::index_error("point " + std::to_string(point) + " of a sweep of " +
                                std::to_string(plan.size()) + " points");
        }
        nlohmann::json row;
        {
          py::gil_scoped_release release;
          row = study::SolvePoint(plan, point, threads);
        }
        return JsonToPython(row);
      },
      py::arg("file"), py::arg("point"), py::arg("threads") = 1, py::arg("yes") = false,
      "Point `point` of a sweep file solved: its row of `dpem sweep`'s table.json, as a dict.");
}

}  // namespace dpem::python
