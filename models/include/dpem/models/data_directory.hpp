// Where the reference data (driving cycles, component maps) is read from at run time.
#pragma once

#include <filesystem>
#include <string>

namespace dpem::models {

// The first of:
//  1. $DPEM_DATA_DIR, when set and not empty;
//  2. a folder found relative to the binary that holds this code (the dpem executable, a
//     program linking dpem, or the Python extension module), searching its folder and up to four
//     above it, nearest first: PREFIX/share/dpem/data (an installed dpem: PREFIX/bin/dpem, or the
//     module under PREFIX/lib) and ../shared/data beside a dpem checkout that a build tree lies
//     in (CHECKOUT/build/release/apps/dpem);
//  3. the folder compiled in (../shared/data beside the source checkout it was built from), so
//     that a binary copied elsewhere still finds the data of its own build machine.
// The first that exists is taken for 2; 1 and 3 are taken as they are (a missing file then names
// the folder and DPEM_DATA_DIR).
std::filesystem::path DataDirectory();

// DataDirectory() / relative, e.g. DataFile("components/engine_geo_1L_41kW_fuel_map.csv").
std::filesystem::path DataFile(const std::string& relative);

namespace detail {

// DataDirectory's search with its inputs given: `env` the value of DPEM_DATA_DIR (nullptr when
// unset), `binary` the file of the running code (empty: unknown), `compiled_in` the built-in
// folder. For tests of the order.
std::filesystem::path FindDataDirectory(const char* env, const std::filesystem::path& binary,
                                        const std::filesystem::path& compiled_in);

// The file of the executable or shared object that holds this code; empty when unknown.
std::filesystem::path BinaryOfThisCode();

}  // namespace detail

}  // namespace dpem::models
