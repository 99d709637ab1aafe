# dpem_add_library(NAME): the library of one folder, as the target dpem_NAME with the alias
# dpem::NAME: sources src/*.cpp, public headers include/ (installed), internals src/ (private).
# Carries what its headers need to every consumer, in the build tree, through add_subdirectory
# and from the installed package alike.
include(GNUInstallDirs)

function(dpem_add_library name)
  # NO_EIGEN: a library that does not use Eigen (no precompiled Eigen header).
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_EIGEN" "" "")
  set(target dpem_${name})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  add_library(${target} ${sources})
  add_library(dpem::${name} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
           "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
    PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
  # The public headers use C++20 (std::span, designated initializers, concepts).
  target_compile_features(${target} PUBLIC cxx_std_20)
  # EXPORT_NAME: the installed package names it dpem::NAME, as the alias does in the build tree.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  if(arg_NO_EIGEN)
    dpem_configure_target(${target} NO_EIGEN)
  else()
    dpem_configure_target(${target})
  endif()
  if(DPEM_INSTALL)
    install(TARGETS ${target} EXPORT dpemTargets
            ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
            LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
            RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
    install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/include/"
            DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  endif()
endfunction()
