# libFuzzer harnesses (clang only: the fuzz preset). Each links the one library it fuzzes; the
# libraries are built with -fsanitize=fuzzer-no-link,address,undefined by the preset's flags, and
# with -mavx2: clang refuses the 4-double GCC vectors of problems/src/soc_group.cpp without AVX
# ("changes the ABI"), where GCC only warns.
foreach(harness cycle_csv component_map config_toml)
  add_executable(dpem_fuzz_${harness} fuzz_${harness}.cpp)
  target_compile_options(dpem_fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(dpem_fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  dpem_configure_target(dpem_fuzz_${harness})
endforeach()
target_link_libraries(dpem_fuzz_cycle_csv PRIVATE dpem::models)
target_link_libraries(dpem_fuzz_component_map PRIVATE dpem::models)
target_link_libraries(dpem_fuzz_config_toml PRIVATE dpem::problems)
