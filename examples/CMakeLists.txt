add_executable(lq_example lq_example.cpp)
target_link_libraries(lq_example PRIVATE dpem::dp)
dpem_configure_target(lq_example)

add_executable(boundary_methods boundary_methods.cpp)
target_link_libraries(boundary_methods PRIVATE dpem::dp)
dpem_configure_target(boundary_methods)

if(TARGET dpem::controllers)
  add_executable(compare_controllers compare_controllers.cpp)
  target_link_libraries(compare_controllers PRIVATE dpem::controllers)
  dpem_configure_target(compare_controllers)
endif()

# Stochastic DP: train on some cycles, run on others, beside deterministic DP.
if(TARGET dpem::sdp)
  add_executable(sdp_example sdp_example.cpp)
  target_link_libraries(sdp_example PRIVATE dpem::sdp)
  dpem_configure_target(sdp_example)
endif()

# The guide to boundary methods and forward runs: errors and whether the final box is met.
if(TARGET dpem::problems)
  add_executable(final_constraints final_constraints.cpp)
  target_link_libraries(final_constraints PRIVATE dpem::problems)
  dpem_configure_target(final_constraints)
endif()
