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

# Independent rigid-body derivative (Eigen reference), C++.
add_executable(test_sitl_physics_deriv test_deriv_eigen.cpp)
target_link_libraries(test_sitl_physics_deriv PRIVATE sitl_physics smc_test_main Eigen3::Eigen)
add_test(NAME sitl_physics_deriv COMMAND test_sitl_physics_deriv)
