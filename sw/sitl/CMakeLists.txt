# Host SITL simulator: the airborne core (smc_core, unchanged) against the
# C plant of physics/, driven by scenarios (docs/SITL.md). Libraries in the
# order of the data flow, each using only those listed before it (docs/SITL.md
# section 10; CTest sitl_layers checks it):
#   sitl_physics     plant, wind, aero, sensors, faults (physics/)
#   sitl_scenario    the scenario: data, defaults, parsing; the law names (sitl_controllers.def)
#   sitl_config      scenario -> core and mixer configurations
#   sitl_baselines   the PID and INDI algorithms (baselines/; also benchmarked)
#   sitl_baseline_ops, sitl_controllers  every law's adapter, the registry
#   sitl_app         the simulator: run loop, preflight, outputs, --describe
find_package(PkgConfig REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)

add_subdirectory(physics)

add_library(sitl_scenario STATIC
  sitl_law_names.c
  sitl_scenario.c
  sitl_scenario_number.c
  sitl_scenario_defaults.c
  sitl_scenario_store.c
  sitl_scenario_print.c
  sitl_scenario_check.c
  sitl_law_sections.c
  sitl_scenario_load.c
)
target_include_directories(sitl_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sitl_scenario PUBLIC smc_core sitl_physics PkgConfig::INIH m)

add_library(sitl_config STATIC sitl_config.c)
target_link_libraries(sitl_config PUBLIC sitl_scenario smc_core m)

add_subdirectory(baselines)
# The baselines' adapters, with the baselines' float discipline.
add_library(sitl_baseline_ops STATIC sitl_baseline_ops.c)
target_link_libraries(sitl_baseline_ops PUBLIC sitl_baselines sitl_config)
target_compile_options(sitl_baseline_ops PRIVATE -ffp-contract=off -fno-math-errno)

add_library(sitl_controllers STATIC
  sitl_smc_ops.c
  sitl_controller.c
)
target_link_libraries(sitl_controllers PUBLIC sitl_config sitl_baseline_ops)

add_library(sitl_app STATIC
  sitl_setup.c
  sitl_refusal.c
  sitl_sim.c
  sitl_log.c
  sitl_metrics.c
  sitl_columns.c
  sitl_preflight.c
  sitl_output.c
  sitl_describe.c
)
target_link_libraries(sitl_app PUBLIC sitl_controllers sitl_physics m)
# The run loop, the truth's sinks and the metrics run every tick: -O3 as
# sitl_physics (no reassociation, no contraction: the same bits; about 1.6 %
# of an smc_mc campaign's instructions, docs/SCALING.md). Not in Debug.
target_compile_options(sitl_app PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
# --describe reports the project's version.
set_source_files_properties(sitl_describe.c PROPERTIES COMPILE_DEFINITIONS SMC_VERSION="${PROJECT_VERSION}")

add_executable(smc_sitl sitl_main.c)
target_link_libraries(smc_sitl PRIVATE sitl_app)
set_target_properties(smc_sitl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sw/sitl)

# Simulated seconds per wall second, paper and full presets.
add_executable(smc_sitl_bench sitl_bench.c)
target_link_libraries(smc_sitl_bench PRIVATE sitl_app)
set_target_properties(smc_sitl_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sw/sitl)

# smc_mc, the Monte Carlo campaign driver (mc/).
add_subdirectory(mc)
