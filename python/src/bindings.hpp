// The parts of the _dpem extension module, each registered by its own function (module.cpp calls
// them in order: errors first, since the others translate into them).
#pragma once

#include <pybind11/pybind11.h>

namespace dpem::python {

void RegisterErrors(pybind11::module_& m);
void RegisterGrids(pybind11::module_& m);
void RegisterCycles(pybind11::module_& m);
void RegisterModelProblems(pybind11::module_& m);
void RegisterResults(pybind11::module_& m);
void RegisterBuiltinProblems(pybind11::module_& m);
void RegisterCompare(pybind11::module_& m);
void RegisterSweep(pybind11::module_& m);

}  // namespace dpem::python
