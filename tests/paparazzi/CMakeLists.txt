# Paparazzi integration tests: the SMC stabilization glue and the SMC motor
# mixing module, compiled against the in-repo shim of the Paparazzi API
# (tests/paparazzi/shim), plus a compile check against a real Paparazzi
# tree when PAPARAZZI_HOME points to one.

get_filename_component(PPRZ_REPO ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(PPRZ_AIRBORNE ${PPRZ_REPO}/sw/airborne)
set(PPRZ_SHIM ${CMAKE_CURRENT_SOURCE_DIR}/shim)

# The SITL's physics (paper plant). Built by sw/sitl normally; when the SITL
# is off (cross builds) compile its sources here.
if(NOT TARGET sitl_physics)
  file(GLOB PPRZ_PHYSICS_SRC ${PPRZ_REPO}/sw/sitl/physics/*.c)
  add_library(pprz_sitl_physics STATIC ${PPRZ_PHYSICS_SRC})
  target_include_directories(pprz_sitl_physics PUBLIC ${PPRZ_REPO}/sw/sitl/physics)
  target_include_directories(pprz_sitl_physics PRIVATE ${PPRZ_REPO}/sw/airborne/modules/stabilization) # smc_defaults.h
  target_link_libraries(pprz_sitl_physics PUBLIC m)
  target_compile_options(pprz_sitl_physics PRIVATE -ffp-contract=off)
  set(PPRZ_PHYSICS pprz_sitl_physics)
else()
  set(PPRZ_PHYSICS sitl_physics)
endif()

# One build of both modules + shim per airframe configuration (the airframe
# defines are compile-time, as in Paparazzi). smc_ref_model.c, which has no
# Paparazzi header, comes with smc_core.
function(pprz_modules name)
  add_library(${name} STATIC
    ${PPRZ_AIRBORNE}/modules/stabilization/stabilization_attitude_smc.c
    ${PPRZ_AIRBORNE}/modules/actuators/smc_motor_mixing.c
    ${PPRZ_SHIM}/pprz_shim.c)
  target_include_directories(${name} PUBLIC ${PPRZ_SHIM} ${PPRZ_AIRBORNE} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PUBLIC PERIODIC_TELEMETRY=1 USE_SMC_MOTOR_MIXING=1 ${ARGN})
  target_compile_options(${name} PRIVATE -ffp-contract=off)
  target_link_libraries(${name} PUBLIC smc_core m)
endfunction()

# The mixer alone, without the stabilization glue: it links only if the
# mixer reads nothing of the stabilization (its safe request is pushed in).
add_library(pprz_mod_mixer STATIC
  ${PPRZ_AIRBORNE}/modules/actuators/smc_motor_mixing.c
  ${PPRZ_SHIM}/pprz_shim.c)
target_include_directories(pprz_mod_mixer PUBLIC ${PPRZ_SHIM} ${PPRZ_AIRBORNE} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pprz_mod_mixer PUBLIC PERIODIC_TELEMETRY=1 USE_SMC_MOTOR_MIXING=1)
target_compile_options(pprz_mod_mixer PRIVATE -ffp-contract=off)
target_link_libraries(pprz_mod_mixer PUBLIC smc_core m)

pprz_modules(pprz_mod_bypass STABILIZATION_SMC_USE_REF=0)
pprz_modules(pprz_mod_ref)
pprz_modules(pprz_mod_flight STABILIZATION_SMC_TESTBED=0 SMC_MOTOR_MIXING_FAILSAFE_THRUST=4.0)
pprz_modules(pprz_mod_bad STABILIZATION_SMC_XI_PHI=-1.0 STABILIZATION_SMC_T_MAX=INFINITY)
pprz_modules(pprz_mod_bad_ref STABILIZATION_SMC_REF_OMEGA_P=0.0 STABILIZATION_SMC_REF_ZETA_R=-1.0
             STABILIZATION_SMC_REF_MAX_QDOT=40.0)

function(pprz_test name src lib)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -ffp-contract=off)
  target_link_libraries(${name} PRIVATE ${lib} smc_test_main ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS paparazzi)
endfunction()

pprz_test(pprz_ref_model test_ref_model.c pprz_mod_ref)
pprz_test(pprz_glue_loop test_glue_loop.c pprz_mod_bypass ${PPRZ_PHYSICS})
pprz_test(pprz_glue test_glue.c pprz_mod_ref ${PPRZ_PHYSICS})
pprz_test(pprz_settings test_settings.c pprz_mod_ref)
pprz_test(pprz_mixer_testbed test_mixer_module.c pprz_mod_mixer)
pprz_test(pprz_mixer_flight test_mixer_flight.c pprz_mod_flight)
pprz_test(pprz_glue_flight test_glue_flight.c pprz_mod_flight)
pprz_test(pprz_bad_airframe test_bad_airframe.c pprz_mod_bad)
pprz_test(pprz_bad_ref test_bad_ref.c pprz_mod_bad_ref)

# Golden run of the glue and the mixer module, bit for bit, per airframe
# configuration (host only: under qemu the Cortex-A8's libm may round
# differently, which the golden vectors bound there too). The hashes
# pin the float kernels of docs/PERFORMANCE.md section 8 and the reference
# model's yaw wrap through smc_wrap_pi; a deliberate change commits new ones.
if(NOT CMAKE_CROSSCOMPILING)
  foreach(cfg "ref;0xb935e3995f0cd4ba" "bypass;0x8a8d41a6528d9eaa" "flight;0xfd0acb079a463e95")
    list(GET cfg 0 mod)
    list(GET cfg 1 h)
    pprz_test(pprz_glue_golden_${mod} test_glue_golden.c pprz_mod_${mod})
    target_compile_definitions(pprz_glue_golden_${mod} PRIVATE GLUE_GOLDEN_HASH=${h}ull)
  endforeach()
endif()

# Compile both modules against the real Paparazzi headers when
# PAPARAZZI_HOME (environment, at test time) is a full tree; exit 77 = skip.
add_test(NAME pprz_real_headers
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_real_headers.sh
          ${CMAKE_C_COMPILER} ${PPRZ_REPO} ${CMAKE_CURRENT_SOURCE_DIR}/real)
set_tests_properties(pprz_real_headers PROPERTIES SKIP_RETURN_CODE 77 LABELS paparazzi)

# make install: files land at the matching paths; non-Paparazzi dirs refused.
add_test(NAME pprz_install COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PPRZ_REPO})
set_tests_properties(pprz_install PROPERTIES LABELS paparazzi)

# tools/ppz_log_plot.py: a sample flight log written by the test, and the NPS
# flight logs of make nps-test when they exist (needs matplotlib and numpy).
set(PPZ_PLOT_PY "")
foreach(py ${Python3_EXECUTABLE} /usr/bin/python3 python3)
  if(NOT PPZ_PLOT_PY AND py)
    execute_process(COMMAND ${py} -c "import matplotlib, numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(PPZ_PLOT_PY ${py})
    endif()
  endif()
endforeach()
if(PPZ_PLOT_PY)
  add_test(NAME pprz_log_plot COMMAND ${PPZ_PLOT_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_ppz_log_plot.py
           ${PPRZ_REPO} ${PPRZ_REPO}/out/nps/logs)
  set_tests_properties(pprz_log_plot PROPERTIES LABELS paparazzi)
  if(TARGET smc_sitl) # plot_sitl.py reads the log's columns from smc_sitl --describe
    set_property(TEST pprz_log_plot APPEND PROPERTY ENVIRONMENT SMC_SITL=$<TARGET_FILE:smc_sitl>)
  endif()
endif()

# The real firmware of make ppz-build links the SMC modules and not the stock
# ones (nm); skipped without a ppz-build.
add_test(NAME pprz_ap_elf COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_ap_elf.sh ${PPRZ_REPO})
set_tests_properties(pprz_ap_elf PROPERTIES LABELS paparazzi SKIP_RETURN_CODE 77)

# The identification manoeuvre's glue (module stabilization_smc_ident) in the
# SMC glue's loop: the SMC glue and the mixer built with it enabled.
add_library(pprz_mod_ident STATIC
  ${PPRZ_AIRBORNE}/modules/stabilization/stabilization_attitude_smc.c
  ${PPRZ_AIRBORNE}/modules/stabilization/stabilization_smc_ident.c
  ${PPRZ_AIRBORNE}/modules/actuators/smc_motor_mixing.c
  ${PPRZ_SHIM}/pprz_shim.c)
target_include_directories(pprz_mod_ident PUBLIC ${PPRZ_SHIM} ${PPRZ_AIRBORNE} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pprz_mod_ident PUBLIC PERIODIC_TELEMETRY=1 USE_SMC_MOTOR_MIXING=1
                           USE_STABILIZATION_SMC_IDENT=1)
target_compile_options(pprz_mod_ident PRIVATE -ffp-contract=off)
target_link_libraries(pprz_mod_ident PUBLIC smc_core m)
pprz_test(pprz_glue_ident test_glue_ident.c pprz_mod_ident ${PPRZ_PHYSICS})
# The NPS campaign's draws, JSBSim model variants and report (no simulator).
if(PPZ_PLOT_PY)
  add_test(NAME pprz_nps_campaign COMMAND ${PPZ_PLOT_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_nps_campaign.py ${PPRZ_REPO})
  set_tests_properties(pprz_nps_campaign PROPERTIES LABELS paparazzi)
  # make nps-identify's vehicle home, truth, airframe variants and report (no simulator)
  add_test(NAME pprz_nps_identify COMMAND ${PPZ_PLOT_PY} ${CMAKE_CURRENT_SOURCE_DIR}/test_nps_identify.py ${PPRZ_REPO})
  set_tests_properties(pprz_nps_identify PROPERTIES LABELS paparazzi)
endif()
