# scripts/mc_slurm.sh on a real single-node Slurm on localhost (munged,
# slurmctld, slurmd started and stopped by the test). Labelled "slurm" so it
# can be left out where Slurm is absent (ctest -LE slurm); scripts/install_deps.sh
# installs slurm-wlm and munge, so it runs in `make test` on CI. "slow": not
# repeated in the sanitizer build (the Slurm daemons are not under test).
if(TARGET smc_mc AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME slurm_mc
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(slurm_mc PROPERTIES LABELS "slurm;slow" TIMEOUT 300)
  # scripts/tune_slurm.sh with a stand-in smc_mc (needs numpy and cmaes: /usr/bin/python3 on Debian).
  execute_process(COMMAND /usr/bin/python3 -c "import numpy, cmaes" RESULT_VARIABLE smc_tune_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(smc_tune_rc EQUAL 0)
    add_test(NAME slurm_tune
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                     tune /usr/bin/python3)
    set_tests_properties(slurm_tune PROPERTIES LABELS "slurm;slow" TIMEOUT 300 RUN_SERIAL TRUE)
  endif()
endif()
# mc_slurm.sh's own refusals of -n, checked before Slurm is needed (no daemons).
add_test(NAME slurm_args COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_args.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_args PROPERTIES LABELS "robustness")

# scripts/nps_slurm.sh (the NPS campaign) on the same local Slurm; needs a
# make ppz-build (skipped, 77, without). "nps": a few NPS flights.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME slurm_nps_campaign
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_nps_slurm.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_nps_campaign PROPERTIES LABELS "slurm;slow;nps" TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()
