# dpem::study: one run described (the run file) and run (a solve, a comparison, a sweep's point),
# the layer the command line, Python and sweeps share; above problems, controllers and sdp.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

dpem_add_library(study)
target_link_libraries(dpem_study PUBLIC dpem::problems dpem::controllers nlohmann_json::nlohmann_json
                                 PRIVATE tomlplusplus::tomlplusplus)
# The stochastic DP among the controllers when SuiteSparse was found.
if(TARGET dpem::sdp)
  target_link_libraries(dpem_study PUBLIC dpem::sdp)
  target_compile_definitions(dpem_study PRIVATE DPEM_HAVE_SDP=1)
endif()
