dpem_add_library(dp)
target_link_libraries(dpem_dp PUBLIC Eigen3::Eigen PRIVATE dpem::base OpenMP::OpenMP_CXX)
# dpem/version.hpp, generated from the project's version.
target_include_directories(dpem_dp PUBLIC "$<BUILD_INTERFACE:${DPEM_GENERATED_INCLUDE_DIR}>")
# The inline and template code of the headers (look-ups, model helpers) must round as the library
# does, so that a consumer's model gives the same numbers as a built-in one: no contraction of
# a * b + c into one fused multiply-add (GCC's default outside ISO mode).
target_compile_options(dpem_dp INTERFACE
                       "$<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>")
