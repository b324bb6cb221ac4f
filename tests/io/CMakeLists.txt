gyrophase_add_test(test_io
  SOURCES scene_file_test.cpp atomic_output_test.cpp
  LIBS gyrophase_io)
