gyrophase_add_test(test_model
  SOURCES polynomial_test.cpp real_roots_test.cpp channel_test.cpp validity_test.cpp
  LIBS gyrophase_model)
