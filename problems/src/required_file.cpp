#include "detail/required_file.hpp"

#include "dpem/base/parameter_set.hpp"
#include "dpem/models/data_directory.hpp"
#include "dpem/models/table_file.hpp"

namespace dpem::problems::detail {

std::filesystem::path RequiredFile(const std::string& value, const std::string& key) {
  if (value.empty()) throw base::ConfigError("key '" + key + "' must name a file for this model");
  // ParameterSet keeps "data:" for the layer that knows the data directory: this one.
  const std::filesystem::path path = value.rfind("data:", 0) == 0
                                         ? models::DataDirectory() / value.substr(5)
                                         : std::filesystem::path(value);
  // A MAT-file may carry a selection of its variables ("maps.mat#fuel_g_s=fc_fuel_map").
  if (!std::filesystem::exists(models::FileOfSpec(path))) {
    throw base::ConfigError("key '" + key + "': the file '" + models::FileOfSpec(path).string() +
                            "' does not exist");
  }
  return path;
}

}  // namespace dpem::problems::detail
