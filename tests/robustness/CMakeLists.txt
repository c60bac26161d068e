# Robustness campaign tests (issue 6): baselines, faults, Monte Carlo determinism.
set(SMC_BASELINE_DIR ${PROJECT_SOURCE_DIR}/sw/sitl/baselines)

# INDI baseline: pure algorithm, compiled straight from its source so the
# test does not depend on the SITL being configured.
add_executable(test_indi test_indi.c ${SMC_BASELINE_DIR}/baseline_indi.c)
target_include_directories(test_indi PRIVATE ${SMC_BASELINE_DIR})
target_link_libraries(test_indi PRIVATE smc_core smc_test_main)
add_test(NAME robustness_indi COMMAND test_indi)
set_tests_properties(robustness_indi PROPERTIES LABELS "robustness")

# Fault scenarios (conf/sitl/fault_*.ini) flown by every law, against the
# outcomes documented in docs/ROBUSTNESS.md.
if(TARGET sitl_app)
  add_executable(test_faults test_faults.c)
  target_link_libraries(test_faults PRIVATE sitl_app smc_test_main)
  target_compile_definitions(test_faults PRIVATE SITL_CONF_DIR="${PROJECT_SOURCE_DIR}/conf/sitl")
  add_test(NAME robustness_faults COMMAND test_faults)
  set_tests_properties(robustness_faults PROPERTIES LABELS "robustness")
endif()

# Monte Carlo driver: determinism across --jobs, paired draws, CLI errors,
# report (smc_mc is defined by sw/sitl/mc, part of the SITL build).
if(TARGET smc_mc)
  add_test(NAME robustness_mc
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_mc.sh $<TARGET_FILE:smc_mc>
                   ${PROJECT_SOURCE_DIR}/conf/sitl ${CMAKE_CURRENT_BINARY_DIR}/mc)
  set_tests_properties(robustness_mc PROPERTIES LABELS "robustness")
  # Streaming, interrupt + resume, shards + merge, refusals before any run.
  add_test(NAME robustness_mc_stream
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_mc_stream.sh $<TARGET_FILE:smc_mc>
                   ${PROJECT_SOURCE_DIR}/conf/sitl ${CMAKE_CURRENT_BINARY_DIR}/mc_stream)
  set_tests_properties(robustness_mc_stream PROPERTIES LABELS "robustness")
  # Content-checked resume and merge, locks, signals, closed pipes (bad-input table of docs/SCALING.md 2).
  add_test(NAME robustness_mc_integrity
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_mc_integrity.sh $<TARGET_FILE:smc_mc>
                   ${PROJECT_SOURCE_DIR}/conf/sitl ${CMAKE_CURRENT_BINARY_DIR}/mc_integrity)
  set_tests_properties(robustness_mc_integrity PROPERTIES LABELS "robustness")
  # A disk full mid-write (a 64 KiB tmpfs; skipped, 77, where it cannot be mounted).
  add_test(NAME robustness_full_disk
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_full_disk.sh $<TARGET_FILE:smc_mc> $<TARGET_FILE:smc_sitl>
                   ${PROJECT_SOURCE_DIR}/conf/sitl ${CMAKE_CURRENT_BINARY_DIR}/full_disk)
  set_tests_properties(robustness_full_disk PROPERTIES LABELS "robustness" SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()

# The committed campaign summaries (docs/robustness/*/summary.md) against a
# fresh scripts/mc.sh: every campaign, 200 runs per law (about 90 CPU s).
if(TARGET smc_mc AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME robustness_summaries
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_summaries.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/summaries)
  set_tests_properties(robustness_summaries PROPERTIES LABELS "robustness;slow" TIMEOUT 1800)
  # The single-run fault tables of docs/ROBUSTNESS.md 3 (about 20 CPU s).
  add_test(NAME robustness_fault_table
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_fault_table.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/fault_table)
  set_tests_properties(robustness_fault_table PROPERTIES LABELS "robustness" TIMEOUT 600)
  # The fault and tuning tables (docs/robustness/fault_mc/, docs/tuning/tables_tuned.md)
  # against fresh campaigns at the committed size: several CPU minutes each
  # (docs/ROBUSTNESS.md 2), so label "campaign": `make test` leaves them out,
  # .ci/run and `make test-campaign` run them.
  foreach(what fault_mc tuning)
    add_test(NAME campaign_${what}_tables
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_tables.sh ${what} ${CMAKE_BINARY_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/campaign_${what})
    set_tests_properties(campaign_${what}_tables PROPERTIES LABELS "robustness;slow;campaign" TIMEOUT 3600)
  endforeach()
endif()
