cmake_minimum_required(VERSION 3.25)
project(dpem VERSION 0.1.0 DESCRIPTION "Dynamic programming for vehicle energy management" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(DPEM_NATIVE "Compile for the build machine's CPU (-march=native); binaries are then not portable" OFF)
option(DPEM_BUILD_TESTS "Build the tests" ON)
option(DPEM_BUILD_EXAMPLES "Build the examples" ON)
option(DPEM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(DPEM_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; the fuzz preset)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(DpemWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Every folder that holds code is one library target; see ../shared/DESIGN.md for what may use what.
foreach(dir dp models problems controllers sdp apps python)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()

if(DPEM_BUILD_EXAMPLES AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt")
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
