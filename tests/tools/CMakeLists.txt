# Tuning tools (docs/TUNING.md): the gain-design rule's closed forms and the
# tuner with a tiny budget over smc_mc (Python standard library only).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
set(SMC_TOOLS_DIR ${PROJECT_SOURCE_DIR}/tools)
set(SMC_CONF_SITL ${PROJECT_SOURCE_DIR}/conf/sitl)
if(TARGET smc_sitl)
  add_test(NAME tools_smc_design
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_smc_design.py ${SMC_TOOLS_DIR}
                   $<TARGET_FILE:smc_sitl> ${SMC_CONF_SITL})
else()
  add_test(NAME tools_smc_design
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_smc_design.py ${SMC_TOOLS_DIR})
endif()
set_tests_properties(tools_smc_design PROPERTIES LABELS "tools")
if(TARGET smc_sitl)
  add_test(NAME tools_equivalent_gains
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_equivalent_gains.py ${SMC_TOOLS_DIR}
                   $<TARGET_FILE:smc_sitl> ${SMC_CONF_SITL})
else()
  add_test(NAME tools_equivalent_gains
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_equivalent_gains.py ${SMC_TOOLS_DIR})
endif()
set_tests_properties(tools_equivalent_gains PROPERTIES LABELS "tools")
if(TARGET smc_mc AND TARGET smc_sitl)
  add_test(NAME tools_smc_tune
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_smc_tune.py ${SMC_TOOLS_DIR}
                   $<TARGET_FILE:smc_mc> $<TARGET_FILE:smc_sitl> ${SMC_CONF_SITL} ${CMAKE_CURRENT_BINARY_DIR}/tune)
  set_tests_properties(tools_smc_tune PROPERTIES LABELS "tools")
endif()
