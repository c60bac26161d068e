# The libFuzzer harnesses (docs/ROBUSTNESS.md "Fuzzing"), each built two ways
# from the same source:
# - always, with the replay driver fuzz_replay_main.c: a CTest runs the
#   committed corpus (every seed and reproducer) through the normal gcc
#   build and its ASan+UBSan variant;
# - with -DSMC_FUZZ=ON (clang, scripts/fuzz.sh), linked with libFuzzer, as
#   <build>/fuzz_NAME (fuzz.sh runs it there, beside its corpus and crashes).
function(smc_fuzz_harness name lib)
  add_executable(fuzz_replay_${name} fuzz_${name}.c fuzz_replay_main.c)
  target_include_directories(fuzz_replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${lib} m)
  add_test(NAME robustness_fuzz_replay_${name}
           COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus_${name})
  set_tests_properties(robustness_fuzz_replay_${name} PROPERTIES LABELS "robustness")
  if(SMC_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.c)
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(fuzz_${name} PRIVATE ${lib} m)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  endif()
endfunction()

# smc_step + smc_mixer_run: the flying code (smc_core, as it flies).
smc_fuzz_harness(step smc_core)
# The scenario parser: host only (the SITL is not cross-built).
if(TARGET sitl_app)
  smc_fuzz_harness(scenario sitl_app)
endif()
