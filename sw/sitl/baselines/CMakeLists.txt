# Baseline controllers for comparisons in the SITL and the step-cost benchmark
# (not flown): a Paparazzi-style Euler PID and INDI. The algorithms only, on
# the core's types: the cross build (bench/) adds this directory without the
# SITL. Their SITL adapters (run.law = pid, indi) are the library
# sitl_baseline_ops of sw/sitl/CMakeLists.txt.
add_library(sitl_baselines STATIC baseline_pid.c baseline_indi.c)
target_include_directories(sitl_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sitl_baselines PUBLIC smc_core m)
# Same float discipline as the core, so that cost and results compare fairly.
target_compile_options(sitl_baselines PRIVATE -ffp-contract=off -fno-math-errno)
