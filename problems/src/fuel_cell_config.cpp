#include "dpem/problems/fuel_cell_config.hpp"

#include <sstream>

#include "dpem/models/data_error.hpp"

namespace dpem::problems {

void FuelCellConfig::Declare(base::ParameterSet& s, const std::string& t) {
  table_ = t;
  auto key = [&](const char* name) { return t + "." + name; };
  models::FuelCellParameters& p = params;
  s.Section(t,
            "PEM fuel-cell system (book ch. 6): cell voltage U(i) = E_0 - A ln((i + i_n) / i_0) "
            "- R_m (i + i_n) + B ln(1 - (i + i_n) / i_L), N cells in series; net power = "
            "stack power - air compressor - constant auxiliaries.");
  s.Number(key("reversible_voltage"), &p.reversible_voltage, 0.1, 2.0, "V",
           "Reversible no-loss cell voltage E_0");
  s.Number(key("tafel_slope"), &p.tafel_slope, 0.0, 1.0, "V", "Tafel slope A");
  s.Number(key("exchange_current"), &p.exchange_current, 1e-9, 1e3, "A", "Exchange current i_0");
  s.Number(key("internal_current"), &p.internal_current, 0.0, 1e3, "A",
           "Internal (crossover) current i_n");
  s.Number(key("ohmic_resistance"), &p.ohmic_resistance, 0.0, 1.0, "ohm",
           "Membrane and contact resistance R_m of a cell");
  s.Number(key("concentration_coefficient"), &p.concentration_coefficient, 0.0, 1.0, "V",
           "Concentration (mass transport) coefficient B");
  s.Number(key("limiting_current"), &p.limiting_current, 1e-3, 1e5, "A",
           "Limiting current i_L (above internal_current)");
  s.Integer(key("cells"), &p.cells, 1, 100000, "Cells in series");
  s.Number(key("oxygen_excess_ratio"), &p.oxygen_excess_ratio, 1.0, 10.0, "-",
           "Air supplied / air consumed (lambda_O2)");
  s.Number(key("compressor_pressure_ratio"), &p.compressor_pressure_ratio, 1.0, 5.0, "-",
           "Air compressor pressure ratio (1: no compressor work)");
  s.Number(key("compressor_efficiency"), &p.compressor_efficiency, 0.01, 1.0, "-",
           "Compressor efficiency with its motor and drive");
  s.Number(key("ambient_temperature"), &p.ambient_temperature, 200.0, 400.0, "K",
           "Air inlet temperature");
  s.Number(key("constant_auxiliary_power"), &p.constant_auxiliary_power, 0.0, 1e6, "W",
           "Auxiliaries while on besides the compressor (pumps, fans, controls)");
  s.Number(key("min_power"), &min_power, 0.0, 1e7, "W",
           "Lowest net power while on (the system is off or delivers at least this)");
}

models::FuelCellSystem FuelCellConfig::Make() const {
  if (!(params.limiting_current > params.internal_current)) {
    throw base::ConfigError(table_ + ".limiting_current (" +
                            std::to_string(params.limiting_current) + " A) must exceed " + table_ +
                            ".internal_current (" + std::to_string(params.internal_current) +
                            " A)");
  }
  models::FuelCellSystem system = [&] {
    try {
      return models::FuelCellSystem(params);
    } catch (const models::DataError& e) {
      throw base::ConfigError(table_ + ": " + e.what());
    }
  }();
  if (!(system.max_net_power() > min_power)) {
    std::ostringstream s;
    s << table_ << ".min_power (" << min_power << " W) must lie below the system's maximum net "
      << "power, " << system.max_net_power() << " W with these parameters";
    throw base::ConfigError(s.str());
  }
  return system;
}

}  // namespace dpem::problems
