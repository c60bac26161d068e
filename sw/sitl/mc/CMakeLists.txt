# Monte Carlo robustness campaign (docs/ROBUSTNESS.md, docs/SCALING.md):
# build/sw/sitl/smc_mc, fixed interface in docs/spec/SITL_INTERFACE.md.
# Added by sw/sitl (add_subdirectory(mc)).
find_package(Threads REQUIRED)
add_executable(smc_mc
  ${CMAKE_CURRENT_LIST_DIR}/smc_mc.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_cli.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_setup.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_draw.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_csv.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_check.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_out.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_meta.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_resume.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_pool.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_merge.c
  ${CMAKE_CURRENT_LIST_DIR}/mc_launch_report.c)
target_include_directories(smc_mc PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(smc_mc PRIVATE sitl_app Threads::Threads)
set_target_properties(smc_mc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sw/sitl)
# --report runs mc_report.py from the directory of the smc_mc executable
# (SMC_MC_REPORT overrides): the build copies it there with the modules it
# imports, refreshed whenever the sources change; no source path is compiled in.
set(SMC_MC_REPORT_FILES mc_report.py sitl_facts.py tool_io.py)
set(SMC_MC_REPORT_COPIES "")
foreach(f ${SMC_MC_REPORT_FILES})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/sw/sitl/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/tools/${f} ${CMAKE_BINARY_DIR}/sw/sitl/${f}
                     DEPENDS ${PROJECT_SOURCE_DIR}/tools/${f}
                     COMMENT "smc_mc: ${f} next to the executable")
  list(APPEND SMC_MC_REPORT_COPIES ${CMAKE_BINARY_DIR}/sw/sitl/${f})
endforeach()
add_custom_target(smc_mc_report_script ALL DEPENDS ${SMC_MC_REPORT_COPIES})
add_dependencies(smc_mc smc_mc_report_script)
