# Sliding-mode attitude control module for Paparazzi: host and target build.
cmake_minimum_required(VERSION 3.16)
project(smc_attitude VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SMC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMC_BUILD_SITL "Build the host simulator (off when cross-compiling)" ON)
if(CMAKE_CROSSCOMPILING)
  set(SMC_BUILD_SITL OFF CACHE BOOL "" FORCE)
endif()

# Warnings are errors, on host and target alike.
set(SMC_WARNINGS -Wall -Wextra -Werror -Wshadow -Wdouble-promotion -Wformat=2 -Wundef)
set(SMC_C_WARNINGS ${SMC_WARNINGS} -Wstrict-prototypes -Wmissing-prototypes)
add_compile_options("$<$<COMPILE_LANGUAGE:C>:${SMC_C_WARNINGS}>")
add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${SMC_WARNINGS}>")

if(SMC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

enable_testing()

# What flies: the law core and the mixer (no Paparazzi headers).
add_subdirectory(sw/airborne/modules/stabilization)

if(SMC_BUILD_SITL)
  add_subdirectory(sw/sitl)
endif()
add_subdirectory(bench)
add_subdirectory(tests)
