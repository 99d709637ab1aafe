# dpem::base: the general infrastructure every layer may use, the DP core included: files written
# whole or not at all, input files read within their limits, numbers as JSON, and the registry of
# parameters with their ranges, units and docs (ParameterSet: TOML read and written), which
# problems, controllers, the solver's options and run files declare theirs in. It depends on the
# standard library, nlohmann-json and toml++ (header libraries) alone.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

dpem_add_library(base NO_EIGEN)
target_link_libraries(dpem_base PUBLIC nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus)
