# Physics of the host SITL: plant, wind/turbulence, aero, sensors and faults.
if(NOT TARGET sitl_physics)
  return() # the SITL is not built (cross build, or sw/sitl missing)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

function(sitl_physics_test name src)
  add_executable(test_sitl_physics_${name} ${src})
  target_link_libraries(test_sitl_physics_${name} PRIVATE sitl_physics smc_test_main)
  add_test(NAME sitl_physics_${name} COMMAND test_sitl_physics_${name})
endfunction()

sitl_physics_test(plant test_plant.c)
sitl_physics_test(wind test_wind.c)
sitl_physics_test(sensors test_sensors.c)
sitl_physics_test(aero test_aero.c)
sitl_physics_test(rng test_rng.c)

# Independent rigid-body derivative (Eigen reference), C++.
add_executable(test_sitl_physics_deriv test_deriv_eigen.cpp)
target_link_libraries(test_sitl_physics_deriv PRIVATE sitl_physics smc_test_main Eigen3::Eigen)
add_test(NAME sitl_physics_deriv COMMAND test_sitl_physics_deriv)

# The ziggurat's tables are the generator's output (tools/gen_ziggurat.py,
# 60-digit arithmetic: needs mpmath, python3-mpmath).
set(SITL_ZIG_PY "")
foreach(py /usr/bin/python3 python3)
  if(NOT SITL_ZIG_PY)
    execute_process(COMMAND ${py} -c "import mpmath" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(SITL_ZIG_PY ${py})
    endif()
  endif()
endforeach()
if(SITL_ZIG_PY)
  add_test(NAME sitl_physics_rng_tables
           COMMAND ${SITL_ZIG_PY} ${PROJECT_SOURCE_DIR}/tools/gen_ziggurat.py --check
                   ${PROJECT_SOURCE_DIR}/sw/sitl/physics/sitl_rng_zig.c)
else()
  message(WARNING "no python3 with mpmath: sitl_physics_rng_tables not registered")
endif()
