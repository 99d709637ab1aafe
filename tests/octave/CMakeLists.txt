# The Octave front end's tests: octave-cli runs each tests/octave/test_*.m with the built
# MEX file (dpem_dpm.mex) and dpm.m on the path; a script fails by raising an error (exit code 1).
add_executable(dpem_octave_hev_reference hev_reference.cpp)
target_link_libraries(dpem_octave_hev_reference PRIVATE dpem::dp)
target_include_directories(dpem_octave_hev_reference PRIVATE "${PROJECT_SOURCE_DIR}/octave/bench")
dpem_configure_target(dpem_octave_hev_reference)

find_program(DPEM_OCTAVE_CLI octave-cli)
if(NOT DPEM_OCTAVE_CLI)
  message(STATUS "dpem: octave-cli not found, the Octave tests are not registered")
  return()
endif()
file(GLOB scripts CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.m")
foreach(script ${scripts})
  get_filename_component(name "${script}" NAME_WE)
  add_test(NAME octave.${name}
           COMMAND "${DPEM_OCTAVE_CLI}" --no-init-file --no-history --no-window-system
                   --path "${DPEM_OCTAVE_DIR}" --path "${PROJECT_SOURCE_DIR}/octave/bench"
                   "${script}")
  set_tests_properties(octave.${name} PROPERTIES
    LABELS octave TIMEOUT 60
    ENVIRONMENT "DPEM_OCTAVE_HEV_REFERENCE=$<TARGET_FILE:dpem_octave_hev_reference>")
endforeach()
