# Baseline controllers for comparisons in the SITL and the step-cost benchmark
# (not flown): a Paparazzi-style Euler PID and INDI. The algorithms need only
# the core's types; their SITL adapters (run.law = pid, indi) are a library of
# their own, below the registry (sw/sitl/CMakeLists.txt).
add_library(sitl_baselines STATIC baseline_pid.c baseline_indi.c)
target_include_directories(sitl_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sitl_baselines PUBLIC smc_core m)

add_library(sitl_baseline_ops STATIC sitl_baseline_ops.c)
target_link_libraries(sitl_baseline_ops PUBLIC sitl_baselines sitl_config)

# Same float discipline as the core, so that cost and results compare fairly.
foreach(lib sitl_baselines sitl_baseline_ops)
  target_compile_options(${lib} PRIVATE -ffp-contract=off -fno-math-errno)
endforeach()
