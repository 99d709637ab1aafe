find_package(CLI11 2.1 REQUIRED)

file(GLOB dpem_app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(dpem ${dpem_app_sources})
target_link_libraries(dpem PRIVATE dpem::study dpem::problems dpem::controllers dpem::startup CLI11::CLI11)
# `dpem sdp` (stochastic DP) when SuiteSparse and GraphBLAS were found.
if(TARGET dpem::sdp)
  target_link_libraries(dpem PRIVATE dpem::sdp)
  target_compile_definitions(dpem PRIVATE DPEM_HAVE_SDP=1)
endif()
# `mpirun -n R dpem sweep FILE` distributes a sweep's points when MPI is found (AUTO), must be
# (ON), or is not wanted (OFF: a sweep under mpirun is then refused with a message).
set(DPEM_WITH_MPI AUTO CACHE STRING "Distribute sweeps over MPI ranks: AUTO, ON or OFF")
set_property(CACHE DPEM_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
if(NOT DPEM_WITH_MPI STREQUAL "OFF")
  if(DPEM_WITH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI COMPONENTS CXX)
  endif()
  if(MPI_CXX_FOUND)
    target_link_libraries(dpem PRIVATE MPI::MPI_CXX)
    target_compile_definitions(dpem PRIVATE DPEM_HAVE_MPI=1)
    message(STATUS "dpem sweep: over MPI ${MPI_CXX_VERSION}")
    set(dpem_sweep_mpiexec "${MPIEXEC_EXECUTABLE}")
  else()
    message(STATUS "dpem sweep: MPI not found (libopenmpi-dev): sweeps run on one machine")
  endif()
endif()
# The launcher the sweep's MPI tests use ("" when dpem has no MPI).
set(DPEM_SWEEP_MPIEXEC "${dpem_sweep_mpiexec}" CACHE INTERNAL "mpiexec of dpem sweep's tests")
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
