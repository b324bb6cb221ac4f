cmake_minimum_required(VERSION 3.25)
project(gyrophase VERSION 0.1.0 LANGUAGES CXX)

# Angular motion of an unbalanced rotor in a non-contact gyroscope suspension
# (Linkov & Urman 1985). See README.md and shared docs for the model.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GYROPHASE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GYROPHASE_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(GYROPHASE_BUILD_FUZZERS "Build the libFuzzer targets (clang only: the fuzz preset)" OFF)
option(GYROPHASE_WERROR "Treat compiler warnings as errors (CI builds with it)" OFF)
set(GYROPHASE_SKIP_MODULES "" CACHE STRING "Modules (src/ folder names) to leave out of a partial build")
option(GYROPHASE_PYTHON "Build the Python module (Debian's python3-dev, pybind11-dev; off where missing)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GyrophaseDependencies)
include(GyrophaseEmbed)
include(GNUInstallDirs)

# The Python module (src/python): Debian's Python (/usr/bin/python3, whose numpy and pytest
# the packages provide) rather than another one first on PATH; its static libraries are then
# position-independent, since they go into the module.
if(GYROPHASE_PYTHON)
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "gyrophase: no Python module (install python3-dev and pybind11-dev)")
    set(GYROPHASE_PYTHON OFF)
  endif()
endif()

# Warnings are an INTERFACE target, never global flags.
add_library(gyrophase_warnings INTERFACE)
target_compile_options(gyrophase_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -Wnon-virtual-dtor)
if(GYROPHASE_WERROR)
  target_compile_options(gyrophase_warnings INTERFACE -Werror)
endif()

# The integrators' inner loop (the averaged right-hand side, W(jΩ), the vector operations:
# gyrophase_model and gyrophase_dynamics) at -O3 -fno-math-errno in optimised builds: the
# compiler unrolls and pairs the 6-component loops, and sqrt is one instruction. Neither flag
# changes a result (no fast-math: the same IEEE operations in the same order; simulate,
# validate, drift and portrait outputs are bit-identical to -O2's), and 10^4 nutation periods
# take 14 % less time (bench_dynamics BM_LongRun). Empty where a preset wants its own -O level.
set(GYROPHASE_INNER_LOOP_FLAGS "-O3;-fno-math-errno" CACHE STRING
    "Compile options of the integrators' inner loop in optimised builds (empty: none)")
add_library(gyrophase_inner_loop INTERFACE)
target_compile_options(gyrophase_inner_loop INTERFACE
                       $<$<CONFIG:Release,RelWithDebInfo>:${GYROPHASE_INNER_LOOP_FLAGS}>)

add_subdirectory(src)

if(GYROPHASE_BUILD_TESTS)
  enable_testing()
endif()
if(GYROPHASE_BUILD_TESTS OR GYROPHASE_BUILD_FUZZERS)
  add_subdirectory(tests)
endif()
if(GYROPHASE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
