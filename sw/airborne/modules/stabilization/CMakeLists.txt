# The airborne core: the exact bytes that fly, linked by tests, SITL and bench.
add_library(smc_core STATIC
  smc_math.c
  smc_fmath.c
  smc_config.c
  smc_slope.c
  smc_dob.c
  smc_incr.c
  smc_surface.c
  smc_inversion.c
  smc_controller.c
  smc_mixer.c
  # the attitude reference model of the Paparazzi glue is plain float code too
  smc_ref_model.c
  # the identification manoeuvre (docs/TUNING.md section 1)
  smc_ident.c
)
target_include_directories(smc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(smc_core PUBLIC m)
# Single precision throughout; no contraction so host and target round alike.
target_compile_options(smc_core PRIVATE -ffp-contract=off -fno-math-errno)
# Compiled for size (issue 21): the configuration's defaults and validation
# run at set-up, never in the tick; smc_fmath.c holds the kernels'
# out-of-range paths (0, subnormal, huge, Inf, NaN inputs) and the one
# out-of-line copy of tanh and the signed power that the slope's arming and
# set-up call (the kernels of the ordinary tick are inline in smc_fmath.h);
# smc_incr.c, the incremental laws, is smaller and on the Cortex-A8 also
# faster at -Os (docs/PERFORMANCE.md 4.8). The same values (golden, config tests).
set_source_files_properties(smc_config.c smc_fmath.c smc_incr.c PROPERTIES COMPILE_OPTIONS -Os)
