#include "dpem/problems/supercapacitor_config.hpp"

#include "dpem/models/data_error.hpp"

namespace dpem::problems {

void SupercapacitorConfig::Declare(base::ParameterSet& s, const std::string& t) {
  table_ = t;
  auto key = [&](const char* name) { return t + "." + name; };
  s.Section(t,
            "Supercapacitor module (book ch. 4): capacitance C in series with a resistance R, "
            "built from identical cells; state the capacitor voltage U, U_k+1 = U_k - h I / C.");
  s.Number(key("cell_capacitance"), &cell.capacitance, 1e-3, 1e6, "F", "Capacitance of a cell");
  s.Number(key("cell_resistance"), &cell.series_resistance, 0.0, 10.0, "ohm",
           "Series resistance of a cell");
  s.Number(key("cell_max_voltage"), &cell.max_voltage, 0.1, 1e3, "V", "Rated voltage of a cell");
  s.Number(key("cell_min_voltage"), &cell.min_voltage, 0.0, 1e3, "V",
           "Lowest usable voltage of a cell (below cell_max_voltage)");
  s.Number(key("cell_max_current"), &cell.max_current, 1e-3, 1e6, "A", "Current limit of a cell");
  s.Integer(key("cells_in_series"), &cells_in_series, 1, 100000, "Cells per string");
  s.Integer(key("strings_in_parallel"), &strings_in_parallel, 1, 10000, "Strings in parallel");
}

models::Supercapacitor SupercapacitorConfig::Make() const {
  if (!(cell.min_voltage < cell.max_voltage)) {
    throw base::ConfigError(table_ + ".cell_min_voltage (" + std::to_string(cell.min_voltage) +
                            " V) must lie below " + table_ + ".cell_max_voltage (" +
                            std::to_string(cell.max_voltage) + " V)");
  }
  try {
    return models::Supercapacitor(
        models::SeriesParallelSupercapacitor(cell, cells_in_series, strings_in_parallel));
  } catch (const models::DataError& e) {
    throw base::ConfigError(table_ + ": " + e.what());
  }
}

}  // namespace dpem::problems
