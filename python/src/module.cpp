// The compiled half of the dpem Python package. The public API is the pure-Python package around
// it (python/dpem/__init__.py); names here are its building blocks.
#include "bindings.hpp"
#include "dpem/version.hpp"

PYBIND11_MODULE(_dpem, m) {
  m.doc() = "dpem's compiled core: the DP solver, the built-in problems and Python-model adapter.";
  m.attr("__version__") = dpem::kVersion;  // the CMake project's version
  dpem::python::RegisterErrors(m);
  dpem::python::RegisterGrids(m);
  dpem::python::RegisterCycles(m);
  dpem::python::RegisterResults(m);
  dpem::python::RegisterModelProblems(m);
  dpem::python::RegisterBuiltinProblems(m);
  dpem::python::RegisterCompare(m);
  dpem::python::RegisterSweep(m);
}
