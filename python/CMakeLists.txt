# The Python package dpem: the compiled extension dpem._dpem and the pure-Python modules beside it
# (python/dpem). Built when pybind11 and numpy are found; importable from the build tree
# (PYTHONPATH=build/release/python) and installed by `cmake --install` into
# PREFIX/${DPEM_PYTHON_INSTALL_DIR}.

# For tests/python: whether the module exists, and why not.
set(DPEM_PYTHON_BUILT OFF CACHE INTERNAL "")
set(DPEM_PYTHON_NOT_BUILT_REASON "DPEM_BUILD_PYTHON is OFF" CACHE INTERNAL "")
# As a subproject dpem builds no bindings unless asked, and does not look for Python at all.
if(NOT PROJECT_IS_TOP_LEVEL AND NOT DPEM_BUILD_PYTHON)
  return()
endif()

# An active virtual environment is used as it is (FindPython looks there first); else the first
# python3 on PATH may be an interpreter without numpy (a pyenv shim), so Debian's own, which the
# python3-* packages serve, is preferred when it has numpy. pip passes its interpreter.
if(NOT DEFINED Python_EXECUTABLE AND NOT DEFINED PYTHON_EXECUTABLE AND NOT DEFINED ENV{VIRTUAL_ENV}
   AND EXISTS /usr/bin/python3)
  execute_process(COMMAND /usr/bin/python3 -c "import numpy" RESULT_VARIABLE dpem_numpy_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(dpem_numpy_rc EQUAL 0)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the bindings")
  endif()
endif()

set(dpem_python_found OFF)
set(dpem_python_why "")
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  # An instrumented extension does not load into Debian's uninstrumented interpreter.
  string(CONCAT dpem_python_why "a sanitizer build (CMAKE_CXX_FLAGS has -fsanitize): the "
                "extension would not load into an uninstrumented Python")
elseif(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG QUIET)
  execute_process(COMMAND "${Python_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE dpem_numpy_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT pybind11_FOUND)
    set(dpem_python_why "pybind11 (>= 2.10) not found")
  elseif(NOT dpem_numpy_rc EQUAL 0)
    set(dpem_python_why "${Python_EXECUTABLE} cannot import numpy")
  else()
    set(dpem_python_found ON)
  endif()
else()
  set(dpem_python_why "no Python interpreter with development headers found")
endif()

option(DPEM_BUILD_PYTHON "Build the Python bindings (on when pybind11 and numpy are found)"
       ${dpem_python_found})
if(NOT DPEM_BUILD_PYTHON)
  if(dpem_python_why)
    message(STATUS "dpem: Python bindings off: ${dpem_python_why}")
    set(DPEM_PYTHON_NOT_BUILT_REASON "${dpem_python_why}" CACHE INTERNAL "")
  else()
    message(STATUS "dpem: Python bindings off (DPEM_BUILD_PYTHON=OFF)")
  endif()
  return()
endif()
if(NOT dpem_python_found)
  message(FATAL_ERROR "DPEM_BUILD_PYTHON is ON, but ${dpem_python_why}")
endif()
message(STATUS "dpem: Python bindings for ${Python_EXECUTABLE} (${Python_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

file(GLOB dpem_python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
# NO_EXTRAS: no link-time optimization and no stripping (faster links, usable backtraces).
pybind11_add_module(dpem_python_extension MODULE NO_EXTRAS ${dpem_python_sources})
target_link_libraries(dpem_python_extension PRIVATE dpem::study dpem::problems dpem::controllers)
# The stochastic DP as the comparison's `sdp`, as in the command line, when SuiteSparse was found.
if(TARGET dpem::sdp)
  target_link_libraries(dpem_python_extension PRIVATE dpem::sdp)
  target_compile_definitions(dpem_python_extension PRIVATE DPEM_HAVE_SDP=1)
endif()
target_include_directories(dpem_python_extension PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
# The package folder in the build tree: python/dpem/ with _dpem*.so beside the .py files.
set(dpem_package_dir "${CMAKE_CURRENT_BINARY_DIR}/dpem")
set_target_properties(dpem_python_extension PROPERTIES
  OUTPUT_NAME _dpem
  LIBRARY_OUTPUT_DIRECTORY "${dpem_package_dir}")
dpem_configure_target(dpem_python_extension PRECOMPILE <pybind11/pybind11.h> <pybind11/numpy.h>
                      <pybind11/stl.h> <nlohmann/json.hpp>)
# pybind11's headers trip -Wshadow and -Wconversion; they are not this project's code.
target_compile_options(dpem_python_extension PRIVATE -Wno-shadow -Wno-conversion)

# The pure-Python modules are copied next to the extension at build time (so an edit shows up
# after the next build, and the build tree holds one importable package).
file(GLOB_RECURSE dpem_python_files CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/dpem"
     "${CMAKE_CURRENT_SOURCE_DIR}/dpem/*.py")
set(dpem_python_copies "")
foreach(f ${dpem_python_files})
  add_custom_command(OUTPUT "${dpem_package_dir}/${f}"
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different
                             "${CMAKE_CURRENT_SOURCE_DIR}/dpem/${f}" "${dpem_package_dir}/${f}"
                     DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/dpem/${f}"
                     COMMENT "python/dpem/${f}")
  list(APPEND dpem_python_copies "${dpem_package_dir}/${f}")
endforeach()
add_custom_target(dpem_python_package ALL DEPENDS ${dpem_python_copies})
add_dependencies(dpem_python_extension dpem_python_package)

# `cmake --install` puts the package where this interpreter's prefix scheme has its platform
# modules, relative to the install prefix (lib/python3.11/site-packages for CPython 3.11; a
# virtual environment's prefix is its own). `pip install .` (pyproject.toml) chooses by itself.
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
          "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '/P', 'base': '/P'}), '/P'))"
  OUTPUT_VARIABLE dpem_python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE dpem_platlib_rc)
if(NOT dpem_platlib_rc EQUAL 0 OR dpem_python_platlib STREQUAL "")
  set(dpem_python_platlib "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages")
endif()
set(DPEM_PYTHON_INSTALL_DIR "${dpem_python_platlib}"
    CACHE STRING "Where `cmake --install` puts the dpem package, relative to the prefix")
if(DPEM_INSTALL)
  install(TARGETS dpem_python_extension LIBRARY DESTINATION "${DPEM_PYTHON_INSTALL_DIR}/dpem")
  install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/dpem/" DESTINATION "${DPEM_PYTHON_INSTALL_DIR}/dpem"
          FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
endif()

set(DPEM_PYTHON_BUILT ON CACHE INTERNAL "")
set(DPEM_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" CACHE INTERNAL "")
set(DPEM_PYTHON_PACKAGE_PARENT "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL "")
