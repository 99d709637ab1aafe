// The TOML block of a supercapacitor module (models::Supercapacitor): one cell's data, and how
// many cells in series and strings in parallel.
#pragma once

#include <string>

#include "dpem/base/parameter_set.hpp"
#include "dpem/models/supercapacitor.hpp"

namespace dpem::problems {

struct SupercapacitorConfig {
  models::SupercapacitorParameters cell;  // the models' default: a Maxwell BCAP3000 cell
  int cells_in_series = 1;
  int strings_in_parallel = 1;
  void Declare(base::ParameterSet& set, const std::string& table);
  // The module. Throws ConfigError naming the key when the parameters are inconsistent.
  models::Supercapacitor Make() const;

 private:
  std::string table_ = "supercap";  // for messages: the table the keys were declared in
};

}  // namespace dpem::problems
