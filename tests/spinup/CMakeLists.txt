gyrophase_add_test(test_spinup
  SOURCES closed_forms_test.cpp stationary_speeds_test.cpp
  LIBS gyrophase_spinup gyrophase_pipeline)
