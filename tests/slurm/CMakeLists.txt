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
# mc_slurm.sh's own refusals of -n, checked before Slurm is needed (no daemons).
add_test(NAME slurm_args COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_args.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_args PROPERTIES LABELS "robustness")
