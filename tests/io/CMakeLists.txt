gyrophase_add_test(test_io
  SOURCES scene_file_test.cpp scene_overrides_test.cpp scene_domain_test.cpp toml_reader_test.cpp atomic_output_test.cpp
          video_test.cpp input_file_test.cpp atomic_writes_test.cpp png_limits_test.cpp png_channels_test.cpp
          child_process_test.cpp
  LIBS gyrophase_io)
target_link_libraries(test_io PRIVATE PkgConfig::FFmpeg)
