find_package(CLI11 2.1 REQUIRED)

file(GLOB dpem_app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(dpem ${dpem_app_sources})
target_link_libraries(dpem PRIVATE dpem::problems dpem::controllers dpem::startup CLI11::CLI11)
# `dpem sdp` (stochastic DP) when SuiteSparse and GraphBLAS were found.
if(TARGET dpem::sdp)
  target_link_libraries(dpem PRIVATE dpem::sdp)
  target_compile_definitions(dpem PRIVATE DPEM_HAVE_SDP=1)
endif()
# The plot script the CLI runs after `compare`: installed beside the binary's prefix
# (share/dpem), else found in the source tree.
target_compile_definitions(dpem PRIVATE DPEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                        DPEM_PLOT_SCRIPT_INSTALLED="${CMAKE_INSTALL_DATADIR}/dpem/plot_compare.py")
dpem_configure_target(dpem PRECOMPILE <CLI/CLI.hpp> <nlohmann/json.hpp>)
if(DPEM_INSTALL)
  install(TARGETS dpem EXPORT dpemTargets RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  install(PROGRAMS "${PROJECT_SOURCE_DIR}/scripts/plot_compare.py"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/dpem")
endif()
