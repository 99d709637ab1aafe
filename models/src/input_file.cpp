#include "dpem/models/input_file.hpp"

#include "dpem/base/input_file.hpp"
#include "dpem/models/data_error.hpp"

namespace dpem::models {

int64_t CheckInputFile(const std::filesystem::path& path) {
  try {
    return base::CheckInputFile(path);
  } catch (const base::InputFileError& e) {
    throw DataError(e.what());
  }
}

std::string ReadInputFile(const std::filesystem::path& path) {
  try {
    return base::ReadInputFile(path);
  } catch (const base::InputFileError& e) {
    throw DataError(e.what());
  }
}

}  // namespace dpem::models
