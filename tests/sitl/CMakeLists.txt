# SITL application tests (issue 3): scenario parser, run semantics, closed
# loop, determinism, CLI error paths. Host only (the SITL is not cross-built).
if(NOT TARGET sitl_app)
  return()
endif()
find_package(Threads REQUIRED)

# mc_csv.c: smc_mc's runs CSV shares the log's column-table mechanism (t_mc_csv_columns);
# mc_check.c: a row read back is checked cell by cell (t_mc_row_check).
add_executable(test_sitl_app test_sitl_app.c ${CMAKE_CURRENT_SOURCE_DIR}/../../sw/sitl/mc/mc_csv.c
               ${CMAKE_CURRENT_SOURCE_DIR}/../../sw/sitl/mc/mc_check.c)
target_include_directories(test_sitl_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../sw/sitl/mc)
target_link_libraries(test_sitl_app PRIVATE sitl_app smc_test_main Threads::Threads)
target_compile_definitions(test_sitl_app PRIVATE SITL_CONF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../conf/sitl")

foreach(suite parser run closed_loop determinism)
  add_test(NAME sitl_${suite} COMMAND test_sitl_app ${suite})
  set_tests_properties(sitl_${suite} PROPERTIES LABELS "sitl")
endforeach()

# Command line: every error path, exit codes, messages, partial log, header.
add_test(NAME sitl_cli
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:smc_sitl>
                 ${CMAKE_CURRENT_SOURCE_DIR}/../../conf/sitl ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(sitl_cli PROPERTIES LABELS "sitl")

# Every shipped scenario loads and completes with every sliding-mode law.
add_test(NAME sitl_scenarios
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_scenarios.sh $<TARGET_FILE:smc_sitl>
                 ${CMAKE_CURRENT_SOURCE_DIR}/../../conf/sitl ${CMAKE_CURRENT_BINARY_DIR}/scen)
set_tests_properties(sitl_scenarios PROPERTIES LABELS "sitl")

# smc_sitl against an independent double-precision reference simulation of
# docs/spec/CONTROL_SPEC.md + docs/spec/SITL_INTERFACE.md (Python standard library only).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME sitl_ref_spec
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_ref_spec.sh $<TARGET_FILE:smc_sitl>
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/ref_spec)
  set_tests_properties(sitl_ref_spec PROPERTIES LABELS "sitl")
endif()

# Keys of the tuner (docs/TUNING.md): per-axis baseline gains, [law.NAME] sections.
add_executable(test_tuning_keys test_tuning_keys.c)
target_link_libraries(test_tuning_keys PRIVATE sitl_app smc_test_main)
add_test(NAME sitl_tuning_keys COMMAND test_tuning_keys)
set_tests_properties(sitl_tuning_keys PROPERTIES LABELS "sitl")

# The registry of controllers: one row per law, names both ways, adapters.
add_executable(test_controller_registry test_controller_registry.c)
target_link_libraries(test_controller_registry PRIVATE sitl_controllers smc_test_main)
add_test(NAME sitl_controller_registry COMMAND test_controller_registry)
set_tests_properties(sitl_controller_registry PROPERTIES LABELS "sitl")

# The SITL libraries depend one way, bottom first (sw/sitl/CMakeLists.txt).
set(SITL_LAYERS "")
foreach(lib smc_core sitl_physics sitl_scenario sitl_config sitl_baselines sitl_baseline_ops
            sitl_controllers sitl_app)
  list(APPEND SITL_LAYERS "${lib}=$<TARGET_FILE:${lib}>")
endforeach()
add_test(NAME sitl_layers COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.sh ${SITL_LAYERS})
set_tests_properties(sitl_layers PROPERTIES LABELS "sitl")

# Bad inputs and failed outputs, one test per case (docs/SITL.md "Bad input
# and failed outputs"): exit code, one-line message naming key, value and
# source, and earlier results left untouched.
foreach(case scenario_dir out_dev_full out_proc out_dir refused_keeps_old failed_write_keeps_old
             core_key subnormal summary_checked_first equal_outputs result_line duration_rounding
             interrupt_keeps_old divergence_reason signals repeated_option out_link closed_pipe
             ini_constructs)
  add_test(NAME sitl_bad_${case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_io.sh ${case} $<TARGET_FILE:smc_sitl>
                   ${CMAKE_CURRENT_SOURCE_DIR}/../../conf/sitl ${CMAKE_CURRENT_BINARY_DIR}/bad_io)
  set_tests_properties(sitl_bad_${case} PROPERTIES LABELS "sitl")
endforeach()

# The plot and report tools and smc_bench --help on good and bad input: bad
# input exits 2 with one line (never a traceback); good input gives PNGs.
# Skipped (77) without a python3 that has matplotlib.
if(TARGET smc_bench)
  foreach(case bench_help plot_bad plot_good report_bad report_good report_rows plot_rows direct plot_signal)
    add_test(NAME tools_${case}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_tools.sh ${case} $<TARGET_FILE:smc_sitl>
                     $<TARGET_FILE:smc_bench> ${CMAKE_CURRENT_SOURCE_DIR}/../../tools
                     ${CMAKE_CURRENT_BINARY_DIR}/tools)
    set_tests_properties(tools_${case} PROPERTIES LABELS "sitl" SKIP_RETURN_CODE 77)
  endforeach()
endif()
