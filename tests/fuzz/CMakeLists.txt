# The scene workload (every scene command's computation, the README's JSON promises checked),
# run over generated scenes by the property test and over mutated bytes by the libFuzzer
# target (the `fuzz` preset, clang; scripts/fuzz.sh).
add_library(gyrophase_scene_workload STATIC scene_workload.cpp scene_generator.cpp)
target_include_directories(gyrophase_scene_workload PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gyrophase_scene_workload PUBLIC gyrophase_pipeline gyrophase_io
                                               PRIVATE gyrophase_warnings)
if(GYROPHASE_BUILD_TESTS)
  gyrophase_add_test(test_fuzz SOURCES scene_properties_test.cpp LIBS gyrophase_scene_workload)
endif()
if(GYROPHASE_BUILD_FUZZERS)
  add_executable(scene_fuzzer scene_fuzzer.cpp)
  target_link_libraries(scene_fuzzer PRIVATE gyrophase_scene_workload gyrophase_warnings)
  target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
