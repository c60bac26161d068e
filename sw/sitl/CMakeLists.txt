# Host SITL simulator: the airborne core (smc_core, unchanged) against the
# C plant of physics/, driven by scenarios (docs/SITL.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/CMakeLists.txt)
  add_subdirectory(physics)
endif()

add_library(sitl_app STATIC
  sitl_scenario.c
  sitl_controller.c
  sitl_law_sets.c
  sitl_setup.c
  sitl_refusal.c
  sitl_sim.c
  sitl_log.c
  sitl_metrics.c
  sitl_columns.c
  sitl_preflight.c
  sitl_output.c
)
target_include_directories(sitl_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sitl_app PUBLIC smc_core sitl_physics PkgConfig::INIH m)

# Baseline controllers (helper "robust"): their library, and, when their
# registry header exists, their ops in our registry and their keys in our
# scenario (see sitl_controller.h / sitl_scenario.h).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/CMakeLists.txt)
  add_subdirectory(baselines)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/sitl_baselines.h)
    target_compile_definitions(sitl_app PUBLIC SITL_HAVE_BASELINES=1)
    target_link_libraries(sitl_app PUBLIC sitl_baselines)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/sitl_baseline_keys.def)
    target_compile_definitions(sitl_app PUBLIC SITL_HAVE_BASELINE_KEYS=1)
  endif()
endif()

add_executable(smc_sitl sitl_main.c)
target_link_libraries(smc_sitl PRIVATE sitl_app)
set_target_properties(smc_sitl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sw/sitl)

# Simulated seconds per wall second, paper and full presets.
add_executable(smc_sitl_bench sitl_bench.c)
target_link_libraries(smc_sitl_bench PRIVATE sitl_app)
set_target_properties(smc_sitl_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sw/sitl)
