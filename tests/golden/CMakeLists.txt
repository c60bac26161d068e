# Golden vectors (issue 5): host outputs of a fixed, seeded case set are
# committed in golden_host.bin; test_golden recomputes them on the host
# (bit-exact) and, in the cross build, on the Cortex-A8 under qemu (bounded).
add_library(golden_cases STATIC golden_cases.c)
target_link_libraries(golden_cases PUBLIC smc_core m)
# Inputs must be bit-identical everywhere: no contraction in the generator.
target_compile_options(golden_cases PRIVATE -ffp-contract=off)

if(NOT CMAKE_CROSSCOMPILING)
  # Regenerate with: <build>/tests/golden/golden_gen tests/golden/golden_host.bin
  add_executable(golden_gen golden_gen.c)
  target_link_libraries(golden_gen PRIVATE golden_cases)
endif()

add_executable(test_golden test_golden.c)
target_link_libraries(test_golden PRIVATE golden_cases smc_test_main)
target_compile_definitions(test_golden PRIVATE
  GOLDEN_FILE="${CMAKE_CURRENT_SOURCE_DIR}/golden_host.bin"
  GOLDEN_ON_TARGET=$<BOOL:${CMAKE_CROSSCOMPILING}>)
add_test(NAME golden_vectors COMMAND test_golden)
set_tests_properties(golden_vectors PROPERTIES LABELS "golden")
