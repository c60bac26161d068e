# XML checks of conf/: every file against the Paparazzi DTD of its kind
# (PAPARAZZI_HOME from the environment at test time, default
# <repo>/../shared/paparazzi), and cross-checks XML <-> C sources.
get_filename_component(PPRZ_XML_REPO ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
add_test(NAME pprz_xml_dtd COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_xml.sh ${PPRZ_XML_REPO})
add_test(NAME pprz_xml_consistency COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_consistency.sh ${PPRZ_XML_REPO})
set_tests_properties(pprz_xml_dtd pprz_xml_consistency PROPERTIES LABELS "paparazzi;xml")

# One definition per parameter default, compared by value: core, airframe
# defaults, SITL scenario, module XML (test_defaults.c). Host only (it reads
# the scenario's defaults).
if(TARGET sitl_app)
  add_executable(test_defaults test_defaults.c)
  target_link_libraries(test_defaults PRIVATE sitl_app smc_test_main)
  add_test(NAME defaults_one_definition COMMAND test_defaults ${PPRZ_XML_REPO})
  set_tests_properties(defaults_one_definition PROPERTIES LABELS "xml")
endif()

# The gains' table smc_params.def against the module XML, the core's range
# check and the scenario parser (test_params.c).
if(TARGET sitl_app)
  add_executable(test_params test_params.c)
  target_link_libraries(test_params PRIVATE sitl_app smc_test_main)
  add_test(NAME params_xml COMMAND test_params ${PPRZ_XML_REPO})
  set_tests_properties(params_xml PROPERTIES LABELS "xml")
endif()
