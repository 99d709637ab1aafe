// The TOML block of a PEM fuel-cell system (models::FuelCellSystem: polarization curve, air
// compressor and constant auxiliaries) and the lowest net power at which it may run.
#pragma once

#include <string>

#include "dpem/base/parameter_set.hpp"
#include "dpem/models/fuel_cell.hpp"

namespace dpem::problems {

struct FuelCellConfig {
  models::FuelCellParameters params;
  // The system is off (P_net = 0) or delivers at least this net power (W): below it the cells'
  // voltage approaches open circuit, where they age fastest.
  double min_power = 0.0;
  void Declare(base::ParameterSet& set, const std::string& table);
  // Throws ConfigError naming the key when the parameters are inconsistent (limiting current not
  // above the internal current, min_power above the system's maximum net power).
  models::FuelCellSystem Make() const;

 private:
  std::string table_ = "fuel_cell";  // for messages: the table the keys were declared in
};

}  // namespace dpem::problems
