# Physics half of the host SITL: plant, wind, aero, sensors, faults, RNG (double precision).
add_library(sitl_physics STATIC
  sitl_rng.c
  sitl_plant.c
  sitl_wind.c
  sitl_aero.c
  sitl_sensors.c
  sitl_physics.c
)
target_include_directories(sitl_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# the units header (smc_units.h) is shared with the airborne core
target_include_directories(sitl_physics PRIVATE ${PROJECT_SOURCE_DIR}/sw/airborne/modules/stabilization)
target_link_libraries(sitl_physics PUBLIC m)
# No contraction: the same seed gives the same bytes on every host.
target_compile_options(sitl_physics PRIVATE -ffp-contract=off)
# The plant integration is 85 % of a Monte Carlo run: -O3 inlines the RK4
# stages into the tick (about 10 % fewer instructions; no reassociation, no
# contraction, so the same bits: docs/SCALING.md). Not in Debug (sanitizers).
target_compile_options(sitl_physics PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
