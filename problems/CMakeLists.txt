find_package(nlohmann_json 3.10 REQUIRED)

dpem_add_library(problems)
target_link_libraries(dpem_problems PUBLIC dpem::base dpem::dp dpem::models nlohmann_json::nlohmann_json)
# The SOC-table battery's group loop takes a sqrt per pair: without errno (its argument is clamped
# at 0, so errno would never be set) the sqrt of a vector is one instruction.
# (The precompiled header, built with errno, would not match its flags.)
set_source_files_properties(src/soc_group.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno"
                            SKIP_PRECOMPILE_HEADERS ON)
