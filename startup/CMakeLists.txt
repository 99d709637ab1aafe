# dpem::startup: what dpem's own executables do first in main() (the OpenMP spin-count re-exec).
# Internal: linked only by the CLI and the benchmarks, neither installed nor exported, since
# restarting the process is no business of a library that other programs link.
file(GLOB dpem_startup_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(dpem_startup STATIC ${dpem_startup_sources})
add_library(dpem::startup ALIAS dpem_startup)
target_include_directories(dpem_startup PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_features(dpem_startup PUBLIC cxx_std_20)
dpem_configure_target(dpem_startup NO_EIGEN)
