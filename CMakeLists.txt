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

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GyrophaseDependencies)
include(GyrophaseEmbed)
include(GNUInstallDirs)

# Warnings are an INTERFACE target, never global flags.
add_library(gyrophase_warnings INTERFACE)
target_compile_options(gyrophase_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -Wnon-virtual-dtor)
if(GYROPHASE_WERROR)
  target_compile_options(gyrophase_warnings INTERFACE -Werror)
endif()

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
