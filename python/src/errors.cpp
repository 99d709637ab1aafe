// The exceptions Python sees: bad parameters (ConfigError) and bad data files or cycles
// (DataError), both ValueErrors, with the C++ message unchanged so that Python and the command
// line report the same text.
#include "bindings.hpp"
#include "dpem/base/parameter_set.hpp"
#include "dpem/models/data_error.hpp"

namespace dpem::python {

namespace py = pybind11;

void RegisterErrors(py::module_& m) {
  py::register_exception<base::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<models::DataError>(m, "DataError", PyExc_ValueError);
}

}  // namespace dpem::python
