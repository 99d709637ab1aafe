# Benchmark programs; each prints its tables (see RESULTS.md for the figures and the commands).

# The DP core on the parallel HEV: grids, variants, the kernel floor, more states, scaling.
add_executable(dp_benchmark dp_benchmark.cpp kernel_floor.cpp nd_floor.cpp)
target_link_libraries(dp_benchmark PRIVATE dpem::problems dpem::startup OpenMP::OpenMP_CXX)
target_compile_options(dp_benchmark PRIVATE -Wno-psabi)
# The kernel floor with rules calls dp's internal fast-path kernel.
target_include_directories(dp_benchmark PRIVATE "${PROJECT_SOURCE_DIR}/dp/src")
dpem_configure_target(dp_benchmark)
# The inline-battery floor's sqrt per pair vectorizes without errno and traps (as the SOC pairs).
set_source_files_properties(kernel_floor.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-fno-trapping-math" SKIP_PRECOMPILE_HEADERS ON)

# The models' table look-ups (lookup.hpp) against a plain std::lower_bound loop.
add_executable(lookup_benchmark lookup_benchmark.cpp)
target_link_libraries(lookup_benchmark PRIVATE dpem::models)
dpem_configure_target(lookup_benchmark)

# Stochastic DP: value and policy iteration against the number of states, UMFPACK against
# iterative policy evaluation.
if(TARGET dpem::sdp)
  add_executable(sdp_benchmark sdp_benchmark.cpp)
  target_link_libraries(sdp_benchmark PRIVATE dpem::sdp)
  dpem_configure_target(sdp_benchmark)
endif()
