find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

file(GLOB dpem_problems_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(dpem_problems ${dpem_problems_sources})
add_library(dpem::problems ALIAS dpem_problems)
target_include_directories(dpem_problems
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(dpem_problems PUBLIC dpem::dp dpem::models nlohmann_json::nlohmann_json
                                    PRIVATE tomlplusplus::tomlplusplus)
set_target_properties(dpem_problems PROPERTIES POSITION_INDEPENDENT_CODE ON)
dpem_configure_target(dpem_problems)
# The SOC-table battery's group loop takes a sqrt per pair: without errno (its argument is clamped
# at 0, so errno would never be set) the sqrt of a vector is one instruction.
set_source_files_properties(src/soc_group.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
