#include "solve_record.hpp"

#include "dpem/dp/solver.hpp"

namespace dpem::python {

namespace py = pybind11;

void CheckPythonSignals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

std::function<void(int, int)> PythonProgress(py::handle callback) {
  return [callback](int done, int total) {
    CheckPythonSignals();
    if (callback.is_none()) return;
    py::gil_scoped_acquire gil;
    callback(done, total);
  };
}

void RaiseForStatus(dp::Status status, const std::string& message) {
  if (status == dp::Status::kInvalidInput) throw py::value_error(message);
  if (status == dp::Status::kTooLarge) {
    PyErr_SetString(PyExc_MemoryError, message.c_str());
    throw py::error_already_set();
  }
}

dp::Solution SolveReleasingGil(const dp::Problem& problem, dp::Options options,
                               py::object progress) {
  options.progress = PythonProgress(progress);
  dp::Solution s;
  {
    py::gil_scoped_release release;
    s = dp::Solve(problem, options);
  }
  s.options.progress = nullptr;  // its handle is valid only during the solve
  RaiseForStatus(s.status, s.message);
  return s;
}

}  // namespace dpem::python
