find_package(GTest REQUIRED)
include(GoogleTest)
# The MAT-file tests write their files with libmatio directly.
find_package(Matio 1.5 REQUIRED)

# Reference data (../shared/data beside the checkout) is read at run time; tests that need an
# absent file skip with a message. DPEM_DATA_DIR in the environment overrides this default.
set(DPEM_TEST_DATA_DIR "${DPEM_DEFAULT_DATA_DIR}")

# In a sanitizer build (the asan preset sets this OFF) the tests' own code may go uninstrumented:
# the libraries and the dpem binary they exercise keep -fsanitize of CMAKE_CXX_FLAGS, and the link
# keeps the runtime, but the test files (gtest, Eigen and the reference computations, two thirds
# of the build) compile in half the time, which keeps CI within its budget.
option(DPEM_INSTRUMENT_TESTS "Compile the tests' own code with the sanitizers of CMAKE_CXX_FLAGS" ON)
# Eigen picks its allocator by __SANITIZE_ADDRESS__: the uninstrumented code must pick the
# instrumented libraries' one (else memory allocated inline in one is freed by the other's free).
function(dpem_test_code target)
  if(NOT DPEM_INSTRUMENT_TESTS)
    target_compile_options(${target} PRIVATE -fno-sanitize=all)
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=0)
  endif()
endfunction()

# dpem_add_test_folder(folder libs...): one gtest executable per folder of tests.
function(dpem_add_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  if(NOT sources)
    return()
  endif()
  set(target dpem_tests_${folder})
  # The objects apart, so that another executable can link the same tests (see below).
  add_library(${target}_objects OBJECT ${sources})
  target_link_libraries(${target}_objects PUBLIC ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${target}_objects PRIVATE DPEM_TEST_DATA_DIR="${DPEM_TEST_DATA_DIR}")
  target_include_directories(${target}_objects PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  dpem_configure_target(${target}_objects PRECOMPILE <gtest/gtest.h> <gmock/gmock.h>)
  dpem_test_code(${target}_objects)
  add_executable(${target} $<TARGET_OBJECTS:${target}_objects>)
  target_link_libraries(${target} PRIVATE ${target}_objects)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()


# A folder's tests once more with the SIMD kernels of a library compiled at -O0, linked ahead of
# the library so that they replace its (-O3) copies. Without optimization nothing is inlined unless
# it must be, and a vector passed by value between a helper and the AVX2 clone comes back in the
# wrong register: this is what a user's Debug build runs, and the release tests cannot see it. Only
# the kernels are unoptimized, so it costs one more link of the folder's tests, not a Debug build.
# dpem_add_unoptimized_kernel_tests(folder FILTER gtest-filter KERNELS library-source...)
option(DPEM_TEST_UNOPTIMIZED_KERNELS "Run tests against -O0 builds of the SIMD kernels" ON)
function(dpem_add_unoptimized_kernel_tests folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "FILTER" "KERNELS")
  if(NOT DPEM_TEST_UNOPTIMIZED_KERNELS OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    return()
  endif()
  set(kernels "")
  set(private_dirs "")
  foreach(kernel ${arg_KERNELS})
    list(APPEND kernels "${PROJECT_SOURCE_DIR}/${kernel}")
    get_filename_component(dir "${PROJECT_SOURCE_DIR}/${kernel}" DIRECTORY)
    list(APPEND private_dirs "${dir}")
  endforeach()
  set_source_files_properties(${kernels} PROPERTIES COMPILE_OPTIONS "-O0" SKIP_PRECOMPILE_HEADERS ON)
  set(target dpem_tests_${folder}_unoptimized_kernels)
  add_executable(${target} ${kernels} $<TARGET_OBJECTS:dpem_tests_${folder}_objects>)
  target_link_libraries(${target} PRIVATE dpem_tests_${folder}_objects)
  target_include_directories(${target} PRIVATE ${private_dirs})
  # The library's rounding rule and instruction set; the warnings are the library's concern.
  target_compile_options(${target} PRIVATE -ffp-contract=off $<$<BOOL:${DPEM_NATIVE}>:-march=native>)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_PREFIX "unoptimized_kernels."
                       TEST_FILTER "${arg_FILTER}")
endfunction()

# (Eigen only for the folders' shared precompiled header.)
dpem_add_test_folder(base dpem::base Eigen3::Eigen)
dpem_add_test_folder(dp dpem::dp)
# DPEM_SIMD_CLONES must keep a * b + c unfused where the consumer's flags would fuse it.
set_source_files_properties(dp/test_simd_clones.cpp PROPERTIES
                            COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=fast>"
                            SKIP_PRECOMPILE_HEADERS ON)
# (Less the two slowest, 50 s at -O0 between them; the others reach every kernel.)
dpem_add_unoptimized_kernel_tests(dp
  FILTER "-Consistency.NdFastPathEqualsTheGeneralCodeBitwise:LevelSetConvergence.*" KERNELS
  dp/src/uniform_kernel.cpp dp/src/bilinear_kernel.cpp dp/src/nd_shift_kernel.cpp
  dp/src/linear_level_kernel.cpp
  dp/src/nd_kernel.cpp)
if(TARGET dpem::models)
  dpem_add_test_folder(models dpem::models Matio::Matio)
endif()
if(TARGET dpem::problems)
  dpem_add_test_folder(problems dpem::problems)
  # The SOC-dependent battery's 4-wide pair group, through the HEV problems that use it.
  dpem_add_unoptimized_kernel_tests(problems FILTER "ParallelHev.*:SeriesHev.*:PowerSplit.*"
    KERNELS problems/src/soc_group.cpp)
endif()
if(TARGET dpem::controllers)
  dpem_add_test_folder(controllers dpem::controllers)
endif()
if(TARGET dpem::sdp)
  dpem_add_test_folder(sdp dpem::sdp)
endif()
if(TARGET dpem)
  add_subdirectory(cli)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/robustness/CMakeLists.txt" AND TARGET dpem)
  add_subdirectory(robustness)
endif()
# dpem as another project's dependency: the installed package and add_subdirectory.
add_subdirectory(package)
# The Octave front end's tests (octave/, when it is built).
if(DPEM_OCTAVE_BUILT)
  add_subdirectory(octave)
endif()
# The Python bindings' tests (python/tests, run by pytest) and their C++ references.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt")
  add_subdirectory(python)
endif()
