# Unit tests of the airborne sliding-mode core (CONTROL_SPEC sections 1-6).
# Every expected value is computed in the tests from the spec's closed forms
# (double precision, Eigen for the mixer), never from the core's code.

function(smc_core_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE smc_core smc_test_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

smc_core_test(test_core_math test_math.c)
smc_core_test(test_core_fmath test_fmath.c)
smc_core_test(test_core_law test_law.c)
smc_core_test(test_core_slope test_slope.c)
smc_core_test(test_core_config test_config.c)
smc_core_test(test_core_controller test_controller.c)
smc_core_test(test_core_bad_input test_bad_input.c)
smc_core_test(test_core_lyapunov test_lyapunov.c)
smc_core_test(test_core_sweep test_sweep.c)
smc_core_test(test_core_closed_loop test_closed_loop.c)
smc_core_test(test_core_dob test_dob.c)
smc_core_test(test_core_units test_units.c)

find_package(Eigen3 REQUIRED NO_MODULE)
smc_core_test(test_core_mixer test_mixer.cpp)
target_link_libraries(test_core_mixer PRIVATE Eigen3::Eigen)

add_test(NAME core_math COMMAND test_core_math)
add_test(NAME core_fmath COMMAND test_core_fmath)
add_test(NAME core_law COMMAND test_core_law)
add_test(NAME core_slope COMMAND test_core_slope)
add_test(NAME core_config COMMAND test_core_config)
add_test(NAME core_controller COMMAND test_core_controller)
add_test(NAME core_bad_input COMMAND test_core_bad_input)
if(CMAKE_CROSSCOMPILING)
  # under qemu-arm double-precision math is emulated slowly: a coarser grid
  add_test(NAME core_lyapunov COMMAND test_core_lyapunov 2 12)
else()
  add_test(NAME core_lyapunov COMMAND test_core_lyapunov)
endif()
add_test(NAME core_mixer COMMAND test_core_mixer)
add_test(NAME core_closed_loop COMMAND test_core_closed_loop)
add_test(NAME core_dob COMMAND test_core_dob)
add_test(NAME core_units COMMAND test_core_units)
# The random sweep: 1e5 inputs always (also under the sanitizers), 1e6 as "slow".
add_test(NAME core_sweep COMMAND test_core_sweep 100000 20261212)
add_test(NAME core_sweep_1e6 COMMAND test_core_sweep 1000000 1)
set_tests_properties(core_sweep_1e6 PROPERTIES LABELS slow)
