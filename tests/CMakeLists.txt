# Each module has its own test binary; every test is registered with ctest.
function(gyrophase_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main gyrophase_warnings)
  target_compile_definitions(${name} PRIVATE GYROPHASE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

set(test_modules model spinup portrait dynamics figure plot render vector io pipeline sweep regress cli slurm
  fuzz)
if(GYROPHASE_PYTHON)
  list(APPEND test_modules python)
endif()
if(NOT GYROPHASE_BUILD_TESTS)
  set(test_modules fuzz)  # the fuzz preset: the libFuzzer targets only
endif()
foreach(module ${test_modules})
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt" AND NOT module IN_LIST GYROPHASE_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()
