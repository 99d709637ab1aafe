cmake_minimum_required(VERSION 3.25)
project(dpem VERSION 0.1.0 DESCRIPTION "Dynamic programming for vehicle energy management" LANGUAGES CXX)

# Built on its own, dpem builds everything; as another project's subproject (add_subdirectory,
# FetchContent) only its libraries, and it leaves the parent's cache and flags alone: every
# requirement of its headers travels with its targets (cxx_std_20, Eigen, the rounding flag).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(DPEM_NATIVE "Compile for the build machine's CPU (-march=native); binaries are then not portable" OFF)
option(DPEM_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(DPEM_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(DPEM_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(DPEM_BUILD_CLI "Build the dpem command line" ${PROJECT_IS_TOP_LEVEL})
option(DPEM_INSTALL "Install the libraries, headers, command line and CMake package" ${PROJECT_IS_TOP_LEVEL})
# The reference data (driving cycles, component maps): the last place looked at run time, after
# DPEM_DATA_DIR and the folders relative to the binary (models::DataDirectory; README "Set-up").
get_filename_component(dpem_data_dir_guess "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(DPEM_DEFAULT_DATA_DIR "${dpem_data_dir_guess}" CACHE PATH
    "The reference data directory used when DPEM_DATA_DIR is not set")
# Off as a subproject: a parent's own flags may not match what the header was compiled with.
option(DPEM_PRECOMPILED_HEADERS "Precompile Eigen and the standard library once per target" ${PROJECT_IS_TOP_LEVEL})
option(DPEM_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; the fuzz preset)" OFF)
# The Octave front end (octave/: dpm() on dpem's solver): AUTO builds it when mkoctfile is found.
if(PROJECT_IS_TOP_LEVEL)
  set(dpem_octave_default AUTO)
else()
  set(dpem_octave_default OFF)
endif()
set(DPEM_WITH_OCTAVE ${dpem_octave_default} CACHE STRING "Build the Octave front end: AUTO (when mkoctfile is found), ON or OFF")
set_property(CACHE DPEM_WITH_OCTAVE PROPERTY STRINGS AUTO ON OFF)
# The same front end as a MATLAB MEX file (octave/; not tested by dpem's CI): AUTO builds it when
# FindMatlab finds MATLAB (Matlab_ROOT_DIR to choose one).
set(DPEM_WITH_MATLAB ${dpem_octave_default} CACHE STRING "Build the MATLAB MEX front end: AUTO (when MATLAB is found), ON or OFF")
set_property(CACHE DPEM_WITH_MATLAB PROPERTY STRINGS AUTO ON OFF)

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

include(DpemWarnings)
include(DpemLibrary)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# dpem/version.hpp: the project's version for the C++ API, the command line and the Python module.
set(DPEM_GENERATED_INCLUDE_DIR "${PROJECT_BINARY_DIR}/generated/include")
configure_file(cmake/version.hpp.in "${DPEM_GENERATED_INCLUDE_DIR}/dpem/version.hpp" @ONLY)

# Every folder that holds code is one library target; see ../shared/DESIGN.md for what may use what.
foreach(dir base dp models problems controllers sdp study)
  add_subdirectory(${dir})
endforeach()
# What dpem's own executables (not its libraries) do at start: for the CLI and the benchmarks.
if(DPEM_BUILD_CLI OR DPEM_BUILD_BENCHMARKS)
  add_subdirectory(startup)
endif()
if(DPEM_BUILD_CLI)
  add_subdirectory(apps)
endif()
add_subdirectory(python)
if(NOT DPEM_WITH_OCTAVE STREQUAL "OFF" OR NOT DPEM_WITH_MATLAB STREQUAL "OFF")
  add_subdirectory(octave)
else()
  message(STATUS "dpem: the Octave and MATLAB front ends are off (DPEM_WITH_OCTAVE=OFF, DPEM_WITH_MATLAB=OFF)")
endif()

if(DPEM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(DPEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(DPEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(DPEM_BUILD_BENCHMARKS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt")
  add_subdirectory(benchmarks)
endif()

if(DPEM_INSTALL)
  include(DpemPackage)
  # The reference data beside the installed binary (PREFIX/share/dpem/data), where DataDirectory
  # looks relative to it, so that an installed dpem needs neither the checkout nor DPEM_DATA_DIR.
  if(IS_DIRECTORY "${DPEM_DEFAULT_DATA_DIR}")
    install(DIRECTORY "${DPEM_DEFAULT_DATA_DIR}/" DESTINATION "${CMAKE_INSTALL_DATADIR}/dpem/data")
  endif()
endif()
