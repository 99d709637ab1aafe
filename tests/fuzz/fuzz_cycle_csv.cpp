// libFuzzer harness: the CSV cycle loader (CsvTable::Parse, CycleFromTable) and what a loaded cycle
// is used for first (its statistics and the resampling to a time step). A DataError is the
// expected answer to bad bytes; any other exception, a crash or a sanitizer report is a bug.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "dpem/models/csv_table.hpp"
#include "dpem/models/cycle.hpp"
#include "dpem/models/cycle_csv.hpp"
#include "dpem/models/data_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const dpem::models::Cycle cycle =
        dpem::models::CycleFromTable(dpem::models::CsvTable::Parse(text, "fuzz.csv"), "fuzz");
    (void)cycle.Distance();
    (void)cycle.IdleShare();
    (void)cycle.MeanDrivingSpeed();
    // At most some thousand samples, so that one input stays fast.
    (void)cycle.Resampled(std::max(1.0, cycle.Duration() / 1000.0));
  } catch (const dpem::models::DataError&) {
  }
  return 0;
}
