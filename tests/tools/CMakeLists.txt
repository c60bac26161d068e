# Tuning tools (docs/TUNING.md): the gain-design rule's closed forms and the
# tuner with a tiny budget over smc_mc (Python standard library only).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
set(SMC_TOOLS_DIR ${PROJECT_SOURCE_DIR}/tools)
# The tuner needs numpy and cmaes (python3-numpy, python3-cmaes), the
# statistics numpy: the first interpreter that has them (Debian's /usr/bin/python3
# when python3 on PATH is another one).
set(SMC_TUNE_PY "")
foreach(py ${Python3_EXECUTABLE} /usr/bin/python3 python3)
  if(NOT SMC_TUNE_PY AND py)
    execute_process(COMMAND ${py} -c "import numpy, cmaes" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(SMC_TUNE_PY ${py})
    endif()
  endif()
endforeach()
if(NOT SMC_TUNE_PY)
  message(WARNING "no python3 with numpy and cmaes: tuner tests not registered (scripts/install_deps.sh)")
endif()
set(SMC_CONF_SITL ${PROJECT_SOURCE_DIR}/conf/sitl)
# The tools take the simulator's facts from smc_sitl --describe: the tests of
# the tools that do are registered where smc_sitl is built (not in the cross
# build, where the tools, host Python, would have no host simulator to ask).
if(TARGET smc_sitl)
  add_test(NAME tools_smc_design
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_smc_design.py ${SMC_TOOLS_DIR}
                   $<TARGET_FILE:smc_sitl> ${SMC_CONF_SITL})
  set_tests_properties(tools_smc_design PROPERTIES LABELS "tools")
  add_test(NAME tools_equivalent_gains
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_equivalent_gains.py ${SMC_TOOLS_DIR}
                   $<TARGET_FILE:smc_sitl> ${SMC_CONF_SITL})
  set_tests_properties(tools_equivalent_gains PROPERTIES LABELS "tools")
endif()
if(TARGET smc_mc AND TARGET smc_sitl AND SMC_TUNE_PY)
  add_test(NAME tools_smc_tune
           COMMAND ${SMC_TUNE_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_smc_tune.py ${SMC_TOOLS_DIR}
                   $<TARGET_FILE:smc_mc> $<TARGET_FILE:smc_sitl> ${SMC_CONF_SITL} ${CMAKE_CURRENT_BINARY_DIR}/tune)
  set_tests_properties(tools_smc_tune PROPERTIES LABELS "tools")
endif()
# The tuner's failure classes against a stand-in smc_mc; the tuner reads the
# simulator's facts from smc_sitl --describe, so only where smc_sitl is built
# (not in the cross-compiled build).
if(SMC_TUNE_PY AND TARGET smc_sitl)
  add_test(NAME tools_tune_failures
           COMMAND ${SMC_TUNE_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_tune_failures.py ${SMC_TOOLS_DIR}
                   ${SMC_CONF_SITL} ${PROJECT_SOURCE_DIR}/scripts ${CMAKE_CURRENT_BINARY_DIR}/tune_failures)
  set_tests_properties(tools_tune_failures PROPERTIES LABELS "tools" TIMEOUT 1200)
endif()
if(SMC_TUNE_PY)
  add_test(NAME tools_paired_stats
           COMMAND ${SMC_TUNE_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_paired_stats.py ${SMC_TOOLS_DIR})
  set_tests_properties(tools_paired_stats PROPERTIES LABELS "tools" TIMEOUT 1200)
  add_test(NAME tools_stream_compare
           COMMAND ${SMC_TUNE_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_stream_compare.py ${SMC_TOOLS_DIR})
  set_tests_properties(tools_stream_compare PROPERTIES LABELS "tools")
endif()
if(SMC_TUNE_PY AND TARGET smc_sitl)
  add_test(NAME tools_tuning_report
           COMMAND ${SMC_TUNE_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_tuning_report.py ${SMC_TOOLS_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/tuning_report)
  set_tests_properties(tools_tuning_report PROPERTIES LABELS "tools" TIMEOUT 1200)
endif()

# Identification (docs/TUNING.md section 1): tools/smc_identify.py and the
# short SITL Monte Carlo of make identify-demo; they need numpy and scipy.
set(SMC_SCIPY_PY "")
foreach(py ${Python3_EXECUTABLE} /usr/bin/python3 python3)
  if(NOT SMC_SCIPY_PY AND py)
    execute_process(COMMAND ${py} -c "import numpy, scipy.optimize, scipy.signal" RESULT_VARIABLE rc
                    OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(SMC_SCIPY_PY ${py})
    endif()
  endif()
endforeach()
if(SMC_SCIPY_PY AND TARGET smc_sitl)
  add_test(NAME tools_smc_identify
           COMMAND ${SMC_SCIPY_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_smc_identify.py ${SMC_TOOLS_DIR}
                   $<TARGET_FILE:smc_sitl> ${SMC_CONF_SITL} ${CMAKE_CURRENT_BINARY_DIR}/identify)
  add_test(NAME tools_identify_demo
           COMMAND ${SMC_SCIPY_PY} ${SMC_TOOLS_DIR}/identify_demo.py --sitl $<TARGET_FILE:smc_sitl>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/identify_demo --n 6 --n-eval 3
                   --laws smc,ntsmc,ntsmc_dob,pid,indi --check)
  # every command of docs/TUNING.md section 1, as written (the tuner at a small budget)
  add_test(NAME tools_tuning_quickstart
           COMMAND ${SMC_SCIPY_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_tuning_quickstart.py ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/quickstart)
  set_tests_properties(tools_smc_identify tools_identify_demo tools_tuning_quickstart PROPERTIES LABELS "tools")
endif()

# Tables of the docs that a script prints (issue 18): the script's output and
# the committed text must agree.
if(TARGET smc_sitl)
  add_test(NAME pid_tuning_table
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_table.py
                   ${PROJECT_SOURCE_DIR}/docs/PERFORMANCE.md --
                   ${Python3_EXECUTABLE} ${SMC_TOOLS_DIR}/pid_tuning_check.py --sitl $<TARGET_FILE:smc_sitl> --markdown)
  set_tests_properties(pid_tuning_table PROPERTIES LABELS "tools")
endif()

# The campaign figures of README.md, docs/ROBUSTNESS.md and docs/TUNING.md
# (generated blocks) against the committed summaries they are made from:
# tools/docs_tables.py --check, and the script on edited copies (issue 18).
add_test(NAME docs_tables
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_docs_tables.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/docs_tables)
set_tests_properties(docs_tables PROPERTIES LABELS "tools;docs")

# --describe against what the programs do and the C sources, and every tool
# that reads a fact against the binary (issue 18).
if(TARGET smc_sitl AND TARGET smc_mc AND SMC_TUNE_PY)
  add_test(NAME tools_facts
           COMMAND ${SMC_TUNE_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_facts.py $<TARGET_FILE:smc_sitl>
                   $<TARGET_FILE:smc_mc> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/facts)
  set_tests_properties(tools_facts PROPERTIES LABELS "tools")
endif()

# Every tool reads the simulator's facts from smc_sitl --describe
# (tools/sitl_facts.py): the tests give them this build's executable.
if(TARGET smc_sitl)
  get_property(smc_tools_tests DIRECTORY PROPERTY TESTS)
  set_property(TEST ${smc_tools_tests} APPEND PROPERTY ENVIRONMENT SMC_SITL=$<TARGET_FILE:smc_sitl>)
endif()
