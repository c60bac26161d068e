# Step-cost benchmark (issue 5; interface in docs/spec/SITL_INTERFACE.md "Companion programs").
# Not a test: `make bench` runs it, scripts/perf_report.sh takes its figures.
# The PID baseline lives with the SITL baselines; the cross build has no SITL,
# so add that library here when nobody else did.
if(NOT TARGET sitl_baselines)
  add_subdirectory(${PROJECT_SOURCE_DIR}/sw/sitl/baselines ${PROJECT_BINARY_DIR}/sw/sitl/baselines)
endif()
add_executable(smc_bench smc_bench.c)
target_link_libraries(smc_bench PRIVATE smc_core sitl_baselines)

# Unit tests of the PID baseline (host and, in the cross build, under qemu).
add_executable(test_baseline_pid test_baseline_pid.c)
target_link_libraries(test_baseline_pid PRIVATE sitl_baselines smc_test_main)
add_test(NAME baseline_pid COMMAND test_baseline_pid)
set_tests_properties(baseline_pid PROPERTIES LABELS "baseline")

# The benchmark's fixed command line (docs/spec/SITL_INTERFACE.md): N steps of every law
# run and exit 0; bad arguments exit 2 with a message. No timing is asserted.
foreach(law smc ntsmc svntsmc svntsmc_arm svntsmc_fa ntsmc_dob svntsmc_dob smc_dob ismc intsmc pid mixer)
  add_test(NAME bench_cli_${law} COMMAND smc_bench --law ${law} --steps 1000)
  set_tests_properties(bench_cli_${law} PROPERTIES LABELS "baseline")
endforeach()
add_test(NAME bench_cli_anchors COMMAND smc_bench --anchors)
set_tests_properties(bench_cli_anchors PROPERTIES LABELS "baseline"
  PASS_REGULAR_EXPRESSION "anchor name=indi_simple host_instr_per_step=1245\nanchor name=stock_mixer host_instr_per_step=243\n")
add_test(NAME bench_cli_bad_law COMMAND smc_bench --law foo --steps 10)
add_test(NAME bench_cli_bad_steps COMMAND smc_bench --law smc --steps 12abc)
add_test(NAME bench_cli_missing_steps COMMAND smc_bench --law smc)
set_tests_properties(bench_cli_bad_law PROPERTIES LABELS "baseline" PASS_REGULAR_EXPRESSION "unknown law 'foo'")
set_tests_properties(bench_cli_bad_steps PROPERTIES LABELS "baseline" PASS_REGULAR_EXPRESSION "--steps must be an integer")
set_tests_properties(bench_cli_missing_steps PROPERTIES LABELS "baseline" PASS_REGULAR_EXPRESSION "--law and --steps go together")

# Exhaustive accuracy of the float kernels (smc_fmath.h) against double
# precision; prints the figures of docs/PERFORMANCE.md section 8. Not a test.
add_executable(smc_fmath_check smc_fmath_check.c)
target_link_libraries(smc_fmath_check PRIVATE smc_core m)
# the kernels are inline: round here exactly as in the core
target_compile_options(smc_fmath_check PRIVATE -ffp-contract=off -fno-math-errno)
