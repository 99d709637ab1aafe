# The Octave/MATLAB front end: the MEX function dpem_dpm (dpem's solver with DPM's calling
# convention) and dpm.m, which forwards to it. One set of sources on the MEX C API (src/), built
#  - for Octave (target dpem_octave, when mkoctfile is found; DPEM_WITH_OCTAVE): with
#    mkoctfile's include directories and libraries, as mkoctfile --mex would, into dpem_dpm.mex;
#  - for MATLAB (target dpem_dpm_matlab, when FindMatlab finds MATLAB; DPEM_WITH_MATLAB): with
#    matlab_add_mex into dpem_dpm.mexa64 (or the platform's extension). Not tested here.
# Both end up beside dpm.m in the build's octave/, one folder for either host's path.
# Added by the top level unless both DPEM_WITH_OCTAVE and DPEM_WITH_MATLAB are OFF; ON makes a
# missing mkoctfile (MATLAB) an error.
file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc")
configure_file(dpm.m "${CMAKE_CURRENT_BINARY_DIR}/dpm.m" COPYONLY)

if(NOT DPEM_WITH_MATLAB STREQUAL "OFF")
  if(DPEM_WITH_MATLAB STREQUAL "ON")
    find_package(Matlab REQUIRED COMPONENTS MX_LIBRARY)
  else()
    find_package(Matlab QUIET COMPONENTS MX_LIBRARY)
  endif()
  if(Matlab_FOUND)
    message(STATUS "dpem: the MATLAB MEX front end is built (MATLAB ${Matlab_VERSION_STRING}, ${Matlab_ROOT_DIR}; not tested by dpem's CI)")
    # LINK_TO only: matlab_add_mex links with the plain signature of target_link_libraries.
    set(matlab_links dpem::dp)
    # utIsInterruptPending (Ctrl-C) lives in libut beside libmx; without it Ctrl-C waits for
    # the solve to end.
    get_filename_component(matlab_library_dir "${Matlab_MX_LIBRARY}" DIRECTORY)
    find_library(DPEM_MATLAB_UT_LIBRARY NAMES ut libut HINTS "${matlab_library_dir}" NO_DEFAULT_PATH)
    if(DPEM_MATLAB_UT_LIBRARY)
      list(APPEND matlab_links "${DPEM_MATLAB_UT_LIBRARY}")
    endif()
    matlab_add_mex(NAME dpem_dpm_matlab MODULE SRC ${sources} LINK_TO ${matlab_links}
                   OUTPUT_NAME dpem_dpm)
    if(DPEM_MATLAB_UT_LIBRARY)
      target_compile_definitions(dpem_dpm_matlab PRIVATE DPEM_MATLAB_UT)
    endif()
    set_target_properties(dpem_dpm_matlab PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    dpem_configure_target(dpem_dpm_matlab)
    if(DPEM_INSTALL)
      install(TARGETS dpem_dpm_matlab LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/dpem/octave")
      install(FILES dpm.m DESTINATION "${CMAKE_INSTALL_LIBDIR}/dpem/octave")
    endif()
  else()
    message(STATUS "dpem: MATLAB not found, the MATLAB MEX front end is not built (DPEM_WITH_MATLAB=ON with Matlab_ROOT_DIR to point at one)")
  endif()
endif()

if(DPEM_WITH_OCTAVE STREQUAL "OFF")
  message(STATUS "dpem: the Octave front end is off (DPEM_WITH_OCTAVE=OFF)")
  return()
endif()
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

# The MEX file for Octave: what mkoctfile --mex does (its include directories; it adds
# -DMEX_DEBUG, which only turns on mxAssert, unused here), linked to Octave's libraries since
# mex_host.cc calls Octave's interpreter for the error of a model call.
add_library(dpem_octave MODULE ${sources})
# Octave's headers are not ours to warn about.
target_include_directories(dpem_octave SYSTEM PRIVATE ${octave_include_dirs})
target_link_directories(dpem_octave PRIVATE ${octave_libdir})
target_link_libraries(dpem_octave PRIVATE dpem::dp ${octave_libs})
set_target_properties(dpem_octave PROPERTIES
  OUTPUT_NAME dpem_dpm PREFIX "" SUFFIX ".mex"
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
dpem_configure_target(dpem_octave)
# Before the MEX port this folder held dpem_dpm.oct, which Octave would load ahead of the .mex:
# a build tree from then must not keep running the old front end.
file(REMOVE "${CMAKE_CURRENT_BINARY_DIR}/dpem_dpm.oct")
set(DPEM_OCTAVE_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)
set(DPEM_OCTAVE_BUILT ON PARENT_SCOPE)
if(DPEM_INSTALL)
  # Both in one folder (arch-specific, as the MEX file is): addpath('PREFIX/lib/dpem/octave').
  install(TARGETS dpem_octave LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/dpem/octave")
  install(FILES dpm.m DESTINATION "${CMAKE_INSTALL_LIBDIR}/dpem/octave")
  # An older install's oct-file would shadow the MEX file there too.
  install(CODE "file(REMOVE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/dpem/octave/dpem_dpm.oct\")")
endif()
