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
  ${CMAKE_CURRENT_LIST_DIR}/mc_report.c)
target_include_directories(smc_mc PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(smc_mc PRIVATE sitl_app Threads::Threads)
# Where --report finds tools/mc_report.py (overridable with SMC_MC_REPORT).
target_compile_definitions(smc_mc PRIVATE SMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(smc_mc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/sw/sitl)
