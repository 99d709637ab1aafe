# End-to-end tests of the dpem command line: they run the built binary, and read what it writes
# with dpem's own readers (CSV) and libmatio (MAT-files).
find_package(nlohmann_json 3.10 REQUIRED)
file(GLOB dpem_cli_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(dpem_tests_cli ${dpem_cli_test_sources})
target_link_libraries(dpem_tests_cli PRIVATE dpem::problems Matio::Matio nlohmann_json::nlohmann_json
                                             GTest::gtest GTest::gtest_main)
target_include_directories(dpem_tests_cli PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(dpem_tests_cli PRIVATE DPEM_BINARY="$<TARGET_FILE:dpem>"
                                                  DPEM_TEST_DATA_DIR="${DPEM_TEST_DATA_DIR}"
                                                  DPEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  DPEM_PROJECT_VERSION="${PROJECT_VERSION}")
if(TARGET dpem::sdp)
  target_compile_definitions(dpem_tests_cli PRIVATE DPEM_HAVE_SDP=1)  # compare lists sdp too
endif()
# The sweep's MPI tests (mpirun -n 2 and 3) where dpem has MPI; off in the asan preset, whose
# leak checker reports OpenMPI's own allocations.
option(DPEM_TEST_MPI "Run dpem sweep's tests over MPI ranks" ON)
if(DPEM_TEST_MPI AND DPEM_SWEEP_MPIEXEC)
  target_compile_definitions(dpem_tests_cli PRIVATE DPEM_MPIEXEC="${DPEM_SWEEP_MPIEXEC}")
endif()
add_dependencies(dpem_tests_cli dpem)
dpem_configure_target(dpem_tests_cli PRECOMPILE <gtest/gtest.h> <nlohmann/json.hpp>)
dpem_test_code(dpem_tests_cli)
gtest_discover_tests(dpem_tests_cli DISCOVERY_TIMEOUT 60)
