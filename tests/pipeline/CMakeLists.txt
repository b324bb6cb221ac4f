# Animations end to end: frames equal stills (one code path), MP4/GIF/PNG-frame outputs decode
# back, bad options exit 2 with nothing left behind, every view's static layer is reused exactly.
gyrophase_add_test(test_animation
  SOURCES animation_test.cpp
  LIBS gyrophase_pipeline gyrophase_io gyrophase_render PkgConfig::FFmpeg)
target_include_directories(test_animation PRIVATE ${PROJECT_SOURCE_DIR}/tests/io ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(test_animation PRIVATE GYROPHASE_BINARY="$<TARGET_FILE:gyrophase>")
add_dependencies(test_animation gyrophase)

gyrophase_add_test(test_pipeline SOURCES figure_request_test.cpp LIBS gyrophase_pipeline)
