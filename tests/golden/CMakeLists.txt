# Golden vectors (issue 5, issue 18): the outputs of a fixed, seeded case set.
# Committed: only their hashes, per law and output field (golden_hashes.txt).
# The build writes the golden file itself (<build>/tests/golden/golden_host.bin);
# test_golden recomputes every case on the host, under ASan and on the
# Cortex-A8 under qemu, and requires the committed hashes bit for bit.
add_library(golden_cases STATIC golden_cases.c golden_hashes.c)
target_link_libraries(golden_cases PUBLIC smc_core m)
# Inputs must be bit-identical everywhere: no contraction in the generator.
target_compile_options(golden_cases PRIVATE -ffp-contract=off)

set(GOLDEN_TABLE ${CMAKE_CURRENT_SOURCE_DIR}/golden_hashes.txt)
set(GOLDEN_BIN ${CMAKE_CURRENT_BINARY_DIR}/golden_host.bin)

# golden_gen in every build (under qemu it writes the target's records).
add_executable(golden_gen golden_gen.c)
target_link_libraries(golden_gen PRIVATE golden_cases)

if(NOT CMAKE_CROSSCOMPILING)
  add_custom_command(OUTPUT ${GOLDEN_BIN}
                     COMMAND golden_gen ${GOLDEN_BIN}
                     DEPENDS golden_gen
                     COMMENT "golden_gen: the golden file of this build")
  add_custom_target(golden_file ALL DEPENDS ${GOLDEN_BIN})
  # The file the build wrote: its records against the table, its bytes against
  # the table's SHA-256 (that of the golden_host.bin once committed).
  add_test(NAME golden_file COMMAND golden_gen --check ${GOLDEN_BIN} ${GOLDEN_TABLE})
  add_test(NAME golden_file_sha256
           COMMAND ${CMAKE_COMMAND} -DGOLDEN_BIN=${GOLDEN_BIN} -DGOLDEN_TABLE=${GOLDEN_TABLE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_sha256.cmake)
  set_tests_properties(golden_file golden_file_sha256 PROPERTIES LABELS "golden")
  # After an intended change of the core's arithmetic: cmake --build build --target golden-regen
  add_custom_target(golden-regen
                    COMMAND golden_gen ${GOLDEN_BIN} --hashes ${GOLDEN_TABLE}
                    COMMAND ${CMAKE_COMMAND} -DGOLDEN_BIN=${GOLDEN_BIN} -DGOLDEN_TABLE=${GOLDEN_TABLE} -DGOLDEN_APPEND=1
                            -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_sha256.cmake
                    DEPENDS golden_gen
                    COMMENT "golden_gen: rewriting ${GOLDEN_TABLE}")
endif()

add_executable(test_golden test_golden.c)
target_link_libraries(test_golden PRIVATE golden_cases smc_test_main)
target_compile_definitions(test_golden PRIVATE
  GOLDEN_TABLE="${GOLDEN_TABLE}"
  GOLDEN_ON_TARGET=$<BOOL:${CMAKE_CROSSCOMPILING}>)
add_test(NAME golden_vectors COMMAND test_golden)
set_tests_properties(golden_vectors PROPERTIES LABELS "golden")
