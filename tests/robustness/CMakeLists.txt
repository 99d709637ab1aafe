# The robustness corpus: bad inputs, result folders, signals and concurrent runs, end to end on the
# built dpem binary (each case seconds at most: tiny grids and cycles).
find_package(nlohmann_json 3.10 REQUIRED)
file(GLOB robustness_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(dpem_tests_robustness ${robustness_sources})
target_link_libraries(dpem_tests_robustness PRIVATE nlohmann_json::nlohmann_json GTest::gtest
                                                    GTest::gtest_main)
target_include_directories(dpem_tests_robustness PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(dpem_tests_robustness PRIVATE DPEM_BINARY="$<TARGET_FILE:dpem>"
                                                         DPEM_TEST_DATA_DIR="${DPEM_TEST_DATA_DIR}")
add_dependencies(dpem_tests_robustness dpem)
dpem_configure_target(dpem_tests_robustness NO_EIGEN
                      PRECOMPILE <gtest/gtest.h> <nlohmann/json.hpp>)
dpem_test_code(dpem_tests_robustness)
gtest_discover_tests(dpem_tests_robustness DISCOVERY_TIMEOUT 60)
