# The Octave front end: the oct-file dpem_dpm (dpem's solver with DPM's calling convention) and
# dpm.m, which forwards to it. Built with mkoctfile's own flags (include directories, libraries),
# as a module linking dpem::dp; the oct-file and dpm.m end up together in the build's octave/.
# Added by the top level unless DPEM_WITH_OCTAVE is OFF; ON makes a missing mkoctfile an error.
find_program(DPEM_MKOCTFILE mkoctfile)
if(NOT DPEM_MKOCTFILE)
  if(DPEM_WITH_OCTAVE STREQUAL "ON")
    message(FATAL_ERROR "dpem: DPEM_WITH_OCTAVE=ON but mkoctfile was not found (Debian: liboctave-dev)")
  endif()
  message(STATUS "dpem: mkoctfile not found, the Octave front end is not built (Debian: apt-get install octave liboctave-dev)")
  return()
endif()

# mkoctfile -p VAR prints one of its configuration variables.
function(dpem_mkoctfile_variable var out)
  execute_process(COMMAND "${DPEM_MKOCTFILE}" -p ${var} OUTPUT_VARIABLE value
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dpem: '${DPEM_MKOCTFILE} -p ${var}' failed")
  endif()
  separate_arguments(value UNIX_COMMAND "${value}")
  set(${out} "${value}" PARENT_SCOPE)
endfunction()
dpem_mkoctfile_variable(INCFLAGS octave_incflags)
dpem_mkoctfile_variable(OCTLIBDIR octave_libdir)
dpem_mkoctfile_variable(OCTAVE_LIBS octave_libs)
set(octave_include_dirs "")
foreach(flag ${octave_incflags})
  if(flag MATCHES "^-I(.+)$")
    list(APPEND octave_include_dirs "${CMAKE_MATCH_1}")
  endif()
endforeach()
execute_process(COMMAND "${DPEM_MKOCTFILE}" --version OUTPUT_VARIABLE octave_version
                ERROR_VARIABLE octave_version OUTPUT_STRIP_TRAILING_WHITESPACE)
message(STATUS "dpem: the Octave front end is built (${octave_version})")

file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc")
add_library(dpem_octave MODULE ${sources})
# Octave's headers are not ours to warn about.
target_include_directories(dpem_octave SYSTEM PRIVATE ${octave_include_dirs})
target_link_directories(dpem_octave PRIVATE ${octave_libdir})
target_link_libraries(dpem_octave PRIVATE dpem::dp ${octave_libs})
set_target_properties(dpem_octave PROPERTIES
  OUTPUT_NAME dpem_dpm PREFIX "" SUFFIX ".oct"
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
dpem_configure_target(dpem_octave)
# dpm.m beside the oct-file: one folder to add to Octave's path.
configure_file(dpm.m "${CMAKE_CURRENT_BINARY_DIR}/dpm.m" COPYONLY)
set(DPEM_OCTAVE_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)
set(DPEM_OCTAVE_BUILT ON PARENT_SCOPE)
if(DPEM_INSTALL)
  # Both in one folder (arch-specific, as the oct-file is): addpath('PREFIX/lib/dpem/octave').
  install(TARGETS dpem_octave LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/dpem/octave")
  install(FILES dpm.m DESTINATION "${CMAKE_INSTALL_LIBDIR}/dpem/octave")
endif()
