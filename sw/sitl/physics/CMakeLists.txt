# Physics half of the host SITL: plant, wind, aero, sensors, faults, RNG (double precision).
add_library(sitl_physics STATIC
  sitl_rng.c
  sitl_rng_zig.c
  sitl_kin.c
  sitl_plant.c
  sitl_wind.c
  sitl_aero.c
  sitl_sensors.c
  sitl_physics.c
)
target_include_directories(sitl_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The paper's test-bed constants: one definition, the core's smc_defaults.h (header only).
target_include_directories(sitl_physics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../airborne/modules/stabilization)
target_link_libraries(sitl_physics PUBLIC m)
# No contraction: the same seed gives the same bytes on every host.
# -fno-math-errno: sqrt inline without its errno branch (no value changes).
target_compile_options(sitl_physics PRIVATE -ffp-contract=off -fno-math-errno)
# The plant integration is 85 % of a Monte Carlo run: -O3 inlines the RK4
# stages into the tick (about 10 % fewer instructions; no reassociation, no
# contraction, so the same bits: docs/SCALING.md). Not in Debug (sanitizers).
target_compile_options(sitl_physics PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
