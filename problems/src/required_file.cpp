#include "detail/required_file.hpp"

#include "dpem/models/table_file.hpp"
#include "dpem/problems/parameter_set.hpp"

namespace dpem::problems::detail {

std::filesystem::path RequiredFile(const std::string& value, const std::string& key) {
  if (value.empty()) throw ConfigError("key '" + key + "' must name a file for this model");
  const std::filesystem::path path = ParameterSet::Resolve(value);
  // A MAT-file may carry a selection of its variables ("maps.mat#fuel_g_s=fc_fuel_map").
  if (!std::filesystem::exists(models::FileOfSpec(path))) {
    throw ConfigError("key '" + key + "': the file '" + models::FileOfSpec(path).string() +
                      "' does not exist");
  }
  return path;
}

}  // namespace dpem::problems::detail
