find_package(Matio 1.5 REQUIRED)

dpem_add_library(models)
target_link_libraries(dpem_models PUBLIC Eigen3::Eigen PRIVATE dpem::base Matio::Matio)
# Where the reference data lies when DPEM_DATA_DIR is not set (see the top-level CMakeLists.txt).
target_compile_definitions(dpem_models PRIVATE DPEM_DEFAULT_DATA_DIR="${DPEM_DEFAULT_DATA_DIR}")
# dladdr: DataDirectory finds the data relative to the binary that holds the library.
target_link_libraries(dpem_models PRIVATE ${CMAKE_DL_LIBS})
