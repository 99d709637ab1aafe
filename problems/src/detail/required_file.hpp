// The file a component's Path key must name for the model it chose (a fuel map, a torque curve):
// shared by the component configs so that a missing file reads the same everywhere.
#pragma once

#include <filesystem>
#include <string>

namespace dpem::problems::detail {

// The path `value` names ("data:" relative to the reference data directory); throws ConfigError
// naming `key` when value is empty or the file (a MAT-file without its "#variables" selection) does
// not exist.
std::filesystem::path RequiredFile(const std::string& value, const std::string& key);

}  // namespace dpem::problems::detail
