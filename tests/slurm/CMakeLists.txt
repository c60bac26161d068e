# scripts/mc_slurm.sh on a real single-node Slurm on localhost (munged,
# slurmctld, slurmd started and stopped by the test). Labelled "slurm" so it
# can be left out where Slurm is absent (ctest -LE slurm); scripts/install_deps.sh
# installs slurm-wlm and munge, so it runs in `make test` on CI. "slow": not
# repeated in the sanitizer build (the Slurm daemons are not under test).
if(TARGET smc_mc AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME slurm_mc
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(slurm_mc PROPERTIES LABELS "slurm;slow" TIMEOUT 300)
endif()

# scripts/nps_slurm.sh (the NPS campaign) on the same local Slurm; needs a
# make ppz-build (skipped, 77, without). "nps": a few NPS flights.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME slurm_nps_campaign
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_nps_slurm.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_nps_campaign PROPERTIES LABELS "slurm;slow;nps" TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()
