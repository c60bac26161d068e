# Each test area owns its sub-directory.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

# The one unit-test runner (test_main.h, on check): every C and C++ unit-test
# executable links this target instead of check itself. (bench/, added
# before this directory, links it too: CMake resolves target names when it
# generates the build, not when it reads the line.)
add_library(smc_test_main INTERFACE)
target_include_directories(smc_test_main INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(smc_test_main INTERFACE PkgConfig::CHECK m)

foreach(area core sitl_physics sitl paparazzi golden robustness fuzz xml tools slurm)
  add_subdirectory(${area})
endforeach()
