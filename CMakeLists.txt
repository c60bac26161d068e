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
option(SMC_FUZZ "Build the libFuzzer harnesses of tests/fuzz, everything instrumented (clang only; scripts/fuzz.sh)" OFF)
option(SMC_BUILD_SITL "Build the host simulator (off when cross-compiling)" ON)
if(CMAKE_CROSSCOMPILING)
  set(SMC_BUILD_SITL OFF CACHE BOOL "" FORCE)
endif()

# Warnings are errors, on host and target alike.
set(SMC_WARNINGS -Wall -Wextra -Werror -Wshadow -Wdouble-promotion -Wformat=2 -Wundef)
set(SMC_C_WARNINGS ${SMC_WARNINGS} -Wstrict-prototypes -Wmissing-prototypes)
add_compile_options("$<$<COMPILE_LANGUAGE:C>:${SMC_C_WARNINGS}>")
add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:${SMC_WARNINGS}>")

if(SMC_FUZZ AND NOT (CMAKE_C_COMPILER_ID STREQUAL "Clang" AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  message(FATAL_ERROR "SMC_FUZZ needs clang for C and C++ (libFuzzer), not ${CMAKE_C_COMPILER_ID}/"
                      "${CMAKE_CXX_COMPILER_ID}: -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
endif()
if(SMC_SANITIZE OR SMC_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(SMC_FUZZ)
  # libFuzzer's coverage feedback in every object, so it steers through the
  # core and the parser; only the harnesses link libFuzzer (tests/fuzz).
  # -O1: libFuzzer's advice, fast enough yet with readable sanitizer reports.
  add_compile_options(-fsanitize=fuzzer-no-link -O1)
endif()

enable_testing()

# What flies: the law core and the mixer (no Paparazzi headers).
add_subdirectory(sw/airborne/modules/stabilization)

# clang's -Wdouble-promotion also flags a float assigned to a double, which
# the double-precision host code below makes on purpose (gcc's does not; gcc
# builds the host, sanitizer and target suites). With clang (the SMC_FUZZ
# build) that one warning is shown but not an error outside the core above.
if(CMAKE_C_COMPILER_ID STREQUAL "Clang")
  add_compile_options(-Wno-error=double-promotion)
endif()

if(SMC_BUILD_SITL)
  add_subdirectory(sw/sitl)
  # the texts generated from the gains' table smc_params.def (host tool)
  add_subdirectory(sw/tools)
endif()
add_subdirectory(bench)
add_subdirectory(tests)
