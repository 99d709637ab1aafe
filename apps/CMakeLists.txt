find_package(CLI11 2.1 REQUIRED)

file(GLOB dpem_app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(dpem ${dpem_app_sources})
target_link_libraries(dpem PRIVATE dpem::problems dpem::controllers dpem::startup CLI11::CLI11)
# `dpem sdp` (stochastic DP) when SuiteSparse and GraphBLAS were found.
if(TARGET dpem::sdp)
  target_link_libraries(dpem PRIVATE dpem::sdp)
  target_compile_definitions(dpem PRIVATE DPEM_HAVE_SDP=1)
endif()
# The plot module the CLI runs after `compare` (the Python package's dpem/compare_plots.py, which
# dpem.plot uses too): found relative to the binary, at BIN/../share/dpem/compare_plots.py, where
# it is installed and where the build tree keeps a copy for BUILD/apps/dpem (even without the
# Python bindings); else through the Python path. No source path is compiled in.
set(dpem_plot_module_relative "${CMAKE_INSTALL_DATADIR}/dpem/compare_plots.py")
target_compile_definitions(dpem PRIVATE
                           DPEM_PLOT_MODULE_BESIDE_BINARY="${dpem_plot_module_relative}")
set(dpem_plot_module_source "${PROJECT_SOURCE_DIR}/python/dpem/compare_plots.py")
set(dpem_plot_module_copy "${PROJECT_BINARY_DIR}/${dpem_plot_module_relative}")
add_custom_command(OUTPUT "${dpem_plot_module_copy}"
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different "${dpem_plot_module_source}"
                           "${dpem_plot_module_copy}"
                   DEPENDS "${dpem_plot_module_source}"
                   COMMENT "share/dpem/compare_plots.py")
add_custom_target(dpem_plot_module ALL DEPENDS "${dpem_plot_module_copy}")
add_dependencies(dpem dpem_plot_module)
dpem_configure_target(dpem PRECOMPILE <CLI/CLI.hpp> <nlohmann/json.hpp>)
if(DPEM_INSTALL)
  install(TARGETS dpem EXPORT dpemTargets RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  install(PROGRAMS "${dpem_plot_module_source}" DESTINATION "${CMAKE_INSTALL_DATADIR}/dpem")
endif()
